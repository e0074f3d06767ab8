#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace qnav {

/// The left / right / front distances of the paper's Fig. 3, in millimetres, each the smaller
/// reading of its two sonar units: left = min(s0, s1), front = min(s2, s3), right = min(s4, s5).
struct GroupedDistances {
    double leftMm = 0.0;
    double rightMm = 0.0;
    double frontMm = 0.0;
    double minimumMm() const { return std::min({leftMm, rightMm, frontMm}); }
    /// Left, right, front rounded to whole millimetres as the history records them (the sonar
    /// already reports whole millimetres; this only makes sure).
    std::array<std::uint16_t, 3> wholeMillimetres() const {
        const auto whole = [](double mm) {
            return static_cast<std::uint16_t>(std::clamp(std::lround(mm), 0L, 65535L));
        };
        return {whole(leftMm), whole(rightMm), whole(frontMm)};
    }
    /// These distances rounded to whole millimetres: what the history records and what linear Q
    /// and DQN see, so that a replay from the record sees the same.
    GroupedDistances inWholeMillimetres() const { return ofWholeMillimetres(wholeMillimetres()); }
    /// The distances of whole-millimetre readings (left, right, front).
    static GroupedDistances ofWholeMillimetres(const std::array<std::uint16_t, 3>& mm) {
        return {double(mm[0]), double(mm[1]), double(mm[2])};
    }
    bool operator==(const GroupedDistances&) const = default;
};

}  // namespace qnav
