#pragma once
// The default of every run parameter, each typed once, with its unit in its name. The run's
// parameters (core/params/SimulationParams.h) and the settings of each part they are handed to
// (the agent's, the environment's, the physics', the sonar's) all start from these, so no part
// can disagree with the run about a default. The paper's own numbers are the defaults wherever
// the paper gives one; docs/algorithm.md ("Choosing the defaults") measures the others. Nothing
// here depends on anything: the lowest parts include it.

#include <cstdint>

namespace qnav::defaults {

// Learning (the paper's Section IV.A).
inline constexpr double kEta = 0.5;       ///< learning rate (the paper leaves it open)
inline constexpr double kBeta = 0.2;      ///< discount factor (the paper leaves it open)
inline constexpr double kTau0 = 0.9;      ///< initial Boltzmann temperature (paper: 0.9)
inline constexpr double kTauDecay = 0.9;  ///< tau <- tau * decay after each learning step (paper)
inline constexpr double kTauMin = 0.8;    ///< temperature floor; 0 is the paper taken literally
inline constexpr double kEpsilon = 0.1;   ///< epsilon-greedy exploration's epsilon
inline constexpr double kFarMm = 1000.0;  ///< binned encoding: the mid/far boundary
inline constexpr double kLambda = 0.8;    ///< trace learners: traces decay by beta * lambda
inline constexpr int kRbfCentres = 6;     ///< linear Q: radial features per distance
inline constexpr double kRbfMaxMm = 2000.0;  ///< linear Q: the last radial centre

// States and rewards (Sections IV.B, IV.C).
inline constexpr double kProtectMm = 170.0;    ///< protective backward move below (paper: 170)
inline constexpr double kSubHealthMm = 300.0;  ///< sub-health when any distance is below (paper)

// Actions (Section IV.B).
inline constexpr double kForwardMm = 100.0;   ///< action F (paper: 100 mm)
inline constexpr double kBackwardMm = 100.0;  ///< the protective move B (paper: 100 mm)
inline constexpr double kTurnDeg = 15.0;      ///< actions L and R (paper: 15 degrees)

// Sensing and physics (modelling choices the paper does not need to state).
inline constexpr double kSonarNoiseMm = 50.0;       ///< Gaussian sigma of each front reading
inline constexpr int kSonarRaysPerCone = 5;         ///< rays spread over each 30 degree cone
inline constexpr double kDriveSpeedMmPerS = 500.0;  ///< MobileSim's AmigoBot: 0.5 m/s
inline constexpr double kTurnSpeedDegPerS = 100.0;  ///< turning in place
inline constexpr double kPhysicsHz = 60.0;          ///< fixed physics sub-steps per second

// Episodes.
inline constexpr int kMaxSteps = 1000;  ///< decisions per episode (protection moves count)
inline constexpr int kEpisodes = 1;
inline constexpr std::uint64_t kSeed = 1;

}  // namespace qnav::defaults
