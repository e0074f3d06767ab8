#include "core/sim/Simulation.h"

#include "core/sim/ParamRegistry.h"

#include <cmath>
#include <stdexcept>

namespace qnav {

namespace {

SonarSettings sonarSettingsOf(const SimulationParams& p) {
    SonarSettings s;
    s.raysPerCone = p.sonarRays;
    s.noiseSigmaMm = p.sonarNoiseMm;
    return s;
}

PhysicsSettings physicsSettingsOf(const SimulationParams& p) {
    PhysicsSettings s;
    s.stepHz = p.physicsHz;
    s.driveSpeedMps = p.driveSpeedMmS / 1000.0;
    s.turnSpeedRadps = degToRad(p.turnSpeedDegS);
    return s;
}

std::uint16_t toReadingMm(double mm) {
    return static_cast<std::uint16_t>(std::clamp(std::lround(mm), 0L, 65535L));
}

float headingInDegrees(double headingRad) {
    double deg = std::remainder(radToDeg(headingRad), 360.0);  // [-180, 180]
    if (deg <= -180.0)
        deg += 360.0;
    return static_cast<float>(deg);
}

}  // namespace

Simulation::Simulation(Maze maze, SimulationParams params)
    : maze_(std::move(maze)),
      params_(params),
      activeParams_(params),
      encoder_(params.encoding, params.subHealthMm, params.farMm),
      sonar_(sonarSettingsOf(params)),
      rng_(params.seed),
      q_(encoder_.stateCount()) {
    resetLearning();
}

Simulation::~Simulation() = default;

bool Simulation::updateParams(const SimulationParams& params) {
    bool needsReset = false;
    for (const auto& spec : parameterSpecs())
        if (spec.needsReset && spec.get(params) != spec.get(activeParams_))
            needsReset = true;
    params_ = params;
    // What acts at once: everything not marked needsReset. The encoder keeps the active
    // encoding but follows the distance thresholds, which do not change the state count.
    encoder_ = StateEncoder(activeParams_.encoding, params_.subHealthMm, activeParams_.farMm);
    sonar_ = SonarModel(sonarSettingsOf(params_));
    return !needsReset;
}

void Simulation::resetLearning() {
    activeParams_ = params_;
    encoder_ = StateEncoder(params_.encoding, params_.subHealthMm, params_.farMm);
    sonar_ = SonarModel(sonarSettingsOf(params_));
    rng_.reseed(params_.seed);
    q_ = QTable(encoder_.stateCount());
    tau_ = params_.tau0;
    history_.clear();
    world_.reset();
    retiredCounters_ = {};
    episodeRunning_ = false;
    episodeNumber_ = 0;
    stepInEpisode_ = 0;
    episodeTimeS_ = 0.0;
    hasPendingAction_ = false;
    lastWasProtection_ = false;
}

void Simulation::setQTable(const QTable& table) {
    if (table.stateCount() != encoder_.stateCount())
        throw std::invalid_argument("the Q-table has " + std::to_string(table.stateCount()) +
                                    " states; the " +
                                    std::string(encodingName(encoder_.encoding())) +
                                    " encoding has " + std::to_string(encoder_.stateCount()));
    q_ = table;
    if (episodeRunning_)
        history_.currentEpisode().initialQ = q_.values();
    // Steps already recorded in this episode would replay from the wrong table: start afresh.
    if (episodeRunning_ && history_.currentEpisode().stepCount > 0)
        restartEpisode();
}

void Simulation::restartEpisode() {
    if (episodeRunning_) {
        history_.currentEpisode().finished = true;
        history_.currentEpisode().finalPose = robotPose();
    }
    episodeRunning_ = false;
    beginEpisode();
}

bool Simulation::allEpisodesDone() const {
    return !episodeRunning_ && episodeNumber_ >= params_.episodes;
}

Pose2 Simulation::robotPose() const {
    return world_ ? world_->robotPose() : maze_.start.pose();
}

PhysicsCounters Simulation::physicsCounters() const {
    PhysicsCounters total = retiredCounters_;
    if (world_) {
        total.worldSteps += world_->counters().worldSteps;
        total.rayCasts += world_->counters().rayCasts;
    }
    return total;
}

SonarScan Simulation::idealScanAt(const Pose2& pose) const {
    SonarSettings settings = sonarSettingsOf(params_);
    settings.noiseSigmaMm = 0.0;
    Rng unused(0);
    if (world_)
        return SonarModel(settings).scan(*world_, pose, unused, true);
    const PhysicsWorld world(maze_, physicsSettingsOf(params_));
    return SonarModel(settings).scan(world, pose, unused, true);
}

void Simulation::beginEpisode() {
    if (world_) {
        retiredCounters_.worldSteps += world_->counters().worldSteps;
        retiredCounters_.rayCasts += world_->counters().rayCasts;
    }
    // A fresh world every episode: Box2D reproduces a run only from a fresh world.
    world_ = std::make_unique<PhysicsWorld>(maze_, physicsSettingsOf(params_));
    ++episodeNumber_;
    stepInEpisode_ = 0;
    episodeTimeS_ = 0.0;
    lastWasProtection_ = false;
    hasPendingAction_ = false;
    history_.beginEpisode(episodeNumber_, q_.values());
    episodeRunning_ = true;
    sense();
}

void Simulation::sense() {
    scan_ = sonar_.scan(*world_, world_->robotPose(), rng_, scanRear_);
    observation_ = scan_.grouped();
    state_ = encoder_.encode(observation_);
}

ActionProbabilities Simulation::policyProbabilities(int state, const GroupedDistances& d,
                                                    double tau) const {
    switch (params_.policy) {
        case PolicyKind::Random:
            return kUniformProbabilities;
        case PolicyKind::LargestDistance:
            return largestDistanceProbabilities(d);
        case PolicyKind::Learned:
            break;
    }
    return params_.exploration == ExplorationKind::Boltzmann
               ? boltzmannProbabilities(q_.row(state), tau)
               : epsilonGreedyProbabilities(q_.row(state), params_.epsilon);
}

MotionResult Simulation::execute(Action action,
                                 const std::function<void(const Pose2&)>& onSubstep) {
    switch (action) {
        case Action::Left:
            return world_->turn(degToRad(params_.turnDeg), onSubstep);
        case Action::Right:
            return world_->turn(-degToRad(params_.turnDeg), onSubstep);
        case Action::Forward:
            return world_->drive(params_.forwardMm / 1000.0, onSubstep);
        case Action::Backward:
            return world_->drive(-params_.backwardMm / 1000.0, onSubstep);
    }
    return {};
}

StepRecord Simulation::step(const std::function<void(const Pose2&)>& onSubstep,
                            DecisionDetail* detail) {
    if (!episodeRunning_)
        beginEpisode();
    const Pose2 pose = world_->robotPose();
    StepRecord record;
    record.xM = static_cast<float>(pose.positionM.x());
    record.yM = static_cast<float>(pose.positionM.y());
    record.headingDeg = headingInDegrees(pose.headingRad);
    record.tEpisodeS = static_cast<float>(episodeTimeS_);
    record.readingsMm = {toReadingMm(observation_.leftMm), toReadingMm(observation_.rightMm),
                         toReadingMm(observation_.frontMm)};
    record.state = static_cast<std::uint8_t>(state_);
    record.tau = tau_;

    const int state = state_;
    const GroupedDistances before = observation_;
    const int rankState = rankStateIndex(before);
    // Protection (step 4). The guard: never two protection moves in a row. Backing up does not
    // clear an obstacle beside the robot, so without the guard a robot touching a side wall
    // would back up forever; after one protective move the learner chooses again.
    const bool protect =
        params_.protection && before.minimumMm() < params_.protectMm && !lastWasProtection_;
    ActionProbabilities probabilities{};
    Action action = Action::Backward;
    if (!protect) {
        probabilities = policyProbabilities(state, before, tau_);
        action = hasPendingAction_ ? pendingAction_ : drawAction(probabilities, rng_);
    }
    hasPendingAction_ = false;

    const MotionResult motion = execute(action, onSubstep);
    episodeTimeS_ += motion.substeps * world_->stepSeconds();
    sense();
    const GroupedDistances after = observation_;
    const bool subHealth = after.minimumMm() < params_.subHealthMm;
    const bool terminated = maze_.exit.contains(world_->robotPose().positionM);
    ++stepInEpisode_;
    const bool truncated = !terminated && stepInEpisode_ >= params_.maxSteps;

    record.action = action;
    record.nextState = static_cast<std::uint8_t>(state_);
    record.nextReadingsMm = {toReadingMm(after.leftMm), toReadingMm(after.rightMm),
                             toReadingMm(after.frontMm)};
    const double qBefore = protect ? 0.0 : q_.value(state, action);
    double bootstrap = 0.0, target = 0.0;
    if (protect) {
        record.flags |= StepRecord::kProtection;
        record.reward = 0.0;
        record.qAfter = 0.0;
        lastWasProtection_ = true;
        ++history_.currentEpisode().backwardMoves;
    } else {
        lastWasProtection_ = false;
        record.reward = params_.rewards.reward(rankState, action, subHealth);
        const double nextTau = std::max(params_.tauMin, tau_ * params_.tauDecay);
        record.qAfter = qBefore;
        if (params_.policy == PolicyKind::Learned) {
            ActionProbabilities nextProbabilities{};
            Action nextAction = Action::Left;
            if (params_.learner != LearnerKind::QLearning && !terminated) {
                nextProbabilities = policyProbabilities(state_, after, nextTau);
                if (params_.learner == LearnerKind::Sarsa) {
                    nextAction = drawAction(nextProbabilities, rng_);
                    pendingAction_ = nextAction;
                    hasPendingAction_ = true;
                }
            }
            if (!terminated)
                bootstrap =
                    bootstrapValue(params_.learner, q_, state_, nextAction, nextProbabilities);
            target = record.reward + (terminated ? 0.0 : params_.beta * bootstrap);
            record.qAfter = temporalDifferenceUpdate(qBefore, record.reward, bootstrap, terminated,
                                                     params_.eta, params_.beta);
            q_.setValue(state, action, record.qAfter);
            record.flags |= StepRecord::kLearned;
        }
        tau_ = nextTau;
    }
    if (motion.collided) {
        record.flags |= StepRecord::kCollided;
        ++history_.currentEpisode().collisions;
    }
    if (subHealth)
        record.flags |= StepRecord::kSubHealth;
    if (terminated)
        record.flags |= StepRecord::kEscaped;
    if (truncated)
        record.flags |= StepRecord::kTruncated;
    history_.append(record);

    if (terminated || truncated) {
        auto& episode = history_.currentEpisode();
        episode.escaped = terminated;
        episode.finished = true;
        episode.finalPose = world_->robotPose();
        episodeRunning_ = false;
        hasPendingAction_ = false;
    }
    if (detail) {
        detail->record = record;
        detail->probabilities = probabilities;
        detail->qBefore = qBefore;
        detail->bootstrap = bootstrap;
        detail->target = target;
        detail->rankState = rankState;
        detail->terminated = terminated;
        detail->truncated = truncated;
    }
    return record;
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
