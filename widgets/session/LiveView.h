#pragma once
// Keeps every view in step with the SimulationController: the robot, cones and trail in the maze
// view, the Q-table model, the "This step" text, the charts (refreshed at a bounded rate) and the
// status line; and the timeline, which scrubs back through the recorded steps and shows the robot,
// cones and Q-table as they were, until "Live" returns to the running simulation.

#include "core/runner/StepReplay.h"
#include "widgets/charts/HistoryCharts.h"
#include "widgets/charts/HistorySeries.h"

#include <QElapsedTimer>

#include <QObject>
#include <QPointer>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>

class QLabel;
class QPushButton;
class QSlider;
class QTextBrowser;

namespace qnav {

class MazeScene;
class Simulation;
class ActionValueTableModel;
class SimulationController;

class LiveView : public QObject {
    Q_OBJECT
  public:
    struct Parts {
        SimulationController* controller = nullptr;
        MazeScene* scene = nullptr;
        ActionValueTableModel* actionValueModel = nullptr;
        QTextBrowser* decisionText = nullptr;
        HistoryCharts* charts = nullptr;
        QSlider* timeline = nullptr;
        QPushButton* liveButton = nullptr;
        QLabel* timelineLabel = nullptr;
        QLabel* status = nullptr;
        /// "Running" / "Paused" / "Replaying", always in view (the status bar's left end).
        QLabel* runIndicator = nullptr;
        /// The last thing an action said ("Saved ...", "Cannot run: ..."), for kMessageMs.
        QLabel* message = nullptr;
        /// Which charts are on screen (bits of HistoryCharts::figureBit); only those refresh.
        std::function<unsigned()> visibleFigures;
    };
    static constexpr int kChartRefreshMs = 250;
    static constexpr int kMessageMs = 10000;

    LiveView(const Parts& parts, QObject* parent = nullptr);
    ~LiveView() override;

    bool scrubbing() const { return scrubIndex_ >= 0; }
    /// The replayed step (0-based), -1 when live.
    int scrubIndex() const { return scrubIndex_; }
    /// The message shown now, empty when none.
    QString messageText() const;
    const HistorySeries& series() const { return series_; }
    void setShowTrail(bool on);
    /// Redraws everything now (charts included), e.g. before a screenshot.
    void refreshAll();
    /// Refreshes the charts now (e.g. when another chart tab comes into view).
    void refreshChartsNow() { refreshCharts(true); }

    /// The step charts show only steps [firstStep, lastStep], at full resolution for that range
    /// (a zoom); showWholeRun() goes back. A reset of the run shows the whole run again.
    void showStepRange(double firstStep, double lastStep);
    void showWholeRun();

  public slots:
    /// Shows recorded step `index` (0-based) instead of the live robot.
    void showStep(int index);
    void goLive();
    /// Shows `text` where the user looks (the status bar's message), for kMessageMs.
    void showMessage(const QString& text);

    // The run keys, which act on the replay while one is shown and never make a hidden step.
    /// Space: run / pause; during a replay, back to live and run (and says so).
    void runKey();
    /// N: one decision; during a replay, the next recorded step, or back to live after the last.
    void stepKey();
    /// Left / Right: the previous / next recorded step (Left from live replays the last one;
    /// Right after the last returns to live).
    void previousStep();
    void nextStep();

  signals:
    /// The step charts now show steps [firstStep, lastStep] (1-based), or the whole run.
    void stepWindowChanged(bool zoomed, qulonglong firstStep, qulonglong lastStep);
    /// The charts were brought up to the run (at most every kChartRefreshMs while it runs, at
    /// once when it stops): other whole-run summaries refresh with them, to show the same moment.
    void chartsRefreshed();

  private slots:
    void onFrame();
    void onStepped();
    void onReset();

  private:
    void updateRobot();
    void updateTrail();
    void updateTables();
    void updateStatus();
    void updateTimeline();
    void refreshCharts(bool force);
    void updateRunIndicator();
    /// "This step" for the replayed step, re-created whole from the run's journal.
    void showReplayedDecision();
    /// "This step" for the live run: its last decision, or "no decision yet" after a reset.
    void showLiveDecision();
    /// The replayed step re-created, or none (live, or the run cannot re-create it).
    std::optional<ReplayedStep> replayedStep();

    Parts parts_;
    HistorySeries series_;
    QElapsedTimer chartClock_;
    QTimer* chartTimer_ = nullptr;  ///< refreshes the charts as an event of its own
    int scrubIndex_ = -1;
    /// Re-creates replayed steps; made for the controller's current simulation.
    std::unique_ptr<StepReplay> replay_;
    const Simulation* replaySource_ = nullptr;
    QTimer* messageTimer_ = nullptr;
    std::size_t trailEpisode_ = static_cast<std::size_t>(-1);
    std::size_t trailSteps_ = 0;
    bool showTrail_ = true;
};

}  // namespace qnav
