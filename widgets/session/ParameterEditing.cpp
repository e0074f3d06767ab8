#include "widgets/session/ParameterEditing.h"

#include "widgets/panels/ParametersPanel.h"
#include "widgets/panels/RewardTablesPanel.h"
#include "widgets/session/SimulationController.h"

namespace qnav {

ParameterEditing::ParameterEditing(SimulationController* controller, ParametersPanel* parameters,
                                   RewardTablesPanel* rewards, QObject* parent)
    : QObject(parent), controller_(controller), parameters_(parameters), rewards_(rewards) {
    connect(parameters_, &ParametersPanel::paramsEdited, controller_,
            [this](const SimulationParams& p) { controller_->setParams(p); });
    connect(parameters_, &ParametersPanel::resetLearningRequested, controller_,
            &SimulationController::resetLearning);
    // What waits changes with an edit, a new episode (stepped) and a reset.
    connect(controller_, &SimulationController::paramsChanged, this,
            &ParameterEditing::showPending);
    connect(controller_, &SimulationController::stepped, this, &ParameterEditing::showPending);
    connect(controller_, &SimulationController::learningReset, this,
            &ParameterEditing::showPending);

    connect(rewards_, &RewardTablesPanel::rewardsEdited, controller_,
            [this](const RewardTables& edited) {
                SimulationParams p = controller_->params();
                // Keep the other table as it is in the run; take the edited one.
                p.rewards = edited;
                controller_->setParams(p);
                rewards_->setTables(p.rewards);
                parameters_->setParams(p);
            });
    connect(rewards_, &RewardTablesPanel::paperValuesRestored, controller_,
            [this](const RewardTables& paper) {
                SimulationParams p = controller_->params();
                p.rewards = paper;
                controller_->setParams(p);
                parameters_->setParams(p);
            });
}

void ParameterEditing::showPending() {
    parameters_->setPendingKeys(controller_->pendingKeys(ParamTiming::NextEpisode),
                                controller_->pendingKeys(ParamTiming::AfterReset));
}

void ParameterEditing::showParams(const SimulationParams& params) {
    parameters_->setParams(params);
    parameters_->setPendingKeys({}, {});
    rewards_->setTables(params.rewards);
}

}  // namespace qnav
