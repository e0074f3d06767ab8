#include "core/learning/EligibilityTraces.h"

#include "core/common/NameTable.h"

#include <algorithm>

namespace qnav {

namespace {
constexpr auto kTraceKindNames =
    makeNameTable<TraceKind>(std::pair{TraceKind::Replacing, "replacing"},
                             std::pair{TraceKind::Accumulating, "accumulating"});
}  // namespace

std::string_view traceKindName(TraceKind k) {
    return kTraceKindNames.name(k);
}

void EligibilityTraces::clear() {
    for (std::size_t i : active_)
        traces_[i] = 0.0;
    active_.clear();
}

void EligibilityTraces::decay(double factor) {
    if (factor == 0.0) {
        clear();
        return;
    }
    // Kept in first-marked order: the order the updates add in, which the replay must repeat.
    const auto dropped = std::remove_if(active_.begin(), active_.end(), [&](std::size_t i) {
        traces_[i] *= factor;
        if (traces_[i] >= kNegligible)
            return false;
        traces_[i] = 0.0;
        return true;
    });
    active_.erase(dropped, active_.end());
}

void EligibilityTraces::mark(std::size_t index, TraceKind kind) {
    if (traces_[index] == 0.0)
        active_.push_back(index);
    traces_[index] = kind == TraceKind::Replacing ? 1.0 : traces_[index] + 1.0;
}

void EligibilityTraces::addTo(std::span<double> values, double step) const {
    for (std::size_t i : active_)
        values[i] += step * traces_[i];
}

}  // namespace qnav
