#pragma once
// The Q-table as the window shows it, as a plain value: Q(s, a) for every state, the state
// vectors' labels, P(a | s) under the run's policy at the given tau, and the current state. The
// ActionValueTableModel shows it; a chart could take the same value.

#include "core/learning/ActionPolicy.h"
#include "core/learning/LinearFeatures.h"
#include "core/learning/QTable.h"
#include "core/learning/StateEncoder.h"
#include "core/params/SimulationParams.h"

#include <QColor>
#include <QStringList>

#include <vector>

namespace qnav {

/// Q(s, a) with what the panel shows beside it.
struct ActionValueSnapshot {
    QTable q{6};
    QStringList stateLabels;  ///< "[1 3 2]" ...
    QString stateLegend;      ///< what the labels' parts mean (widgets/panels/StateLegend.h)
    /// A colour per row, shown beside its label: the states' colours of the map of places when
    /// it is on (empty otherwise).
    std::vector<QColor> rowSwatches;
    std::vector<ActionProbabilities> probabilities;  ///< per state
    int currentState = -1;                           ///< encoder index; -1 for none
    double tau = 0.0;                                ///< the temperature of the probabilities
    /// Linear Q: the rows are features and the values their weights w(f, a), with no
    /// probabilities (a policy acts on observations, not on features).
    bool featureRows = false;
};

/// The snapshot of `q` under the policy settings of `params` at temperature `tau`.
/// largest_distance gets all-zero probabilities: that rule looks at distances, not at states.
ActionValueSnapshot makeActionValueSnapshot(const QTable& q, const StateEncoder& encoder,
                                            const SimulationParams& params, double tau,
                                            int currentState);

/// Linear Q's weights as the panel shows them: a row per feature, named for a student.
ActionValueSnapshot makeWeightsSnapshot(const QTable& weights, const LinearFeatures& features,
                                        double tau);

}  // namespace qnav
