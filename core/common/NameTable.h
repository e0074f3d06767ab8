#pragma once
// The one way an enumeration is named in files, on the command line and in the GUI: a fixed table
// of (value, name) pairs, read both ways. Each enumeration defines its table once, next to its
// name function, so a name cannot be spelt two ways.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace qnav {

template <typename Enum, std::size_t Count>
struct NameTable {
    std::array<std::pair<Enum, std::string_view>, Count> entries;

    /// The name of `value`; the first entry's name for a value the table does not list.
    constexpr std::string_view name(Enum value) const {
        for (const auto& [entry, name] : entries)
            if (entry == value)
                return name;
        return entries[0].second;
    }
    /// The value named `name`, or nothing.
    constexpr std::optional<Enum> find(std::string_view name) const {
        for (const auto& [entry, entryName] : entries)
            if (entryName == name)
                return entry;
        return std::nullopt;
    }
};

template <typename Enum, typename... Pairs>
constexpr auto makeNameTable(Pairs... pairs) {
    return NameTable<Enum, sizeof...(Pairs)>{{std::pair<Enum, std::string_view>(pairs)...}};
}

}  // namespace qnav
