#include "widgets/panels/ActionValueSnapshot.h"

#include "widgets/panels/StateLegend.h"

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

}  // namespace qnav
