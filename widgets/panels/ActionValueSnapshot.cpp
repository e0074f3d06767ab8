#include "widgets/panels/ActionValueSnapshot.h"

#include "widgets/panels/StateLegend.h"
#include "widgets/text/ValueRowText.h"

#include <QCoreApplication>

namespace qnav {

ActionValueSnapshot makeActionValueSnapshot(const QTable& q, const StateEncoder& encoder,
                                            const SimulationParams& params, double tau,
                                            int currentState) {
    ActionValueSnapshot snapshot;
    snapshot.q = q;
    snapshot.tau = tau;
    snapshot.currentState = currentState;
    snapshot.stateLegend = stateLegend(encoder);
    for (int s = 0; s < q.stateCount(); ++s) {
        snapshot.stateLabels << QString::fromStdString(stateVectorText(encoder.label(s)));
        const ActionProbabilities p =
            policyProbabilities(PolicySettings{params.policy, params.exploration, params.epsilon},
                                q.row(s), tau, nullptr);
        snapshot.probabilities.push_back(p);
    }
    return snapshot;
}

ActionValueSnapshot makeWeightsSnapshot(const QTable& weights, const LinearFeatures& features,
                                        double tau) {
    ActionValueSnapshot snapshot;
    snapshot.q = weights;
    snapshot.tau = tau;
    snapshot.featureRows = true;
    snapshot.stateLegend = QCoreApplication::translate(
        "ActionValueSnapshot",
        "linear Q's weights: Q(o, a) is the sum over the features of w(f, a) times the "
        "feature's value at the observation o (1 at its centre, falling off a spacing away)");
    for (int f = 0; f < weights.stateCount(); ++f)
        snapshot.stateLabels << featureLabel(features, f);
    return snapshot;
}

}  // namespace qnav
