#include "core/learning/QTable.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace qnav {

QTable::QTable(std::vector<double> values) : values_(std::move(values)) {
    if (values_.size() % kLearnedActionCount != 0)
        throw std::invalid_argument("a Q-table has three values a state, not " +
                                    std::to_string(values_.size()) + " values");
}

double rowMaximum(QRow q) {
    return std::max({q[0], q[1], q[2]});
}

bool isGreedyAction(QRow q, Action a) {
    return q[static_cast<std::size_t>(actionIndex(a))] == rowMaximum(q);
}

int firstGreedyActionIndex(QRow q) {
    int best = 0;
    for (int a = 1; a < kLearnedActionCount; ++a)
        if (q[static_cast<std::size_t>(a)] > q[static_cast<std::size_t>(best)])
            best = a;
    return best;
}

double QTable::rowMax(int state) const {
    return rowMaximum(row(state));
}

}  // namespace qnav
