#pragma once
// The last decision written out the way a teacher explains it on the board: readings, grouped
// distances, state vector, protection and health, the three probabilities, the action drawn, the
// reward and the update with its actual numbers.

#include "core/learning/StateEncoder.h"
#include "core/robot/SonarModel.h"
#include "core/runner/Simulation.h"

#include <QString>

namespace qnav {

/// HTML for the decision `detail`, taken from `scanBefore` under `params`; `episode` and
/// `stepInEpisode` (1-based) label it.
/// `features` name linear Q's weights (unused by the tabular learners).
QString decisionHtml(const DecisionDetail& detail, const SonarScan& scanBefore,
                     const StateEncoder& encoder, const LinearFeatures& features,
                     const SimulationParams& params, int episode, int stepInEpisode);

/// The update line alone, e.g. "Q([1 3 2], R) <- (1 - 0.5) * 1.20 + 0.5 * (5 + 0.8 * 2.10) = 3.94".
/// For the trace learners and linear Q, the TD error, the step and the values it moved, on
/// lines of their own ("\n", the listed values indented by two spaces).
QString updateFormula(const DecisionDetail& detail, const StateEncoder& encoder,
                      const LinearFeatures& features, const SimulationParams& params);

}  // namespace qnav
