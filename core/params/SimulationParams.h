#pragma once
// Every parameter of a run in one struct (Gymnasium/mlpack style). Its defaults are those of
// core/common/ParamDefaults.h, where each is typed once; the runner hands each part its share
// (core/runner/Simulation.cpp), and the parameter registry (core/config/ParamRegistry.h) names
// every field for files and the command line.

#include "core/common/ParamDefaults.h"
#include "core/learning/Agent.h"

#include <cstdint>

namespace qnav {

struct SimulationParams {
    // Learning (the paper's Section IV.A); the kinds are the agent's defaults (the paper's).
    double eta = defaults::kEta;            ///< learning rate, 0 < eta <= 1
    double beta = defaults::kBeta;          ///< discount factor, 0 <= beta <= 1
    double tau0 = defaults::kTau0;          ///< initial Boltzmann temperature
    double tauDecay = defaults::kTauDecay;  ///< tau <- max(tau_min, tau * tau_decay)
    double tauMin = defaults::kTauMin;      ///< temperature floor
    double epsilon = defaults::kEpsilon;    ///< for exploration = epsilon_greedy
    ExplorationKind exploration = defaultAgentSettings().policy.exploration;
    LearnerKind learner = defaultAgentSettings().learner;
    double lambda = defaults::kLambda;  ///< trace learners: traces decay by beta * lambda
    TraceKind traces = defaultAgentSettings().traces;  ///< trace learners: replacing/accumulating
    int rbfCentres = defaults::kRbfCentres;            ///< linear Q: radial features per distance
    double rbfMaxMm = defaults::kRbfMaxMm;             ///< linear Q: the last radial centre
    bool linearRankFeatures = defaultAgentSettings().linearFeatures.rankFeatures;
    int dqnHidden = defaultAgentSettings().network.hiddenWidth;   ///< DQN: units per hidden layer
    int dqnLayers = defaultAgentSettings().network.hiddenLayers;  ///< DQN: hidden layers
    double dqnLearningRate = defaultAgentSettings().network.learningRate;  ///< DQN: Adam's step
    int dqnBatch = defaultAgentSettings().network.batchSize;               ///< DQN: minibatch size
    int dqnReplay = defaultAgentSettings().network.replayCapacity;        ///< DQN: replay ring size
    int dqnTargetSteps = defaultAgentSettings().network.targetSyncSteps;  ///< DQN: target sync
    PolicyKind policy = defaultAgentSettings().policy.policy;
    StateEncoding encoding = defaultAgentSettings().encoding;
    double farMm = defaults::kFarMm;  ///< binned encoding: mid/far boundary

    // States and rewards (Sections IV.B, IV.C).
    double protectMm = defaults::kProtectMm;      ///< protective backward move below this distance
    double subHealthMm = defaults::kSubHealthMm;  ///< sub-health when any distance is below this
    bool protection = defaultAgentSettings().protection;    ///< the protective backward move at all
    RewardTables rewards = defaultAgentSettings().rewards;  ///< the paper's Figs. 5 and 6

    // Actions (Section IV.B).
    double forwardMm = defaults::kForwardMm;    ///< action F
    double backwardMm = defaults::kBackwardMm;  ///< the protective move
    double turnDeg = defaults::kTurnDeg;        ///< actions L and R

    // Sensing and physics (modelling choices the paper does not need to state).
    double sonarNoiseMm = defaults::kSonarNoiseMm;  ///< Gaussian sigma of each front reading
    int sonarRays = defaults::kSonarRaysPerCone;    ///< rays per 30 degree cone
    double driveSpeedMmPerS = defaults::kDriveSpeedMmPerS;
    double turnSpeedDegPerS = defaults::kTurnSpeedDegPerS;
    double physicsHz = defaults::kPhysicsHz;  ///< fixed physics sub-steps per second

    // Episodes.
    int maxSteps = defaults::kMaxSteps;  ///< decision steps per episode (protection moves count)
    int episodes = defaults::kEpisodes;
    std::uint64_t seed = defaults::kSeed;

    bool operator==(const SimulationParams&) const = default;
};

}  // namespace qnav
