#include "widgets/charts/AxisRange.h"

#include <QFontMetricsF>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace qnav {

namespace {
constexpr const char* kMaxTicksProperty = "qnavMaxTickCount";
constexpr const char* kCappedProperty = "qnavTickCountCapped";
constexpr int kDefaultTickCount = 5;  // QValueAxis's

/// applyNiceNumbers picks its own tick count; keep it within fitTickCount's limit.
void capTicks(QValueAxis* axis) {
    bool known = false;
    const int maxTicks = axis->property(kMaxTicksProperty).toInt(&known);
    if (!known || axis->tickType() != QValueAxis::TicksFixed)
        return;
    if (axis->tickCount() > maxTicks) {
        axis->setTickCount(maxTicks);
        axis->setProperty(kCappedProperty, true);
    } else if (axis->property(kCappedProperty).toBool() && axis->tickCount() < maxTicks) {
        // More room than when it was capped (the chart grew): round ticks again, within it.
        axis->setProperty(kCappedProperty, false);
        axis->setTickCount(std::min(kDefaultTickCount, maxTicks));  // applyNiceNumbers starts here
        axis->applyNiceNumbers();
        if (axis->tickCount() > maxTicks) {
            axis->setTickCount(maxTicks);
            axis->setProperty(kCappedProperty, true);
        }
    }
}
}  // namespace

bool axisNeedsRange(const QValueAxis* axis, double lo, double hi) {
    const double span = std::max(hi - lo, 1e-9);
    const bool covers = axis->min() <= lo && axis->max() >= hi;
    const bool tooWide = axis->max() - axis->min() > 3.0 * span + 2.0;
    return !covers || tooWide;
}

void applyAxisRange(QValueAxis* axis, double lo, double hi, bool growing) {
    if (!(hi > lo)) {
        lo -= 1.0;
        hi += 1.0;
    }
    const double span = hi - lo;
    const double from = growing ? lo : lo - 0.05 * span;
    const double to = hi + (growing ? 0.25 : 0.05) * span;
    if (!std::isfinite(from) || !std::isfinite(to)) {
        // Values near the largest double (a finite Q-value of 1e308): their margins, and round
        // ticks around them, would be infinite. The widest finite range instead.
        constexpr double kLargest = std::numeric_limits<double>::max();
        axis->setRange(std::max(from, -kLargest), std::min(to, kLargest));
        capTicks(axis);
        return;
    }
    axis->setRange(from, to);
    axis->applyNiceNumbers();
    capTicks(axis);
}

void fitTickCount(QValueAxis* axis, Qt::Orientation orientation, double plotLengthPx) {
    const QFontMetricsF metrics(axis->labelsFont());
    const double labelPx = orientation == Qt::Vertical
                               ? metrics.height()
                               : metrics.horizontalAdvance(QStringLiteral("00000"));
    const int room = static_cast<int>(plotLengthPx / (1.5 * labelPx)) + 1;
    axis->setProperty(kMaxTicksProperty, std::max(2, room));
    capTicks(axis);
}

}  // namespace qnav
