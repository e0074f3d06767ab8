#pragma once
// Q-values and rewards as the window shows them. Within a normal range they have a fixed number
// of decimals in the user's format ("6,08" in German); beyond it, in a compact form of at most
// nine characters ("1.2e+308"), because a finite but huge value (an imported table, a run with
// extreme parameters) written out in full is 300 digits wide and stretched the Q-table, the
// policy card and with them the whole window.

#include <QLocale>
#include <QString>

#include <cmath>

namespace qnav {

/// Below this magnitude a value is shown with its decimals ("-99999.99" is nine characters).
inline constexpr double kFixedNotationLimit = 1e5;

/// `value` with `decimals` places, or in two significant digits with an exponent when its
/// magnitude is kFixedNotationLimit or more (or it is not finite).
inline QString valueText(double value, int decimals = 2) {
    if (std::abs(value) < kFixedNotationLimit)
        return QLocale().toString(value, 'f', decimals);
    return QLocale().toString(value, 'g', 2);
}

}  // namespace qnav
