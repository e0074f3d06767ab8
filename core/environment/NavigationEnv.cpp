#include "core/environment/NavigationEnv.h"

#include "core/robot/AmigoBot.h"

namespace qnav {

NavigationEnv::NavigationEnv(Maze maze, EnvironmentSettings settings, Rng& noise)
    : maze_(std::move(maze)), settings_(settings), sonar_(settings.sonar), noise_(noise) {}

NavigationEnv::~NavigationEnv() = default;

void NavigationEnv::setSettings(const EnvironmentSettings& settings) {
    settings_ = settings;
    sonar_ = SonarModel(settings_.sonar);
}

const Observation& NavigationEnv::reset(std::optional<std::uint64_t> seed) {
    if (seed)
        noise_.reseed(*seed);
    if (world_) {
        retiredCounters_ += world_->counters();
    }
    // A fresh world every episode: Box2D reproduces a run only from a fresh world.
    world_ = std::make_unique<PhysicsWorld>(maze_, settings_.physics);
    stepCount_ = 0;
    episodeTimeS_ = 0.0;
    sense();
    return observation_;
}

void NavigationEnv::endRun() {
    world_.reset();
    retiredCounters_ = {};
    observation_ = {};
    stepCount_ = 0;
    episodeTimeS_ = 0.0;
}

EnvironmentStep NavigationEnv::step(Action action,
                                    const std::function<void(const Pose2&)>& onSubstep) {
    const MotionResult motion = execute(action, onSubstep);
    episodeTimeS_ += motion.substeps * world_->stepSeconds();
    sense();
    ++stepCount_;
    EnvironmentStep result;
    result.observation = observation_;
    result.terminated = maze_.exit.contains(world_->robotPose().positionM);
    result.truncated = !result.terminated && stepCount_ >= settings_.maxSteps;
    result.collided = motion.collided;
    result.substeps = motion.substeps;
    return result;
}

Pose2 NavigationEnv::robotPose() const {
    return world_ ? world_->robotPose() : maze_.start.pose();
}

PhysicsCounters NavigationEnv::physicsCounters() const {
    PhysicsCounters total = retiredCounters_;
    if (world_)
        total += world_->counters();
    return total;
}

void NavigationEnv::setScanRear(bool on) {
    scanRear_ = on;
    if (!on || observation_.scan.rearScanned)
        return;
    // The rear units are never noisy: the noise-free scan at the robot's pose has their readings.
    const SonarScan ideal = idealScanAt(robotPose());
    for (int i = amigo::kFrontSonarCount; i < amigo::kSonarUnitCount; ++i)
        observation_.scan.units[static_cast<std::size_t>(i)] =
            ideal.units[static_cast<std::size_t>(i)];
    observation_.scan.rearScanned = true;
}

SonarScan NavigationEnv::idealScanAt(const Pose2& pose) const {
    SonarSettings noiseFree = settings_.sonar;
    noiseFree.noiseSigmaMm = 0.0;
    Rng unused(0);
    if (world_)
        return SonarModel(noiseFree).scan(*world_, pose, unused, true);
    const PhysicsWorld world(maze_, settings_.physics);
    return SonarModel(noiseFree).scan(world, pose, unused, true);
}

void NavigationEnv::sense() {
    observation_.scan = sonar_.scan(*world_, world_->robotPose(), noise_, scanRear_);
    observation_.distances = observation_.scan.grouped();
}

MotionResult NavigationEnv::execute(Action action,
                                    const std::function<void(const Pose2&)>& onSubstep) {
    switch (action) {
        case Action::Left:
            return world_->turn(degToRad(settings_.turnDeg), onSubstep);
        case Action::Right:
            return world_->turn(-degToRad(settings_.turnDeg), onSubstep);
        case Action::Forward:
            return world_->drive(settings_.forwardMm / 1000.0, onSubstep);
        case Action::Backward:
            return world_->drive(-settings_.backwardMm / 1000.0, onSubstep);
    }
    return {};
}

}  // namespace qnav
