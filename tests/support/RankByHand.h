#pragma once
// The paper's rank state worked out from scratch, for the tests that replay steps.csv by hand.

#include <string>

namespace qnav::testing {

/// The paper's rank state, computed here from scratch: 1 = smallest, ties left, right, front.
inline std::string rankLabel(double left, double right, double front) {
    const double v[3] = {left, right, front};
    std::string label;
    for (int i = 0; i < 3; ++i) {
        int rank = 1;
        for (int j = 0; j < 3; ++j)
            if (v[j] < v[i] || (v[j] == v[i] && j < i))
                ++rank;
        label += static_cast<char>('0' + rank);
    }
    return label;
}

}  // namespace qnav::testing
