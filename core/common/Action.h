#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace qnav {

/// Action codes of the paper's Fig. 9.
enum class Action : std::uint8_t {
    Left = 0,      ///< turn left 15 degrees
    Right = 1,     ///< turn right 15 degrees
    Forward = 2,   ///< forward 100 mm
    Backward = 3,  ///< protective backward 100 mm, never chosen by the learner
};

/// L, R and F: the actions the learner chooses among (the Q-table's columns).
inline constexpr int kLearnedActionCount = 3;
inline constexpr std::array<Action, kLearnedActionCount> kLearnedActions{
    Action::Left, Action::Right, Action::Forward};

inline constexpr int actionIndex(Action a) {
    return static_cast<int>(a);
}
/// "L", "R", "F" or "B".
std::string_view actionLetter(Action a);

}  // namespace qnav
