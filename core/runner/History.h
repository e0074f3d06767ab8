#pragma once
// Everything a run has done: a compact record per step and a record per episode. Owned by the
// Simulation; readers (CSV writer, GUI charts and timeline) take a const reference and walk it
// with a QTableCursor, which rebuilds the Q-table after each step.
//
// The Q-table an episode began with is the table after the previous episode's last step, unless
// one was put in (Simulation::setQTable) or the history begins there; so whole tables are kept
// only at those episodes ("fed" tables, all kept) and, so that a cursor can start near any step,
// now and then at others (at least every startTableSpacingSteps() steps; when there would be more
// than 1024 of them, every other one goes and the spacing doubles: about 150 KB of tables for
// any run, and a cursor never walks further than the spacing plus an episode). Both logs
// have fixed-size records, so a history of any length can keep its old ones out of resident
// memory (keepResidentWithin): what stays on the heap no longer grows with the run.

#include "core/common/ChunkedLog.h"
#include "core/common/Geometry.h"
#include "core/learning/EligibilityTraces.h"
#include "core/learning/LinearFeatures.h"
#include "core/learning/TemporalDifference.h"
#include "core/runner/StepRecord.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

namespace qnav {

/// Plain bytes (trivially copyable), so that old episodes can live in a mapped store.
struct EpisodeRecord {
    int episode = 1;  ///< 1-based
    bool escaped = false;
    bool finished = false;      ///< escaped or truncated
    std::size_t firstStep = 0;  ///< index into History::steps()
    std::size_t stepCount = 0;
    int collisions = 0;
    int backwardMoves = 0;
    /// Trace learners: beta * lambda as the episode began, the factor its traces decay by.
    double traceDecay = 0.0;
    /// The pose after its last step (kept as numbers: Eigen's vector is not plain bytes).
    double finalXM = 0.0, finalYM = 0.0, finalHeadingRad = 0.0;
    Pose2 finalPose() const { return {Vec2(finalXM, finalYM), finalHeadingRad}; }
    void setFinalPose(const Pose2& pose) {
        finalXM = pose.positionM.x();
        finalYM = pose.positionM.y();
        finalHeadingRad = pose.headingRad;
    }
};

/// What a run's values are and how a step changes them, for rebuilding them from the steps
/// (QTableCursor): fixed for a learning run (its learner, trace kind and features act only
/// after a reset), set by the Simulation when the run begins.
struct ValueReplayRule {
    LearnerKind learner = LearnerKind::QLearning;
    TraceKind traces = TraceKind::Replacing;  ///< the trace learners'
    LinearFeatureSettings features;           ///< linear Q's
    bool operator==(const ValueReplayRule&) const = default;
};

/// The Q-table (row-major) an episode began with, kept for some episodes (see above).
struct StartTable {
    std::size_t episodeIndex = 0;  ///< 0-based, into History::episodes()
    bool fed = false;              ///< put in, or the history's first: never thinned out
    std::vector<double> values;
};

class History {
  public:
    /// How often starting tables are kept besides the fed ones (see above); tests choose
    /// small numbers to see the thinning without millions of steps.
    struct StartTablePolicy {
        std::size_t spacingSteps = 4096;
        std::size_t maxPeriodic = 1024;
    };
    History() = default;
    explicit History(StartTablePolicy policy)
        : policy_(policy), startTableSpacingSteps_(policy.spacingSteps) {}

    const ChunkedLog<StepRecord>& steps() const { return steps_; }
    using EpisodeLog = ChunkedLog<EpisodeRecord, 10>;
    const EpisodeLog& episodes() const { return episodes_; }
    std::size_t size() const { return steps_.size(); }

    void clear();
    /// How the steps change the values (kept by clear(): the run that begins sets its own).
    const ValueReplayRule& valueReplayRule() const { return valueReplayRule_; }
    void setValueReplayRule(const ValueReplayRule& rule) { valueReplayRule_ = rule; }
    /// Changes on every clear(), so that a reader following the history knows to start again.
    std::uint64_t generation() const { return generation_; }
    /// Begins an episode whose Q-table is `startTable`; `fed` when that table was put in since
    /// the last step (it is not the previous episode's last table), so it must be kept.
    void beginEpisode(int episode, const std::vector<double>& startTable, bool fed = false);
    /// The running episode (no step yet) begins with `table` instead: one was put in.
    void feedStartTable(const std::vector<double>& table);
    void append(const StepRecord& step);
    EpisodeRecord& currentEpisode() { return episodes_.back(); }
    /// Drops the last episode if it has no step (an episode restarted before its first step).
    void discardEmptyEpisode();

