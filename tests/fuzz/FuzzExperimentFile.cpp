// Fuzz target: the experiment file (File > Open experiment): the maze, the parameters, the
// Q-table and the saved run in one JSON text. An experiment it accepts must save and reopen
// unchanged, and its run (when short enough to replay in a fuzzing budget) re-creates or is refused
// with a placed error, never a crash. Its journal is also grown past the thinning threshold
// (RunJournal::kMaxCheckpoints), as a run of millions of steps grows it: every checkpoint kept
// must keep its contents, and the thinned run must save and reopen unchanged.
#include "core/formats/ExperimentFile.h"
#include "core/runner/Simulation.h"
#include "tests/fuzz/FuzzCheck.h"

#include <algorithm>
#include <map>

namespace {

/// The run of `run` as if it had gone on with checkpoints (copies of its last one, one spacing
/// apart) until its journal thinned `extraThinnings` + 1 times; each copy's Q-table marked with
/// its number, so that a checkpoint that lost or swapped its contents shows.
void requireThinningKeepsCheckpoints(const qnav::SavedRun& run, std::size_t extraThinnings) {
    using namespace qnav;
    SavedRun grown = run;
    RunJournal& journal = grown.journal;
    // What each checkpoint must still hold after the thinning, by its step.
    std::map<std::size_t, RunCheckpoint> expected;
    for (const RunCheckpoint& c : journal.checkpoints)
        expected[c.step] = c;
    RunCheckpoint next = journal.checkpoints.back();
    next.inputs = journal.inputs.size();
    std::size_t step = std::max(next.step, grown.steps);
    const std::size_t spacingWanted = journal.checkpointSpacingSteps << (1 + extraThinnings);
    for (std::size_t added = 0; journal.checkpointSpacingSteps < spacingWanted; ++added) {
        step += journal.checkpointSpacingSteps;
        next.step = step;
        next.qTable.assign(3, static_cast<double>(added));
        expected[step] = next;
        journal.addCheckpoint(next);
    }
    grown.steps = journal.checkpoints.back().step;
    fuzz::require(journal.checkpoints.size() <= RunJournal::kMaxCheckpoints &&
                      journal.checkpoints.front().step == 0,
                  "a thinned journal keeps at most its limit, from step 0");
    for (const RunCheckpoint& kept : journal.checkpoints)
        fuzz::require(expected.contains(kept.step) && expected[kept.step] == kept,
                      "thinning keeps every checkpoint it keeps whole");
    const auto again = savedRunFromJson(savedRunToJson(grown));
    fuzz::require(again.ok() && savedRunToJson(*again) == savedRunToJson(grown),
                  "a thinned run saves and reopens unchanged");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qnav;
    const Result<Experiment> experiment = experimentFromJson(fuzz::textOf(data, size));
    fuzz::requireReaderContract(experiment);
    if (experiment.ok()) {
        const Result<Experiment> again = experimentFromJson(experimentToJson(*experiment));
        fuzz::require(again.ok() && again->maze == experiment->maze &&
                          again->params == experiment->params &&
                          again->qTable == experiment->qTable,
                      "a saved experiment reopens unchanged");
        if (experiment->run) {
            fuzz::require(
                again->run && savedRunToJson(*again->run) == savedRunToJson(*experiment->run),
                "a saved run reopens unchanged");
            requireThinningKeepsCheckpoints(*experiment->run, size % 2);
            constexpr std::size_t kMaxReplayedSteps = 2000;
            if (experiment->run->steps <= kMaxReplayedSteps) {
                const auto recreated = recreateRun(experiment->maze, *experiment->run);
                fuzz::require(recreated.ok() || (recreated.firstError() &&
                                                 recreated.firstError()->place == "/run"),
                              "a run re-creates or is refused at /run");
            }
        }
    }
    return 0;
}
