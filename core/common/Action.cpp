#include "core/common/Action.h"

#include "core/common/NameTable.h"

namespace qnav {

namespace {
constexpr auto kActionLetters =
    makeNameTable<Action>(std::pair{Action::Left, "L"}, std::pair{Action::Right, "R"},
                          std::pair{Action::Forward, "F"}, std::pair{Action::Backward, "B"});
}  // namespace

std::string_view actionLetter(Action a) {
    return kActionLetters.name(a);
}

}  // namespace qnav
