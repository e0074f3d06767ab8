#include "core/runner/Simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace qnav {

AgentSettings agentSettingsOf(const SimulationParams& p) {
    AgentSettings s;
    s.encoding = p.encoding;
    s.subHealthMm = p.subHealthMm;
    s.farMm = p.farMm;
    s.policy = {p.policy, p.exploration, p.epsilon};
    s.learner = p.learner;
    s.lambda = p.lambda;
    s.traces = p.traces;
    s.linearFeatures = {p.rbfCentres, p.rbfMaxMm, p.linearRankFeatures};
    s.network = {.hiddenWidth = p.dqnHidden,
                 .hiddenLayers = p.dqnLayers,
                 .learningRate = p.dqnLearningRate,
                 .batchSize = p.dqnBatch,
                 .replayCapacity = p.dqnReplay,
                 .targetSyncSteps = p.dqnTargetSteps};
    s.eta = p.eta;
    s.beta = p.beta;
    s.tau0 = p.tau0;
    s.tauDecay = p.tauDecay;
    s.tauMin = p.tauMin;
    s.protection = p.protection;
    s.protectMm = p.protectMm;
    s.rewards = p.rewards;
    return s;
}

ValueReplayRule valueReplayRuleOf(const SimulationParams& p) {
    const AgentSettings s = agentSettingsOf(p);
    return {.learner = s.learner, .traces = s.traces, .features = s.linearFeatures};
}

EnvironmentSettings environmentSettingsOf(const SimulationParams& p) {
    EnvironmentSettings s;
    s.sonar.raysPerCone = p.sonarRays;
    s.sonar.noiseSigmaMm = p.sonarNoiseMm;
    s.physics.stepHz = p.physicsHz;
    s.physics.driveSpeedMPerS = p.driveSpeedMmPerS / 1000.0;
    s.physics.turnSpeedRadPerS = degToRad(p.turnSpeedDegPerS);
    s.forwardMm = p.forwardMm;
    s.backwardMm = p.backwardMm;
    s.turnDeg = p.turnDeg;
    s.maxSteps = p.maxSteps;
    return s;
}

Simulation::Simulation(Maze maze, SimulationParams params)
    : params_(params),
      learningRunParams_(params),
      episodeParams_(params),
      rng_(params.seed),
      env_(std::move(maze), environmentSettingsOf(params), rng_),
      agent_(agentSettingsOf(params)) {
    connectStepRefill();
    resetLearning();
}

Simulation::Simulation(Maze maze, const SimulationParams& learningRun, RestoreTag)
    : params_(learningRun),
      learningRunParams_(learningRun),
      episodeParams_(learningRun),
      rng_(learningRun.seed),
      env_(std::move(maze), environmentSettingsOf(learningRun), rng_),
      agent_(agentSettingsOf(learningRun)) {
    journal_.learningRun = learningRun;
    connectStepRefill();
}

Simulation::~Simulation() = default;

void Simulation::connectStepRefill() {
    if (!recreator_)
        recreator_ = std::make_unique<StepRecreator>(*this);
    history_.setStepRefill(
        [recreator = recreator_.get()](std::size_t first, std::span<StepRecord> records) {
            recreator->fill(first, records);
        });
}

void Simulation::record(RunInput input) {
    input.step = stepIndex();
    if (unrecordedBegin_) {
        // The episode beginNextEpisode() began must come before this input when the run is
        // replayed: recorded now as the restartEpisode() it was, checkpoint included.
        unrecordedBegin_ = false;
        RunInput restart;
        restart.kind = RunInput::Kind::RestartEpisode;
        restart.step = input.step;
        if (!journal_.checkpoints.empty() && journal_.checkpoints.back().step == input.step &&
            journal_.checkpoints.back().inputs == journal_.inputs.size())
            ++journal_.checkpoints.back().inputs;
        journal_.inputs.push_back(std::move(restart));
    }
    journal_.inputs.push_back(std::move(input));
}

void Simulation::beginNextEpisode() {
    if (episodeRunning_)
        return;
    beginEpisode();
    unrecordedBegin_ = true;
}

void Simulation::updateParams(const SimulationParams& params) {
    if (params == params_)
        return;
    RunInput input;
    input.kind = RunInput::Kind::Params;
    input.params = params;
    record(std::move(input));
    applyParams(params);
}

