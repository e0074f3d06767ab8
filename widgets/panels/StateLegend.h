#pragma once
// What a state label says, for each encoding, in the GUI's language: the Q-table's row headers'
// tooltip and the "This step" text explain a state with it, so that "m m f [2 1 3]" reads as
// "left and right mid, front far; right the nearest" and not as three ranks.

#include "core/learning/StateEncoder.h"

#include <QString>

namespace qnav {

/// One line: what the parts of a state label of `encoding` mean, with the run's thresholds.
QString stateLegend(StateEncoding encoding, double subHealthMm, double farMm);

}  // namespace qnav
