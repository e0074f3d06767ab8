#pragma once
#include <algorithm>

namespace qnav {

/// The left / right / front distances of the paper's Fig. 3, in millimetres, each the smaller
/// reading of its two sonar units: left = min(s0, s1), front = min(s2, s3), right = min(s4, s5).
struct GroupedDistances {
    double leftMm = 0.0;
    double rightMm = 0.0;
    double frontMm = 0.0;
    double minimumMm() const { return std::min({leftMm, rightMm, frontMm}); }
    bool operator==(const GroupedDistances&) const = default;
};

}  // namespace qnav