void Simulation::applyParams(const SimulationParams& params) {
    params_ = params;
    agent_.setSettings(agentSettingsOf(params_));
    env_.setSettings(environmentSettingsOf(params_));
}

void Simulation::resetLearning() {
    learningRunParams_ = params_;
    agent_.setSettings(agentSettingsOf(params_));
    agent_.reset();
    env_.setSettings(environmentSettingsOf(params_));
    rng_.reseed(params_.seed);
    history_.clear();
    history_.setValueReplayRule(valueReplayRuleOf(learningRunParams_));
    recreator_->clear();
    env_.endRun();
    journal_ = RunJournal{};
    journal_.learningRun = learningRunParams_;
    stepsBefore_ = 0;
    episodeRunning_ = false;
    unrecordedBegin_ = false;
    episodeNumber_ = 0;
    // The robot senses where it stands as the run begins: the same random numbers, in the same
    // order, as sensing at the first step would draw.
    beginEpisode();
}

void Simulation::setQTable(const QTable& table) {
    if (table.stateCount() != agent_.encoder().stateCount())
        agent_.setQTable(table);  // throws, before anything is recorded
    RunInput input;
    input.kind = RunInput::Kind::QTable;
    input.qTable = table.values();
    record(std::move(input));
    doSetQTable(table);
}

void Simulation::doSetQTable(const QTable& table) {
    agent_.setQTable(table);
    tableFed_ = true;
    if (episodeRunning_ && history_.currentEpisode().stepCount == 0) {
        history_.feedStartTable(table.values());
        tableFed_ = false;
    }
    // Steps already recorded in this episode would replay from the wrong table: start afresh.
    if (episodeRunning_ && history_.currentEpisode().stepCount > 0)
        doRestartEpisode();
}

void Simulation::setTau(double tau) {
    RunInput input;
    input.kind = RunInput::Kind::Tau;
    input.tau = tau;
    record(std::move(input));
    agent_.setTau(tau);
}

void Simulation::restartEpisode() {
    RunInput input;
    input.kind = RunInput::Kind::RestartEpisode;
    record(std::move(input));
    doRestartEpisode();
}

void Simulation::doRestartEpisode() {
    if (episodeRunning_) {
        if (history_.currentEpisode().stepCount == 0) {
            // Not a single step: begin the same episode again on a fresh world.
            history_.discardEmptyEpisode();
            --episodeNumber_;
        } else {
            history_.currentEpisode().finished = true;
            history_.currentEpisode().setFinalPose(robotPose());
        }
    }
    episodeRunning_ = false;
    beginEpisode();
}

bool Simulation::allEpisodesDone() const {
    return !episodeRunning_ && episodeNumber_ >= params_.episodes;
}

void Simulation::checkpointIfDue() {
    const std::size_t step = stepIndex();
    if (!journal_.checkpoints.empty() &&
        step - journal_.checkpoints.back().step < journal_.checkpointSpacingSteps)
        return;
    journal_.addCheckpoint({.step = step,
                            .episode = episodeNumber_ + 1,
                            .inputs = journal_.inputs.size(),
                            .params = params_,
                            .pose = env_.maze().start.pose(),
                            .qTable = agent_.learnedState(),
                            .tau = agent_.tau(),
                            .rng = rng_.state()});
}

void Simulation::beginEpisode() {
    checkpointIfDue();
    ++episodeNumber_;
    episodeParams_ = params_;
    history_.beginEpisode(episodeNumber_, agent_.qTable().values(), tableFed_);
    tableFed_ = false;
    episodeRunning_ = true;
    agent_.startEpisode(env_.reset().distances);  // step 1: sense on a fresh world
    history_.currentEpisode().traceDecay = agent_.episodeTraceDecay();
}

