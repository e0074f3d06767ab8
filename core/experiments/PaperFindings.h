#pragma once
// The numbers that set one run beside the paper's claims (Section V): when the Q-values and the
// greedy policy settle, the backward moves before and after step 150, the escape, the dithering;
// and the context of many seeds that tells a typical run from a lucky one. Each number can be
// recomputed from the figures' CSV files (core/experiments/PaperFigureCsv.h); report.md states
// them (core/experiments/PaperReportMarkdown.h).

#include "core/experiments/Batch.h"
#include "core/experiments/RunAnalysis.h"
#include "core/experiments/Statistics.h"
#include "core/runner/Simulation.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace qnav {

/// Many seeds of the run's configuration, to tell a typical run from a lucky one.
/// Episode 1 of each seed summarised (the OutcomeSummary it is), and this run's place among them.
struct PaperRunContext : OutcomeSummary {
    std::uint64_t firstSeed = 1;
    std::uint64_t lastSeed = 100;
    /// Of the seeds, how many took fewer steps than this run (its rank, 0-based).
    std::size_t seedsFaster = 0;
};
PaperRunContext paperRunContext(const BatchResult& batch, std::size_t runSteps);

/// The seed of the batch whose episode 1 took the number of steps closest to the median (the
/// smallest such seed on ties): a typical run rather than a lucky one.
std::uint64_t medianRunSeed(const BatchResult& batch);

/// What it takes for this run to agree with each claim.
struct PaperClaimCriteria {
    /// "only 300 learning steps can be obtained" (Fig. 10) and "the Q values converge after 300
    /// steps": the paper's count, and how far from it a run may be and still be of the same order
    /// (a factor of 3 either way: 100 to 900 steps).
    std::size_t paperSteps = 300;
    double sameOrderFactor = 3.0;
    /// "after 150 steps, the action of moving backward has rarely appeared" (Fig. 9): the rate of
    /// backward moves after the split must be at most this fraction of the rate before it.
    double rarerFraction = 0.5;

    std::size_t fewestSameOrderSteps() const;  ///< 100 for 300 and 3
    std::size_t mostSameOrderSteps() const;    ///< 900 for 300 and 3
};

struct PaperReportOptions {
    SettleCriterion settle;
    PaperClaimCriteria criteria;
    std::size_t backwardSplitStep = 150;  ///< the paper's "after 150 steps"
    std::string mazeFile;                 ///< as the user named it
    std::string seedNote;                 ///< why this seed, e.g. "the median run of seeds 1..100"
    std::string madeBy;                   ///< the command or menu that made the report
    std::optional<PaperRunContext> context;
    /// States of Fig. 11 as encoder labels; the paper's are [2 3 1] and [2 1 3].
    std::vector<std::string> fig11States{"231", "213"};
};

/// The numbers the report states, each one recomputable from the CSV files.
struct PaperFindings {
    std::size_t steps = 0;  ///< steps of the whole run
    int collisions = 0;
    EscapeSummary escape;
    BackwardMoveSplit backward;
    std::vector<double> trailingRange;       ///< largest Q range over the settle window per step
    std::optional<std::size_t> qSettleStep;  ///< see RunAnalysis.h
    std::size_t greedySettleStep = 0;
    double minimumQ = 0.0, maximumQ = 0.0;  ///< over the whole run
    double alternationBefore = 0.0;         ///< turnAlternationFraction of steps 1..split
    double alternationAfter = 0.0;          ///< and after it
    std::size_t trajectoryEpisode = 0;      ///< 0-based episode drawn in Fig. 8 (the last)
};
PaperFindings analysePaperRun(const Simulation& simulation, const PaperReportOptions& options);

}  // namespace qnav
