#pragma once
// A learning run as a file keeps it: its journal (the parameters it began with, every input since
// and the checkpoints where episodes began; core/runner/RunJournal.h) and how far it had got, with
// the Q-table and temperature it had there to check against. Nothing of the history is written:
// opening the file re-creates every step by running the deterministic simulation again from its
// first checkpoint, so the charts, the timeline, the trail and the run's state (Q-table, tau, the
// random generator, the robot in mid-episode) come back exactly as they were, and going on from
// there gives the same steps as never having saved. A file of 10^6 steps is about 2 MB (a
// checkpoint every 4096 steps, 7 kB each, most of it the generator's state).

#include "core/common/Issues.h"
#include "core/maze/Maze.h"
#include "core/runner/History.h"
#include "core/runner/RunJournal.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace qnav {

class Simulation;

struct SavedRun {
    RunJournal journal;
    std::size_t steps = 0;       ///< the run's step count when saved (Simulation::stepIndex())
    std::vector<double> qTable;  ///< the Q-table then (row-major), checked after re-creating
    double tau = 0.0;            ///< the temperature then, likewise
};

/// What `simulation` has done, to save.
SavedRun savedRunOf(const Simulation& simulation);

nlohmann::json savedRunToJson(const SavedRun& run);
/// Reads what savedRunToJson wrote; on failure the first problem, its place inside `value`.
Result<SavedRun> savedRunFromJson(const nlohmann::json& value);

/// Called now and then while a run is re-created with the steps done so far, out of the total.
using RecreateProgress = std::function<void(std::size_t done, std::size_t total)>;

/// How recreateRun goes about it. Every callback is called on the calling thread only.
struct RecreateOptions {
    RecreateProgress progress;
    /// Asked now and then; true stops the re-creation (recreateRun then returns the error
    /// kRecreateCancelled), within about one stretch between checkpoints.
    std::function<bool()> cancelRequested;
    /// Called on the re-created run's history before its first step is put in, e.g. to keep it
    /// within a memory budget (History::keepResidentWithin): the steps are then never all on the
    /// heap at once.
    std::function<void(History&)> prepareHistory;
};

/// The message of the error recreateRun returns when RecreateOptions::cancelRequested said so.
inline constexpr const char* kRecreateCancelled = "cancelled";

/// The run of `saved` on `maze` made again, step for step, up to where it was saved: its whole
/// history and its state then. An error (placed "/run") when it does not replay to the saved
/// Q-table and temperature, as with a file written by a QNav whose simulation differs. The
/// stretches between checkpoints replay on every core and are put together in order as they
/// finish, at most a few at a time held apart, so the memory needed is that of the history.
Result<std::unique_ptr<Simulation>> recreateRun(const Maze& maze, const SavedRun& saved,
                                                const RecreateOptions& options = {});

}  // namespace qnav
