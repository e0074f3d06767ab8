#pragma once
// Runs a core Simulation for the GUI on a fixed frame clock. Each frame (16 ms) it advances the
// simulation by wall time x speed, in whole physics sub-steps, and never spends more than
// kFrameBudgetMs of the frame on simulating, so the window stays responsive at every speed; at
// "as fast as possible" it runs as many decisions as fit in that budget. The simulation runs on
// the GUI thread on purpose: a run stays one deterministic sequence, and the views read it without
// locks or copies.

#include "core/config/ParamRegistry.h"
#include "core/maze/Maze.h"
#include "core/runner/Simulation.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <vector>

namespace qnav {

class SimulationController : public QObject {
    Q_OBJECT
  public:
    /// Playback speeds as multiples of real time; the last is "as fast as possible".
    static const std::vector<double>& speeds();
    static QString speedLabel(int index);
    /// The speeds as the command line takes them: "0.25, 0.5, 1, 2, 5, 10, 50 or max".
    static QString speedChoicesText();
    /// The index in speeds() of a speed written as speedChoicesText() says, or -1.
    static int speedIndexOf(const QString& text);
    static constexpr int kFrameIntervalMs = 16;
    /// The simulation's share of a frame. The rest is left for the views to update and the maze
    /// view to repaint (about 1 and 5 ms measured), so that no event holds the GUI thread for a
    /// whole frame; chart refreshes run as events of their own (RunPresenter).
    static constexpr int kFrameBudgetMs = 6;
    /// What a whole frame (simulating, the views' update, the repaint) should stay under. When
    /// the views cost more (a full-screen window, presentation mode, zoomed-in cones), the
    /// simulation's share shrinks to keep the frame under it, down to kMinFrameBudgetMs.
    static constexpr double kFrameTargetMs = 12.0;
    static constexpr double kMinFrameBudgetMs = 1.0;
    /// The simulating budget left when the views cost `viewCostMs` a frame.
    static double frameBudgetFor(double viewCostMs);
    /// The maze view reports what its repaint cost; with the views' update after the last frame
    /// (measured here) and smoothed over frames, it sets frameBudgetMs().
    void reportRepaintMs(double milliseconds);
    double frameBudgetMs() const { return frameBudgetFor(viewCostMs_); }

    explicit SimulationController(QObject* parent = nullptr);
    ~SimulationController() override;

    // --- the experiment -------------------------------------------------------------------
    /// Replaces the maze (and restarts learning). The previous maze stays if this throws.
    void setMaze(const Maze& maze, const QString& path);
    /// Replaces the maze but keeps what was learned: the new simulation gets the old Q-table and
    /// tau, and the episode restarts on the new maze (for the maze editor). Keeps running if it
    /// was. The previous maze stays if this throws.
    void replaceMazeKeepingLearning(const Maze& maze, const QString& path);
    /// Takes a saved run re-created (core/formats/SavedRun.h: recreateRun) on `maze` as the
    /// session: paused where it was saved, its last decision shown, the views rebuilt from its
    /// history. `params` are the edited ones saved with it (some may still be pending).
    void adoptSavedRun(const Maze& maze, const QString& path, const SimulationParams& params,
                       std::unique_ptr<Simulation> run);
    const Maze& maze() const { return maze_; }
    QString mazePath() const { return mazePath_; }
    /// New parameters. Each acts when its ParamSpec::timing says: at once, from the next
    /// episode, or after resetLearning(); until then it is pending.
    void setParams(const SimulationParams& params);
    const SimulationParams& params() const { return params_; }
    /// The edited keys of `timing` that the run does not use yet (registry order).
    std::vector<const ParamSpec*> pendingKeys(ParamTiming timing) const;
    Simulation& simulation() { return *simulation_; }
    const Simulation& simulation() const { return *simulation_; }

    // --- running ----------------------------------------------------------------------------
    bool isRunning() const { return running_; }
    int speedIndex() const { return speedIndex_; }
    bool pauseAtEpisodeEnd() const { return pauseAtEpisodeEnd_; }
    /// Set a reason that blocks running (e.g. an invalid maze in the editor); empty clears it.
    void setRunBlocker(const QString& reason);
    QString runBlocker() const { return runBlocker_; }

    /// Runs `count` decisions at once (no animation), e.g. for --steps and tests; stops early
    /// when the episodes are done and pauseAtEpisodeEnd() is on, as running does.
    void runSteps(int count);

    // --- what to draw -----------------------------------------------------------------------
    /// The robot pose to draw now: mid-motion while a move is being animated.
    Pose2 displayPose() const;
    /// The scan that goes with displayPose(): the last one taken, or while a move is being
    /// animated, the noise-free scan at the pose drawn (the robot senses only between moves, but
    /// cones must never reach through walls the drawn robot has come close to).
    SonarScan displayScan() const;
    /// True while a move's sub-steps are being shown (displayPose() is between two decisions).
    bool animatingMove() const;
    bool hasDecision() const { return hasDecision_; }
    const DecisionDetail& lastDecision() const { return lastDecision_; }
    /// The scan the last decision was taken from (before its move).
    const SonarScan& lastDecisionScan() const { return lastDecisionScan_; }
    int escapes() const { return escapes_; }
    /// Decisions per second over the last second of running (0 when paused).
    double decisionsPerSecond() const { return decisionsPerSecond_; }
    /// Wall time the last frame spent simulating, milliseconds.
    double lastFrameWorkMs() const { return lastFrameWorkMs_; }

