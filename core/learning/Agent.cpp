#include "core/learning/Agent.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace qnav {

Agent::Agent(const AgentSettings& settings)
    : settings_(settings),
      runSettings_(settings),
      encoder_(settings.encoding, settings.subHealthMm, settings.farMm),
      q_(encoder_.stateCount()) {
    reset();
}

void Agent::setSettings(const AgentSettings& settings) {
    settings_ = settings;
    // The encoder keeps the run's encoding but follows the distance thresholds, which do not
    // change the state count.
    encoder_ = StateEncoder(runSettings_.encoding, settings_.subHealthMm, runSettings_.farMm);
}

void Agent::reset() {
    runSettings_ = settings_;
    encoder_ = StateEncoder(settings_.encoding, settings_.subHealthMm, settings_.farMm);
    q_ = QTable(encoder_.stateCount());
    tau_ = settings_.tau0;
    hasPendingAction_ = false;
    lastWasProtection_ = false;
}

void Agent::startEpisode(const GroupedDistances& first) {
    lastWasProtection_ = false;
    hasPendingAction_ = false;
    observation_ = first;
    state_ = encoder_.encode(first);  // steps 2-3: group (done by the sonar) and encode
}

void Agent::setQTable(const QTable& table) {
    if (table.stateCount() != encoder_.stateCount())
        throw std::invalid_argument("the Q-table has " + std::to_string(table.stateCount()) +
                                    " states; the " +
                                    std::string(encodingName(encoder_.encoding())) +
                                    " encoding has " + std::to_string(encoder_.stateCount()));
    q_ = table;
}

ObservationZones Agent::zonesOf(const GroupedDistances& d) const {
    ObservationZones zones;
    zones.subHealth = d.minimumMm() < settings_.subHealthMm;
    zones.protectionZone = settings_.protection && d.minimumMm() < settings_.protectMm;
    return zones;
}

bool Agent::shouldProtect(const ObservationZones& zones) const {
    // The guard: never two protection moves in a row. Backing up does not clear an obstacle
    // beside the robot, so without the guard a robot touching a side wall would back up
    // forever; after one protective move the learner chooses again.
    return zones.protectionZone && !lastWasProtection_;
}

ActionProbabilities Agent::probabilities(int state, const GroupedDistances& d, double tau) const {
    return policyProbabilities(settings_.policy, q_.row(state), tau, &d);
}

AgentDecision Agent::decide(Rng& rng) {
    AgentDecision decision;
    decision.distances = observation_;
    decision.state = state_;
    decision.rankState = rankStateIndex(observation_);
    decision.tau = tau_;
    decision.zones = zonesOf(observation_);
    decision.protection = shouldProtect(decision.zones);  // step 4
    if (!decision.protection) {                           // step 5
        decision.probabilities = probabilities(state_, observation_, tau_);
        decision.action =
            hasPendingAction_ ? pendingAction_ : drawAction(decision.probabilities, rng);
    }
    hasPendingAction_ = false;
    return decision;
}

AgentLearning Agent::learn(const AgentDecision& decision, const GroupedDistances& next,
                           bool terminated, Rng& rng) {
    AgentLearning learning;
    observation_ = next;
    state_ = encoder_.encode(next);
    learning.nextState = state_;
    learning.subHealth = zonesOf(next).subHealth;  // step 7
    if (decision.protection) {                     // no reward, no update, no decay
        lastWasProtection_ = true;
        return learning;
    }
    lastWasProtection_ = false;
    learning.reward =
        settings_.rewards.reward(decision.rankState, decision.action, learning.subHealth);  // 8
    const double nextTau = std::max(settings_.tauMin, tau_ * settings_.tauDecay);
    learning.qBefore = q_.value(decision.state, decision.action);
    learning.qAfter = learning.qBefore;
    if (settings_.policy.policy == PolicyKind::Learned)
        update(decision, next, terminated, nextTau, rng, learning);  // step 9
    tau_ = nextTau;                                                  // step 10
    return learning;
}

void Agent::update(const AgentDecision& decision, const GroupedDistances& next, bool terminated,
                   double nextTau, Rng& rng, AgentLearning& learning) {
    ActionProbabilities nextProbabilities{};
    Action nextAction = Action::Left;
    if (settings_.learner != LearnerKind::QLearning && !terminated) {
        nextProbabilities = probabilities(state_, next, nextTau);
        if (settings_.learner == LearnerKind::Sarsa) {
            nextAction = drawAction(nextProbabilities, rng);
            pendingAction_ = nextAction;
            hasPendingAction_ = true;
        }
    }
    if (!terminated)
        learning.bootstrap =
            bootstrapValue(settings_.learner, q_, state_, nextAction, nextProbabilities);
    learning.target =
        temporalDifferenceTarget(learning.reward, learning.bootstrap, terminated, settings_.beta);
    learning.qAfter = movedTowardTarget(learning.qBefore, learning.target, settings_.eta);
    q_.setValue(decision.state, decision.action, learning.qAfter);
    learning.learned = true;
}

}  // namespace qnav