    /// The kept starting tables, in episode order (the first episode's is always among them).
    const std::vector<StartTable>& startTables() const { return startTables_; }
    /// The last kept starting table of episode `episodeIndex` or an earlier one (needs an
    /// episode): a QTableCursor walks on from there.
    const StartTable& startTableAtOrBefore(std::size_t episodeIndex) const;
    /// The starting table kept for episode `episodeIndex`, or nullptr.
    const std::vector<double>* startTableOf(std::size_t episodeIndex) const;
    /// The steps from one periodic table to the next now: the policy's, doubled at each thinning.
    std::size_t startTableSpacingSteps() const { return startTableSpacingSteps_; }

    /// Puts `other`'s episodes and their steps after these, as they were (a run re-created in
    /// pieces: core/formats/SavedRun.cpp), and takes its value replay rule (the pieces' run's).
    void appendEpisodesOf(const History& other);

    /// Frees the step records before `index` that a reader has streamed out (whole chunks only,
    /// never the latest; see ChunkedLog::releaseBefore): `qnav-cli run` writes steps.csv as it
    /// goes and keeps only the episodes' records, so its memory stays flat however long it runs.
    /// The released steps may not be read again; size() and every index stay as they were.
    void releaseStepsBefore(std::size_t index) { steps_.releaseBefore(index); }
    /// The first step still held (0 unless some were released).
    std::size_t firstHeldStep() const { return steps_.firstHeld(); }

    /// Keeps at most about `residentBytes` of step and episode records in resident memory from
    /// now on: the older ones go into the stores (files mapped into memory) and are read back
    /// from there when asked for, exactly (ChunkedLog::useStore). The GUI's bounded memory.
    /// A history that already uses stores keeps them (its records may live there): a second
    /// call only changes `residentBytes`.
    void keepResidentWithin(std::unique_ptr<MappedChunkStore> stepStore,
                            std::unique_ptr<MappedChunkStore> episodeStore,
                            std::size_t residentBytes);
    /// keepResidentWithin was called: the old records go into stores.
    bool usesStore() const { return steps_.usesStore(); }
    /// keepResidentWithin, the two stores' files made in `directory`, each holding at most
    /// `storeBytes`. Throws std::runtime_error naming the directory when it cannot.
    void keepResidentWithin(std::size_t residentBytes, const std::filesystem::path& directory,
                            std::size_t storeBytes);
    /// A store ran out of room and nothing could be let go: later records are on the heap.
    bool storeFull() const { return steps_.storeFull() || episodes_.storeFull(); }
    /// From now on, steps let go (by a full store, or releaseStepsBefore) are read by making
    /// them again with `refill` (the run's StepRecreator), and a full step store lets its oldest
    /// steps go instead of filling the heap (ChunkedLog::setRefill): only the run's checkpoints
    /// then bound how long it can grow. The episodes stay (a few dozen bytes each).
    void setStepRefill(ChunkedLog<StepRecord>::Refill refill) {
        steps_.setRefill(std::move(refill));
    }
    /// Steps let go from the full store so far, and the first step after them.
    std::size_t stepsLetGo() const {
        return steps_.chunksLetGo() * ChunkedLog<StepRecord>::kChunkSize;
    }
    std::size_t firstStoredStep() const { return steps_.firstStored(); }
    /// Sends the old records out of resident memory again after a reader walked them.
    void evictOldRecords() {
        steps_.evictOldChunks();
        episodes_.evictOldChunks();
    }

    /// Bytes held, for the memory budget.
    std::size_t memoryBytes() const;

    /// Index of the episode holding step `index`.
    std::size_t episodeOfStep(std::size_t index) const;

  private:
    /// Keeps `table` for the episode just begun, then thins the periodic tables if too many.
    void keepStartTable(const std::vector<double>& table, bool fed);

    ChunkedLog<StepRecord> steps_;
    EpisodeLog episodes_;
    StartTablePolicy policy_;
    ValueReplayRule valueReplayRule_;
    std::vector<StartTable> startTables_;
    std::size_t startTableSpacingSteps_ = StartTablePolicy{}.spacingSteps;
    bool discardedFedTable_ = false;  ///< the episode dropped last had a fed table
    std::uint64_t generation_ = 0;
};

}  // namespace qnav
