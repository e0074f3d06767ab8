#pragma once
// Experiments > Parameter sweep...: the sweep of `qnav-cli sweep` for the open maze and
// parameters. Up to three keys with their values (A:B:STEP or v1,v2,...) and a seed range; it runs
// in the background on every core with a progress bar, an ETA and Cancel, fills the heat map cell
// by cell as their seeds finish, and a click on a finished cell asks the window to load that
// cell's parameters with its typical seed. Export writes the CLI's files (sweep.json,
// journal.csv, sweep.csv, cells.csv, summary.json, the heat maps), so `qnav-cli sweep --resume`
// and `merge` take the folder as their own.

#include "core/experiments/Sweep.h"
#include "widgets/figures/SweepHeatMap.h"

#include <QDialog>
#include <QElapsedTimer>

#include <atomic>
#include <map>
#include <thread>

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace qnav {

class SweepHeatMapView;

class ParameterSweepDialog : public QDialog {
    Q_OBJECT
  public:
    ParameterSweepDialog(const Maze& maze, const QString& mazeFile, const SimulationParams& params,
                         QWidget* parent = nullptr);
    ~ParameterSweepDialog() override;  // cancels and waits for the runs in flight

    /// The form's key and values of row `row` (0..2; key "" leaves the row out), and the seeds.
    void setRow(int row, const QString& key, const QString& values);
    void setSeeds(const QString& seeds);
    /// Reads the form and starts the sweep; the same sweep again after a Cancel goes on from the
    /// finished runs. False and `error` (naming the field) on bad input, with nothing started
    /// and the last results kept.
    bool start(QString* error);
    /// Stops starting runs; the finished cells stay.
    void cancel();
    bool isRunning() const { return worker_.joinable() && !workerDone_; }
    std::size_t finishedUnits() const { return results_.size(); }
    std::size_t unitCount() const { return spec_.unitCount(); }
    const SweepSpec& spec() const { return spec_; }
    /// The finished cell's summary, if all its seeds are in.
    std::optional<SweepCellSummary> cellSummary(std::size_t cell) const;
    /// The base parameters with the cell's values and its typical seed.
    SimulationParams cellParams(const SweepCellSummary& cell) const;
    /// Writes the CLI's files for the finished sweep into `dir`. False and `error` otherwise.
    bool exportTo(const QString& dir, QString* error) const;
    SweepHeatMapView* heatMapView() const { return view_; }

  signals:
    /// A finished cell was clicked: watch `params` (its values, its typical seed).
    void cellChosen(const SimulationParams& params);
    /// The runs ended: all done, or cancelled.
    void sweepEnded(bool complete);

  private:
    void startClicked();
    void exportClicked();
    void onResult(const SweepUnitResult& result);
    void onWorkerDone();
    void updateProgress();
    void joinWorker();

    SimulationParams baseParams_;
    Maze maze_;
    QString mazeFile_;
    SweepSpec spec_;
    std::map<std::size_t, SweepUnitResult> results_;  ///< GUI thread only
    std::size_t resumedUnits_ = 0;  ///< results_ from before this start (a resumed sweep)
    SweepHeatMapData heatMap_;
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    bool workerDone_ = true;
    QElapsedTimer clock_;

    QComboBox* keys_[kMaxSweepKeys] = {};
    QLineEdit* values_[kMaxSweepKeys] = {};
    QLineEdit* seeds_ = nullptr;
    QComboBox* measure_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QPushButton* startButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QPushButton* exportButton_ = nullptr;
    SweepHeatMapView* view_ = nullptr;
};

}  // namespace qnav
