#pragma once
// Reading an input file without trusting its size: at most one byte more than a reader accepts
// is read, so that a huge (or endless, such as /dev/zero) file named as a config, an experiment
// or a maze is refused as too large instead of filling the memory.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace qnav {

/// The first `maxBytes` + 1 bytes of `path` (all of a file that is not larger), or nothing when
/// the file cannot be opened or read (or is a directory). A result longer than `maxBytes` means:
/// too large.
std::optional<std::string> readFileBytes(const std::filesystem::path& path, std::size_t maxBytes);

}  // namespace qnav
