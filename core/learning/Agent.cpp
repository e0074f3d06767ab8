#include "core/learning/Agent.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace qnav {

Agent::Agent(const AgentSettings& settings)
    : settings_(settings),
      runSettings_(settings),
      encoder_(settings.encoding, settings.subHealthMm, settings.farMm),
      q_(encoder_.stateCount()),
      features_(settings.linearFeatures),
      network_(settings.network) {
    reset();
}

void Agent::setSettings(const AgentSettings& settings) {
    settings_ = settings;
    network_.setRuntimeSettings(settings_.network);
    // The encoder keeps the run's encoding but follows the distance thresholds, which do not
    // change the state count.
    encoder_ = StateEncoder(runSettings_.encoding, settings_.subHealthMm, runSettings_.farMm);
}

int Agent::valueRows() const {
    if (learnsNetwork(runSettings_.learner))
        return 0;
    return isTabular(runSettings_.learner) ? encoder_.stateCount() : features_.count();
}

std::vector<double> Agent::learnedState() const {
    return learnsNetwork(runSettings_.learner) ? network_.state() : q_.values();
}

bool Agent::setLearnedState(const std::vector<double>& state) {
    if (learnsNetwork(runSettings_.learner))
        return network_.setState(state);
    if (state.size() != q_.values().size())
        return false;
    q_ = QTable(state);
    return true;
}

void Agent::reset() {
    runSettings_ = settings_;
    encoder_ = StateEncoder(settings_.encoding, settings_.subHealthMm, settings_.farMm);
    features_ = LinearFeatures(settings_.linearFeatures);
    network_ = NeuralQ(settings_.network);
    phi_.assign(static_cast<std::size_t>(features_.count()), 0.0);
    q_ = QTable(valueRows());
    traces_ = EligibilityTraces(usesTraces(runSettings_.learner) ? q_.values().size() : 0);
    tau_ = settings_.tau0;
    hasPendingAction_ = false;
    lastWasProtection_ = false;
}

void Agent::startEpisode(const GroupedDistances& first) {
    lastWasProtection_ = false;
    hasPendingAction_ = false;
    observation_ = first;
    state_ = encoder_.encode(first);  // steps 2-3: group (done by the sonar) and encode
    traces_.clear();
    episodeTraceDecay_ = settings_.beta * settings_.lambda;
}

