#pragma once
// A learning run as its inputs plus checkpoints, from which the deterministic simulation
// re-creates any step it made: the parameters the run began with, everything fed to it since
// (parameter changes, episode restarts, a Q-table or a temperature put in), each at the step
// count when it came, and now and then a checkpoint where an episode began (the Q-table, tau and
// the random generator's state then). From a checkpoint, replaying the inputs after it through
// the same simulation gives the same steps, bit for bit (Simulation::restore, replayInputs):
// that is how an experiment file continues where it was saved, and how the timeline explains a
// past step.
//
// Checkpoints are taken only where an episode begins, because an episode begins on a fresh Box2D
// world with the robot at the maze's start pose, the one physics state that can be made again
// exactly (a world in mid-episode keeps contacts and warm-start impulses no pose can restore).

#include "core/common/Geometry.h"
#include "core/common/Rng.h"
#include "core/params/SimulationParams.h"

#include <cstddef>
#include <vector>

namespace qnav {

/// One thing the session fed the run after it began.
struct RunInput {
    enum class Kind {
        Params,          ///< Simulation::updateParams(params)
        RestartEpisode,  ///< Simulation::restartEpisode()
        QTable,          ///< Simulation::setQTable(qTable)
        Tau,             ///< Simulation::setTau(tau)
    };
    Kind kind = Kind::Params;
    std::size_t step = 0;        ///< the run's step count when it came (Simulation::stepIndex())
    SimulationParams params;     ///< for Params
    std::vector<double> qTable;  ///< for QTable, row-major
    double tau = 0.0;            ///< for Tau
    bool operator==(const RunInput&) const = default;
};

/// The run's state where an episode began, before its first sensing.
struct RunCheckpoint {
    std::size_t step = 0;     ///< the run's step count (the episode's first step, 0-based)
    int episode = 1;          ///< the episode that begins here (1-based)
    std::size_t inputs = 0;   ///< how many of the journal's inputs came before it
    SimulationParams params;  ///< in effect (the last updateParams)
    Pose2 pose;               ///< the robot's pose: the maze's start pose
    /// What the agent had learned (Agent::learnedState): the Q-table or linear Q's weights
    /// row-major, or DQN's whole state (its networks, Adam's moments and the replay ring).
    std::vector<double> qTable;
    double tau = 0.0;
    Rng::State rng;  ///< the generator before the episode's first sensing
    bool operator==(const RunCheckpoint& other) const {
        return step == other.step && episode == other.episode && inputs == other.inputs &&
               params == other.params && pose.positionM == other.pose.positionM &&
               pose.headingRad == other.pose.headingRad && qTable == other.qTable &&
               tau == other.tau && rng == other.rng;
    }
};

struct RunJournal {
    /// A checkpoint is taken where an episode begins once this many steps have been made since
    /// the last one (and always at the run's first episode): re-creating a step replays at most
    /// this many steps plus an episode.
    static constexpr std::size_t kCheckpointSteps = 4096;
    /// When a checkpoint would make more than this many, every other one goes (the first and the
    /// last stay) and the spacing doubles: a long run's journal stays within a few megabytes
    /// (about 3 KB a checkpoint), and re-creating a step of it replays at most twice as far.
    static constexpr std::size_t kMaxCheckpoints = 1024;

    SimulationParams learningRun;  ///< what the run began with (Simulation::resetLearning)
    /// The steps between checkpoints now: kCheckpointSteps times a power of two.
    std::size_t checkpointSpacingSteps = kCheckpointSteps;
    std::vector<RunCheckpoint> checkpoints;  ///< in step order
    std::vector<RunInput> inputs;            ///< in the order they came

    /// The last checkpoint at or before step `step` (there is always one at step 0).
    std::size_t checkpointBefore(std::size_t step) const;
    /// Appends `checkpoint`, thinning the checkpoints when there are too many (see above).
    void addCheckpoint(RunCheckpoint checkpoint);
};

}  // namespace qnav
