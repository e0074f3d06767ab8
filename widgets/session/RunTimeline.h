#pragma once
// Which moment of the run the window shows: the live simulation, or one recorded step replayed
// (the timeline slider, its Live button and label, and the run keys, which act on the replay
// while one is shown and never make a hidden step). The views follow it through
// RunPresenter; this class draws nothing but the timeline itself.

#include "core/runner/StepReplay.h"

#include <QObject>

#include <memory>
#include <optional>

class QLabel;
class QPushButton;
class QSlider;

namespace qnav {

class Simulation;
class SimulationController;

class RunTimeline : public QObject {
    Q_OBJECT
  public:
    struct Parts {
        SimulationController* controller = nullptr;
        QSlider* slider = nullptr;  ///< one position per recorded step
        QPushButton* liveButton = nullptr;
        QLabel* label = nullptr;  ///< "live · N steps" or "step i / N"
    };

    explicit RunTimeline(const Parts& parts, QObject* parent = nullptr);
    ~RunTimeline() override;

    bool replaying() const { return shownStep_ >= 0; }
    /// The replayed step (0-based), -1 when live.
    int shownStep() const { return shownStep_; }
    /// The replayed step re-created from the run's journal (its scan, probabilities, update), or
    /// none: live, or the run cannot re-create it (restored without the steps before it).
    std::optional<ReplayedStep> replayedStep();
    /// Brings the slider and its label up to the run (its length, the live end).
    void updateSlider();

  public slots:
    /// Replays recorded step `index` (0-based); pauses the run. Out of range: nothing.
    void showStep(int index);
    void goLive();

    // The run keys.
    /// Space: run / pause; during a replay, back to live and run (and says so).
    void runKey();
    /// N: one decision; during a replay, the next recorded step, or back to live after the last.
    void stepKey();
    /// Left / Right: the previous / next recorded step (Left from live replays the last one;
    /// Right after the last returns to live).
    void previousStep();
    void nextStep();

  signals:
    /// The moment shown changed: another step replayed, or back to live.
    void shownMomentChanged();
    /// The run was reset (`newMaze`: with a maze of its own): live again, nothing to replay.
    void runReset(bool newMaze);
    /// What the user should read where they look (the status bar's message).
    void message(const QString& text);

  private:
    void onRunReset(bool newMaze);

    Parts parts_;
    int shownStep_ = -1;
    /// Re-creates replayed steps; made for the controller's current simulation.
    std::unique_ptr<StepReplay> replay_;
    const Simulation* replaySource_ = nullptr;
};

}  // namespace qnav