std::unique_ptr<Simulation> Simulation::restore(Maze maze, const RunJournal& journal,
                                                std::size_t checkpoint, History before) {
    if (checkpoint >= journal.checkpoints.size())
        throw std::invalid_argument("no checkpoint " + std::to_string(checkpoint));
    const RunCheckpoint& at = journal.checkpoints[checkpoint];
    if (before.size() > at.step || at.inputs > journal.inputs.size() || at.episode < 1)
        throw std::invalid_argument("the checkpoint does not fit its run");
    std::unique_ptr<Simulation> sim(new Simulation(std::move(maze), journal.learningRun, {}));
    sim->applyParams(at.params);
    if (!sim->agent_.setLearnedState(at.qTable))
        throw std::invalid_argument("the checkpoint's learned values do not fit its learner");
    sim->agent_.setTau(at.tau);
    if (!sim->rng_.setState(at.rng))
        throw std::invalid_argument("the checkpoint's generator state is not one");
    sim->stepsBefore_ = at.step - before.size();
    sim->history_ = std::move(before);
    sim->history_.setValueReplayRule(valueReplayRuleOf(journal.learningRun));
    sim->connectStepRefill();  // `before` came without one
    sim->tableFed_ = true;     // the checkpoint's table begins a stretch of its own
    sim->journal_.checkpoints.assign(
        journal.checkpoints.begin(),
        journal.checkpoints.begin() + static_cast<std::ptrdiff_t>(checkpoint) + 1);
    // The spacing in effect at the journal's end: right for its last checkpoint, the one a run
    // goes on from (at an earlier one, a replay only re-creates steps it already has).
    sim->journal_.checkpointSpacingSteps = journal.checkpointSpacingSteps;
    sim->journal_.inputs.assign(journal.inputs.begin(),
                                journal.inputs.begin() + static_cast<std::ptrdiff_t>(at.inputs));
    sim->episodeNumber_ = at.episode - 1;
    sim->beginEpisode();  // the checkpoint is the journal's last: no new one is due
    return sim;
}

bool Simulation::replayInputs(const RunJournal& source, std::size_t untilStep,
                              const ReplayObserver& onStep) {
    // This journal mirrors the source's: its inputs so far are the source's first ones.
    for (std::size_t next = journal_.inputs.size();;) {
        while (next < source.inputs.size() && source.inputs[next].step == stepIndex()) {
            const RunInput& input = source.inputs[next++];
            switch (input.kind) {
                case RunInput::Kind::Params:
                    updateParams(input.params);
                    break;
                case RunInput::Kind::RestartEpisode:
                    restartEpisode();
                    break;
                case RunInput::Kind::QTable: {
                    if (input.qTable.size() != agent_.qTable().values().size())
                        return false;
                    setQTable(QTable(input.qTable));
                    break;
                }
                case RunInput::Kind::Tau:
                    setTau(input.tau);
                    break;
            }
        }
        if (next < source.inputs.size() && source.inputs[next].step < stepIndex())
            return false;
        if (stepIndex() >= untilStep)
            return true;
        if (onStep) {
            const SonarScan before = currentScan();
            DecisionDetail detail;
            step({}, &detail);
            onStep(detail, before);
        } else {
            step();
        }
    }
}

StepRecord Simulation::recordBefore(const AgentDecision& decision) const {
    const Pose2 pose = env_.robotPose();
    StepRecord record;
    record.xM = static_cast<float>(pose.positionM.x());
    record.yM = static_cast<float>(pose.positionM.y());
    record.headingDeg = static_cast<float>(wrappedHeadingDeg(pose.headingRad));
    record.tEpisodeS = static_cast<float>(env_.episodeTimeS());
    record.readingsMm = decision.distances.wholeMillimetres();
    record.state = static_cast<std::uint8_t>(decision.state);
    record.tau = decision.tau;
    if (decision.zones.subHealth)
        record.flags |= StepRecord::kSubHealthBefore;
    if (decision.zones.protectionZone)
        record.flags |= StepRecord::kProtectionZone;
    return record;
}

