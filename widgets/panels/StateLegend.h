#pragma once
// What a state label says, for each encoding, in the GUI's language: the Q-table's row headers'
// tooltip and the "This step" text explain a state with it, so that "m m f [2 1 3]" reads as
// "left and right mid, front far; right the nearest" and not as three ranks.

#include "core/learning/StateEncoder.h"

#include <QString>

namespace qnav {

/// One line: what the parts of `encoder`'s state labels mean, with the thresholds it encodes by
/// (the run's, which a pending parameter change does not move before the reset).
QString stateLegend(const StateEncoder& encoder);

}  // namespace qnav