    /// The memory budget of the run's history: at most `residentBytes` of step records stay in
    /// resident memory, the older ones go into a file in `directory` mapped into memory, read
    /// back exactly whenever the timeline, a chart zoom or an export asks (History::
    /// keepHistoryResidentWithin). Applies to this run from now on and to every later one; 0 keeps
    /// everything in memory.
    /// The file holds at most `storeBytes`: when it is full, its oldest steps are let go and
    /// made again from the run's checkpoints whenever they are read (core/runner/
    /// StepRecreator.h), so neither memory nor disk grows further however long the run. Only
    /// when nothing can be let go (a file smaller than the resident budget) does the run pause
    /// and say so (Run then refuses until Reset learning or another run).
    void setHistoryMemoryBudget(std::size_t residentBytes, const QString& directory,
                                std::size_t storeBytes = MappedChunkStore::kDefaultCapacityBytes);
    /// Gives `history` (of a run being re-created, on any thread) this session's memory budget,
    /// so that a reopened run is held as a live one is. Throws std::runtime_error naming the
    /// folder when the store cannot be made (the history then stays on the heap).
    void prepareHistory(History& history) const;
    /// The history's store is full and could let nothing go (see setHistoryMemoryBudget): why
    /// running is refused.
    bool historyFull() const;
    /// Sends the history's old steps out of resident memory again (after a reader walked them).
    void evictOldHistory() { simulation_->evictOldHistory(); }

  public slots:
    void run();
    void pause();
    void toggleRun();
    void stepOnce();
    void resetEpisode();
    void resetLearning();
    void setSpeedIndex(int index);
    void setPauseAtEpisodeEnd(bool on) { pauseAtEpisodeEnd_ = on; }
    /// One frame's worth of work; called by the frame timer (public for tests and benchmarks).
    void advanceFrame(double wallSeconds);

  signals:
    void mazeChanged();
    void learningReset();
    /// One or more decisions were made since the last signal.
    void stepped();
    /// The drawn pose moved (animation or step).
    void frameAdvanced();
    void runningChanged(bool running);
    void paramsChanged();
    void speedChanged(int index);
    void episodeFinished(int episode, bool escaped, int steps);
    /// adoptSavedRun has made a saved run the session (after its other signals).
    void savedRunAdopted();
    /// Running was asked for and refused (runBlocker()); message() says why.
    void runRefused();
    void message(const QString& text);

  private slots:
    void onFrameTimer();

  private:
    /// A new run: no escapes counted.
    void clearRunCounters();
    /// Makes `next` the simulation, forgetting the last decision's animation.
    void adoptSimulation(std::unique_ptr<Simulation> next);
    /// Forgets the sub-step poses and pending time of the last decision.
    void clearAnimation();
    /// Tells the views the episode (and, with `learningToo`, the learning) starts over.
    void announceRestart(bool learningToo);
    /// One decision; records its sub-step poses when `animate`. Returns false at a pause point.
    bool decide(bool animate);
    /// Says how the episode that just ended ended, and what Space does next.
    void announceEpisodeEnd(bool pausing);

    Maze maze_;
    QString mazePath_;
    std::size_t historyBudgetBytes_ = 0;
    std::size_t historyStoreBytes_ = 0;
    QString historyStoreDirectory_;
    QString historyFullText() const;
    /// Puts the history budget on `simulation` (a message when the store cannot be made).
    void applyHistoryBudget(Simulation& simulation);
    SimulationParams params_;
    std::unique_ptr<Simulation> simulation_;
    QTimer frameTimer_;
    QElapsedTimer frameClock_;
    bool running_ = false;
    int speedIndex_ = 2;
    bool pauseAtEpisodeEnd_ = true;
    QString runBlocker_;
    double pendingSimSeconds_ = 0.0;   ///< simulated time owed to the animation
    std::vector<Pose2> substepPoses_;  ///< the move being animated
    std::size_t substepCursor_ = 0;    ///< poses of substepPoses_ already shown
    bool hasDecision_ = false;
    DecisionDetail lastDecision_;
    SonarScan lastDecisionScan_;
    int escapes_ = 0;
    double decisionsPerSecond_ = 0.0;
    double lastFrameWorkMs_ = 0.0;
    double viewCostMs_ = 0.0;     ///< smoothed (see reportRepaintMs)
    double viewsUpdateMs_ = 0.0;  ///< the views' update after the last timed frame
    int decisionsThisSecond_ = 0;
    QElapsedTimer rateClock_;
};

}  // namespace qnav
