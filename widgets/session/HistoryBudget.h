#pragma once
// How much of a run's history the window keeps, read from the user's settings and given to the
// controller: the step records resident in memory, the file the older ones go to, and how large
// that file may grow before its oldest steps are let go (made again from the run's checkpoints
// when read). The window's policy in one place; the mechanism is the core's History.

namespace qnav {

class SimulationController;

/// The setting historyMemoryMB when unset: the run's step records kept in memory (about 3
/// million steps); with the window's own ~65 MB, QNav stays within 256 MB however long it runs
/// (scripts/soak.sh).
inline constexpr int kDefaultHistoryMemoryMB = 160;
/// The setting historyStoreMB when unset: the file the older steps go to holds at most this
/// (about 150 million steps, some 35 minutes at the fastest speed); then its oldest steps are
/// let go.
inline constexpr int kDefaultHistoryStoreMB = 8192;

/// Gives `controller` the budget the settings say (defaults above; the file in the cache
/// folder, else the temporary folder), for its run and every later one.
void applySavedHistoryBudget(SimulationController& controller);

}  // namespace qnav
