#include "core/common/ProgressEstimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace qnav {

std::optional<double> remainingSeconds(std::size_t doneAtStart, std::size_t done, std::size_t total,
                                       double elapsedSeconds) {
    if (done <= doneAtStart || elapsedSeconds < 0.0)
        return std::nullopt;
    if (done >= total)
        return 0.0;
    const double secondsPerUnit = elapsedSeconds / static_cast<double>(done - doneAtStart);
    return secondsPerUnit * static_cast<double>(total - done);
}

std::string durationText(double seconds) {
    const long long whole = std::llround(std::max(0.0, seconds));
    char text[32];
    if (whole < 60)
        std::snprintf(text, sizeof text, "%lld s", whole);
    else if (whole < 3600)
        std::snprintf(text, sizeof text, "%lld min %02lld s", whole / 60, whole % 60);
    else {
        const long long minutes = std::llround(std::max(0.0, seconds) / 60.0);
        std::snprintf(text, sizeof text, "%lld h %02lld min", minutes / 60, minutes % 60);
    }
    return text;
}

}  // namespace qnav
