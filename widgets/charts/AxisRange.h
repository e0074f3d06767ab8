#pragma once
// Axis ranges for charts that refresh often: an axis changes its range only when the data leaves
// it or fills a small part of it, since every range change redraws every line on the axis from
// scratch, which a refresh with 10^6 steps recorded must not pay each time.

#include <QtCore/qnamespace.h>

class QValueAxis;

namespace qnav {

/// Whether `axis` must change to show [lo, hi]: it does not cover the range, or is more than
/// three times (plus 2) as wide.
bool axisNeedsRange(const QValueAxis* axis, double lo, double hi);

/// Sets `axis` to a nice range covering [lo, hi] (widened by 1 either side when empty): with 5%
/// margins, or for a `growing` range from `lo` with 25% headroom above, so that it changes rarely.
void applyAxisRange(QValueAxis* axis, double lo, double hi, bool growing);

/// Gives `axis` no more ticks than the plot has room for: along a vertical axis one label line
/// and a half each, along a horizontal one a five-digit label and a half. Qt Charts elides a tick
/// label ("…") that does not fit its share of the axis, so a short or narrow chart on a projector
/// showed no numbers at all. The limit holds through later ranges (applyAxisRange keeps it).
void fitTickCount(QValueAxis* axis, Qt::Orientation orientation, double plotLengthPx);

}  // namespace qnav