void Agent::setQTable(const QTable& table) {
    if (learnsNetwork(runSettings_.learner))
        throw std::invalid_argument("DQN learns a network, not a table of values");
    if (table.stateCount() != valueRows()) {
        if (learnsLinearWeights(runSettings_.learner))
            throw std::invalid_argument("the weights have " + std::to_string(table.stateCount()) +
                                        " feature rows; linear Q's features are " +
                                        std::to_string(valueRows()));
        throw std::invalid_argument("the Q-table has " + std::to_string(table.stateCount()) +
                                    " states; the " +
                                    std::string(encodingName(encoder_.encoding())) +
                                    " encoding has " + std::to_string(encoder_.stateCount()));
    }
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

std::array<double, kLearnedActionCount> Agent::actionValues(int state,
                                                            const GroupedDistances& d) const {
    if (isTabular(runSettings_.learner)) {
        const QRow row = q_.row(state);
        return {row[0], row[1], row[2]};
    }
    if (learnsNetwork(runSettings_.learner))
        return network_.values(d.inWholeMillimetres());
    features_.compute(d.inWholeMillimetres(), phi_);
    return linearActionValues(q_.values(), phi_);
}

ActionProbabilities Agent::probabilities(int state, const GroupedDistances& d, double tau) const {
    const auto values = actionValues(state, d);
    return policyProbabilities(settings_.policy, QRow(values), tau, &d);
}

AgentDecision Agent::decide(Rng& rng) {
    // DQN's weights are drawn from the run's generator when the network is first used.
    if (learnsNetwork(runSettings_.learner) && !network_.initialised())
        network_.initialise(rng);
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
    learning.qBefore = actionValues(
        decision.state, decision.distances)[static_cast<std::size_t>(actionIndex(decision.action))];
    learning.qAfter = learning.qBefore;
    if (settings_.policy.policy == PolicyKind::Learned)
        update(decision, next, terminated, nextTau, rng, learning);  // step 9
    tau_ = nextTau;                                                  // step 10
    return learning;
}

void Agent::update(const AgentDecision& decision, const GroupedDistances& next, bool terminated,
                   double nextTau, Rng& rng, AgentLearning& learning) {
    const LearnerKind learner = runSettings_.learner;
    if (learnsNetwork(learner)) {
        trainNetwork(decision, next, terminated, rng, learning);
        return;
    }
    ActionProbabilities nextProbabilities{};
    Action nextAction = Action::Left;
    if (!bootstrapsOnMaximum(learner) && !terminated) {
        nextProbabilities = probabilities(state_, next, nextTau);
        if (bootstrapsOnNextAction(learner)) {
            nextAction = drawAction(nextProbabilities, rng);
            pendingAction_ = nextAction;
            hasPendingAction_ = true;
        }
    }
    if (!terminated) {
        const auto nextValues = actionValues(state_, next);
        learning.bootstrap =
            bootstrapValue(learner, QRow(nextValues), nextAction, nextProbabilities);
    }
    learning.target =
        temporalDifferenceTarget(learning.reward, learning.bootstrap, terminated, settings_.beta);
    moveValues(decision, learning);
    learning.learned = true;
}

void Agent::moveValues(const AgentDecision& decision, AgentLearning& learning) {
    const int action = actionIndex(decision.action);
    const std::size_t index = qTableIndex(decision.state, action);
    std::vector<double>& values = q_.mutableValues();
    switch (runSettings_.learner) {
        case LearnerKind::QLearning:
        case LearnerKind::Sarsa:
        case LearnerKind::ExpectedSarsa:
            learning.qAfter = movedTowardTarget(learning.qBefore, learning.target, settings_.eta);
            values[index] = learning.qAfter;
            return;
        case LearnerKind::QLambda:
        case LearnerKind::SarsaLambda: {
            // Watkins' cut: after an exploratory action the earlier steps' traces no longer lead
            // to the greedy policy Q(lambda) learns about.
            const bool cut = runSettings_.learner == LearnerKind::QLambda &&
                             !isGreedyAction(q_.row(decision.state), decision.action);
            learning.traceDecay = cut ? 0.0 : episodeTraceDecay_;
            traces_.decay(learning.traceDecay);
            traces_.mark(index, runSettings_.traces);
            learning.valueStep = settings_.eta * (learning.target - learning.qBefore);
            traces_.addTo(values, learning.valueStep);
            learning.qAfter = values[index];
            return;
        }
        case LearnerKind::Dqn:
            return;  // trainNetwork() learns instead
        case LearnerKind::LinearQ: {
            features_.compute(decision.distances.inWholeMillimetres(), phi_);
            learning.valueStep =
                normalisedStepSize(settings_.eta, phi_) * (learning.target - learning.qBefore);
            addLinearStep(values, phi_, action, learning.valueStep);
            learning.qAfter = linearActionValues(values, phi_)[static_cast<std::size_t>(action)];
            return;
        }
    }
}

void Agent::trainNetwork(const AgentDecision& decision, const GroupedDistances& next,
                         bool terminated, Rng& rng, AgentLearning& learning) {
    const int action = actionIndex(decision.action);
    const GroupedDistances seen = decision.distances.inWholeMillimetres();
    const NeuralQ::TrainResult trained =
        network_.learn({seen, action, learning.reward, next.inWholeMillimetres(), terminated},
                       settings_.beta, rng);
    learning.bootstrap = trained.bootstrap;
    learning.target =
        temporalDifferenceTarget(learning.reward, learning.bootstrap, terminated, settings_.beta);
    learning.trainedBatch = trained.trained;
    learning.batchLoss = trained.loss;
    learning.qAfter = network_.values(seen)[static_cast<std::size_t>(action)];
    learning.learned = true;
}

}  // namespace qnav