void Simulation::recordAfter(const AgentDecision& decision, const EnvironmentStep& outcome,
                             const AgentLearning& learning, StepRecord& record) {
    EpisodeRecord& episode = history_.currentEpisode();
    record.action = decision.action;
    record.nextState = static_cast<std::uint8_t>(learning.nextState);
    record.nextReadingsMm = outcome.observation.distances.wholeMillimetres();
    record.reward = learning.reward;
    const LearnerKind learner = agent_.learner();
    record.update =
        changesOneValue(learner) || learnsNetwork(learner) ? learning.qAfter : learning.valueStep;
    if (decision.protection) {
        record.flags |= StepRecord::kProtection;
        ++episode.backwardMoves;
    }
    if (learning.learned)
        record.flags |= StepRecord::kLearned;
    if (outcome.collided) {
        record.flags |= StepRecord::kCollided;
        ++episode.collisions;
    }
    if (learning.subHealth)
        record.flags |= StepRecord::kSubHealth;
    if (outcome.terminated)
        record.flags |= StepRecord::kEscaped;
    if (outcome.truncated)
        record.flags |= StepRecord::kTruncated;
    history_.append(record);
}

StepRecord Simulation::step(const std::function<void(const Pose2&)>& onSubstep,
                            DecisionDetail* detail) {
    if (!episodeRunning_)
        beginEpisode();
    unrecordedBegin_ = false;  // a step begins an episode as beginNextEpisode() did
    const AgentDecision decision = agent_.decide(rng_);  // steps 2-5
    StepRecord record = recordBefore(decision);
    // What a many-value update changed is worked out for "This step" only, from a copy before.
    const bool listChanges =
        detail && (usesTraces(agent_.learner()) || learnsLinearWeights(agent_.learner()));
    const std::vector<double> valuesBefore =
        listChanges ? agent_.qTable().values() : std::vector<double>{};
    const EnvironmentStep outcome = env_.step(decision.action, onSubstep);  // steps 6-7
    const AgentLearning learning =                                          // steps 7-10
        agent_.learn(decision, outcome.observation.distances, outcome.terminated, rng_);
    recordAfter(decision, outcome, learning, record);

    if (outcome.terminated || outcome.truncated) {
        EpisodeRecord& episode = history_.currentEpisode();
        episode.escaped = outcome.terminated;
        episode.finished = true;
        episode.setFinalPose(env_.robotPose());
        episodeRunning_ = false;
    }
    if (detail) {
        detail->record = record;
        detail->probabilities = decision.probabilities;
        detail->qBefore = learning.qBefore;
        detail->qAfter = learning.qAfter;
        detail->valueStep = learning.valueStep;
        detail->traceDecay = learning.traceDecay;
        detail->bootstrap = learning.bootstrap;
        detail->target = learning.target;
        detail->rankState = decision.rankState;
        detail->terminated = outcome.terminated;
        detail->truncated = outcome.truncated;
        detail->learner = agent_.learner();
        detail->trainedBatch = learning.trainedBatch;
        detail->batchLoss = learning.batchLoss;
        detail->changes.clear();
        if (listChanges && learning.learned)
            detail->changes = changedValues(decision, valuesBefore);
    }
    return record;
}

std::vector<ValueChange> Simulation::changedValues(const AgentDecision& decision,
                                                   const std::vector<double>& before) const {
    const std::vector<double>& after = agent_.qTable().values();
    std::vector<ValueChange> changes;
    const auto add = [&](std::size_t index, double weight) {
        if (after[index] == before[index])
            return;
        changes.push_back({.row = static_cast<int>(index / kLearnedActionCount),
                           .action = static_cast<Action>(index % kLearnedActionCount),
                           .weight = weight,
                           .before = before[index],
                           .after = after[index]});
    };
    if (usesTraces(agent_.learner())) {
        for (std::size_t index : agent_.traces().active())
            add(index, agent_.traces().trace(index));
        return changes;
    }
    const LinearFeatures& features = agent_.linearFeatures();
    std::vector<double> phi(static_cast<std::size_t>(features.count()));
    features.compute(decision.distances.inWholeMillimetres(), phi);
    for (int f = 0; f < features.count(); ++f)
        add(qTableIndex(f, actionIndex(decision.action)), phi[static_cast<std::size_t>(f)]);
    return changes;
}

const EpisodeRecord& Simulation::runEpisode() {
    if (!episodeRunning_)
        beginEpisode();
    const std::size_t index = history_.episodes().size() - 1;
    while (episodeRunning_)
        step();
    return history_.episodes()[index];
}

void Simulation::runAll() {
    if (episodeRunning_)
        runEpisode();
    while (episodeNumber_ < params_.episodes)
        runEpisode();
}

}  // namespace qnav
