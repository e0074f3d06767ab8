#include "core/learning/QTable.h"

#include <algorithm>

namespace qnav {

double QTable::rowMax(int state) const {
    const auto r = row(state);
    return std::max({r[0], r[1], r[2]});
}

void QTable::clear() {
    std::fill(values_.begin(), values_.end(), 0.0);
}

}  // namespace qnav
