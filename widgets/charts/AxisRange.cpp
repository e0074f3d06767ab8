#include "widgets/charts/AxisRange.h"

#include <QFontMetricsF>
#include <QValueAxis>

#include <algorithm>

namespace qnav {

namespace {
constexpr const char* kMaxTicksProperty = "qnavMaxTickCount";

/// applyNiceNumbers picks its own tick count; keep it within fitTickCount's limit.
void capTicks(QValueAxis* axis) {
    bool known = false;
    const int maxTicks = axis->property(kMaxTicksProperty).toInt(&known);
    if (known && axis->tickType() == QValueAxis::TicksFixed && axis->tickCount() > maxTicks)
        axis->setTickCount(maxTicks);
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
    axis->setRange(growing ? lo : lo - 0.05 * span, hi + (growing ? 0.25 : 0.05) * span);
    axis->applyNiceNumbers();
    capTicks(axis);
}

void fitTickCount(QValueAxis* axis, double plotHeightPx) {
    const double lineHeightPx = QFontMetricsF(axis->labelsFont()).height();
    const int room = static_cast<int>(plotHeightPx / (1.5 * lineHeightPx)) + 1;
    axis->setProperty(kMaxTicksProperty, std::max(2, room));
    capTicks(axis);
}

}  // namespace qnav
