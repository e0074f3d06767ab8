#include "widgets/shell/ParameterSweepDialog.h"

#include "widgets/panels/CoreText.h"

#include "core/common/AtomicFileSet.h"
#include "core/common/ProgressEstimate.h"
#include "core/config/ParamRegistry.h"
#include "core/experiments/SweepResults.h"
#include "widgets/figures/SweepHeatMapView.h"
#include "widgets/session/FailureReport.h"
#include "widgets/session/SessionFiles.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <filesystem>

namespace qnav {

namespace {

/// The rows the form starts with: the question of docs/experiments.md, how eta and beta together
/// change whether the robot gets out.
const char* const kStartKeys[kMaxSweepKeys] = {"eta", "beta", ""};
const char* const kStartValues[kMaxSweepKeys] = {"0.1:0.9:0.2", "0:0.8:0.2", ""};

}  // namespace

ParameterSweepDialog::ParameterSweepDialog(const Maze& maze, const QString& mazeFile,
                                           const SimulationParams& params, QWidget* parent)
    : QDialog(parent), baseParams_(params), maze_(maze), mazeFile_(mazeFile) {
    setObjectName("parameterSweepDialog");
    setWindowTitle(tr("Parameter sweep"));
    auto* form = new QGridLayout;
    form->addWidget(new QLabel(tr("Key")), 0, 1);
    form->addWidget(new QLabel(tr("Values: A:B:STEP (inclusive) or v1,v2,...")), 0, 2);
    for (std::size_t k = 0; k < kMaxSweepKeys; ++k) {
        const int row = static_cast<int>(k) + 1;
        keys_[k] = new QComboBox;
        keys_[k]->setObjectName(QString("sweepKey%1").arg(k));
        keys_[k]->addItem(tr("(none)"), QString());
        for (const ParamSpec& spec : parameterSpecs())
            if (spec.key != "seed")  // every cell runs every seed
                // "Learning rate \u03B7 (eta)": the name a student reads, the key the CLI takes.
                keys_[k]->addItem(tr("%1 (%2)").arg(coreText("Parameters", spec.displayName),
                                                    QString::fromStdString(spec.key)),
                                  QString::fromStdString(spec.key));
        values_[k] = new QLineEdit;
        values_[k]->setObjectName(QString("sweepValues%1").arg(k));
        form->addWidget(new QLabel(tr("Axis %1").arg(row)), row, 0);
        form->addWidget(keys_[k], row, 1);
        form->addWidget(values_[k], row, 2);
        // A new key starts from its current value, to edit into a range.
        connect(keys_[k], &QComboBox::activated, this, [this, k] {
            const std::string key = keys_[k]->currentData().toString().toStdString();
            const ParamSpec* spec = findParameter(key);
            values_[k]->setText(spec ? QString::fromStdString(spec->get(baseParams_)) : QString());
        });
        setRow(static_cast<int>(k), kStartKeys[k], kStartValues[k]);
    }
    seeds_ = new QLineEdit("1..20");
    seeds_->setObjectName("sweepSeeds");
    form->addWidget(new QLabel(tr("Seeds")), 4, 0);
    form->addWidget(seeds_, 4, 1);
    auto* note = new QLabel(
        tr("Every cell runs every seed with the window's other parameters (%n episode(s) of "
           "at most %1 steps); the heat maps use episode 1.",
           nullptr, params.episodes)
            .arg(params.maxSteps));
    note->setWordWrap(true);
    form->addWidget(note, 4, 2);
    form->setColumnStretch(2, 1);

    measure_ = new QComboBox;
    measure_->setObjectName("sweepMeasure");
    measure_->addItem(tr("Escape rate"));
    measure_->addItem(tr("Median steps to exit"));
    view_ = new SweepHeatMapView;
    connect(measure_, &QComboBox::currentIndexChanged, this, [this](int index) {
        view_->setMeasure(index == 0 ? SweepMeasure::EscapeRate : SweepMeasure::MedianSteps);
    });
    connect(view_, &SweepHeatMapView::cellClicked, this, [this](std::size_t cell) {
        if (const auto summary = cellSummary(cell))
            emit cellChosen(cellParams(*summary));
        else
            status_->setText(tr("That cell is not finished yet."));
    });

    progress_ = new QProgressBar;
    progress_->setObjectName("sweepProgress");
    progress_->setRange(0, 1);
    progress_->setValue(0);
    status_ = new QLabel(tr("Choose the keys and values, then Start."));
    status_->setObjectName("sweepStatus");
    startButton_ = new QPushButton(tr("&Start"));
    startButton_->setObjectName("sweepStart");
    cancelButton_ = new QPushButton(tr("&Cancel run"));
    cancelButton_->setObjectName("sweepCancel");
    cancelButton_->setEnabled(false);
    exportButton_ = new QPushButton(tr("&Export\u2026"));
    exportButton_->setObjectName("sweepExport");
    exportButton_->setEnabled(false);
    exportButton_->setToolTip(tr("The files of qnav-cli sweep: CSV, JSON, PNG and SVG heat maps"));
    auto* close = new QPushButton(tr("C&lose"));
    connect(startButton_, &QPushButton::clicked, this, &ParameterSweepDialog::startClicked);
    connect(cancelButton_, &QPushButton::clicked, this, &ParameterSweepDialog::cancel);
    connect(exportButton_, &QPushButton::clicked, this, &ParameterSweepDialog::exportClicked);
    connect(close, &QPushButton::clicked, this, &QDialog::close);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(new QLabel(tr("Show")));
    buttons->addWidget(measure_);
    buttons->addStretch();
    buttons->addWidget(startButton_);
    buttons->addWidget(cancelButton_);
    buttons->addWidget(exportButton_);
    buttons->addWidget(close);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(view_, 1);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    layout->addLayout(buttons);
    resize(760, 620);
}

ParameterSweepDialog::~ParameterSweepDialog() {
    cancel_ = true;
    joinWorker();
}

void ParameterSweepDialog::setRow(int row, const QString& key, const QString& values) {
    QComboBox* box = keys_[row];
    box->setCurrentIndex(std::max(0, box->findData(key)));
    values_[row]->setText(values);
}

void ParameterSweepDialog::setSeeds(const QString& seeds) {
    seeds_->setText(seeds);
}

bool ParameterSweepDialog::start(QString* error) {
    if (isRunning()) {
        *error = tr("A sweep is running: cancel it first.");
        return false;
    }
    std::vector<SweepAxis> axes;
    for (std::size_t k = 0; k < kMaxSweepKeys; ++k) {
        const QString key = keys_[k]->currentData().toString();
        if (key.isEmpty())
            continue;
        const std::string text = (key + "=" + values_[k]->text().trimmed()).toStdString();
        auto axis = parseSweepAxis(text);
        if (!axis.ok()) {
            *error = tr("Axis %1: %2").arg(k + 1).arg(QString::fromStdString(axis.errorText()));
            return false;
        }
        axes.push_back(std::move(*axis));
    }
    auto grid = SweepGrid::make(std::move(axes));
    if (!grid.ok()) {
        *error = tr("Keys: %1").arg(QString::fromStdString(grid.errorText()));
        return false;
    }
    const auto seeds = parseSweepSeeds(seeds_->text().trimmed().toStdString());
    if (!seeds.ok()) {
        *error = tr("Seeds: %1").arg(QString::fromStdString(seeds.errorText()));
        return false;
    }
    SweepSpec spec;
    spec.mazeFile = mazeFile_.toStdString();
    spec.maze = maze_;
    spec.params = baseParams_;
    spec.grid = std::move(*grid);
    spec.firstSeed = seeds->first;
    spec.lastSeed = seeds->second;
    if (spec.unitCount() > kLargeSweepUnits) {
        *error = tr("Seeds: %1 runs is more than %2; the command line takes that (with --yes)")
                     .arg(spec.unitCount())
                     .arg(kLargeSweepUnits);
        return false;
    }
    joinWorker();  // the last run's thread has ended; collect it
    // The same inputs as the last sweep (its id, as `qnav-cli sweep --resume` checks a folder's):
    // the finished runs stay and only the others run, as a resume does.
    const bool resuming = !results_.empty() && sweepId(spec) == sweepId(spec_);
    spec_ = std::move(spec);
    if (!resuming) {
        results_.clear();
        heatMap_ = SweepHeatMapData{};
        heatMap_.axes = spec_.grid.axes();
        heatMap_.cells.assign(spec_.grid.cellCount(), std::nullopt);
        heatMap_.seedCount = spec_.seedCount();
        heatMap_.maxSteps = spec_.params.maxSteps;
        view_->setData(heatMap_);
    }
    progress_->setRange(0, static_cast<int>(spec_.unitCount()));
    progress_->setValue(static_cast<int>(results_.size()));
    cancel_ = false;
    workerDone_ = false;
    clock_.start();
    startButton_->setEnabled(false);
    cancelButton_->setEnabled(true);
    exportButton_->setEnabled(false);
    updateProgress();
    std::vector<std::size_t> units;
    for (std::size_t u = 0; u < spec_.unitCount(); ++u)
        if (!results_.count(u))
            units.push_back(u);
    resumedUnits_ = results_.size();
    // The runs read spec_, which stays as it is until the thread has been joined.
    worker_ = std::thread([this, units = std::move(units)] {
        runSweepUnits(
            spec_, units, 0,
            [this](const SweepUnitResult& result) {
                QMetaObject::invokeMethod(
                    this, [this, result] { onResult(result); }, Qt::QueuedConnection);
            },
            &cancel_);
        QMetaObject::invokeMethod(
            this, [this] { onWorkerDone(); }, Qt::QueuedConnection);
    });
    return true;
}

void ParameterSweepDialog::startClicked() {
    QString error;
    if (!start(&error))
        showFailure(this, tr("Cannot start the sweep"), error);
}

void ParameterSweepDialog::cancel() {
    cancel_ = true;
}

void ParameterSweepDialog::joinWorker() {
    if (worker_.joinable())
        worker_.join();
}

void ParameterSweepDialog::onResult(const SweepUnitResult& result) {
    results_.emplace(result.unit, result);
    const std::size_t cell = spec_.cellOfUnit(result.unit);
    if (const auto summary = cellSummary(cell)) {
        heatMap_.cells[cell] = *summary;
        view_->setData(heatMap_);
    }
    updateProgress();
}

void ParameterSweepDialog::onWorkerDone() {
    joinWorker();
    workerDone_ = true;
    const bool complete = results_.size() == spec_.unitCount();
    startButton_->setEnabled(true);
    cancelButton_->setEnabled(false);
    exportButton_->setEnabled(complete);
    status_->setText(complete
                         ? tr("Done: %1 runs in %2. Click a cell to watch a typical run of it.")
                               .arg(spec_.unitCount())
                               .arg(QString::fromStdString(
                                   durationText(static_cast<double>(clock_.elapsed()) / 1000.0)))
                         : tr("Cancelled after %1 of %2 runs; the finished cells stay.")
                               .arg(results_.size())
                               .arg(spec_.unitCount()));
    emit sweepEnded(complete);
}

void ParameterSweepDialog::updateProgress() {
    const std::size_t done = results_.size(), total = spec_.unitCount();
    progress_->setValue(static_cast<int>(done));
    const auto remaining = remainingSeconds(resumedUnits_, done, total,
                                            static_cast<double>(clock_.elapsed()) / 1000.0);
    status_->setText(tr("%1 of %2 runs, %3; ETA %4")
                         .arg(done)
                         .arg(total)
                         .arg(QString::fromStdString(
                             durationText(static_cast<double>(clock_.elapsed()) / 1000.0)))
                         .arg(remaining ? QString::fromStdString(durationText(*remaining))
                                        : QStringLiteral("\u2026")));
}

std::optional<SweepCellSummary> ParameterSweepDialog::cellSummary(std::size_t cell) const {
    if (cell >= spec_.grid.cellCount())
        return std::nullopt;
    std::vector<SweepUnitResult> seedResults;
    for (std::size_t s = 0; s < spec_.seedCount(); ++s) {
        const auto it = results_.find(cell * spec_.seedCount() + s);
        if (it == results_.end())
            return std::nullopt;
        seedResults.push_back(it->second);
    }
    return summariseSweepCell(spec_, cell, seedResults);
}

SimulationParams ParameterSweepDialog::cellParams(const SweepCellSummary& cell) const {
    SimulationParams params = spec_.grid.cellParams(spec_.params, cell.cell);
    params.seed = cell.typicalSeed;
    return params;
}

bool ParameterSweepDialog::exportTo(const QString& dir, QString* error) const {
    if (isRunning() || spec_.unitCount() == 0 || results_.size() != spec_.unitCount()) {
        *error = tr("The sweep is not finished: run it to the end first.");
        return false;
    }
    std::vector<SweepUnitResult> ordered;
    for (const auto& [unit, result] : results_)
        ordered.push_back(result);
    const auto cells = summariseSweep(spec_, ordered);
    const std::filesystem::path root = dir.toStdString();
    try {
        std::filesystem::create_directories(root);
        // As `qnav-cli merge` writes a finished sweep: a later --resume of it runs nothing.
        AtomicFileSet files;
        for (const auto& [name, bytes] : finishedSweepFolderFiles(spec_, ordered, cells))
            files.stage(root / name, bytes);
        files.commit();
    } catch (const std::exception& failure) {
        *error = QString::fromStdString(failure.what());
        return false;
    }
    return saveSweepHeatMaps(spec_, cells, dir, error);
}

void ParameterSweepDialog::exportClicked() {
    // A folder that exists: the dialog cannot choose one that does not.
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export the sweep into"),
                                                          SessionFiles::saveFolder());
    if (dir.isEmpty())
        return;
    QString error;
    if (!exportTo(dir, &error))
        showFailure(this, tr("Cannot export the sweep"), error);
    else
        status_->setText(
            tr("Wrote sweep.csv, cells.csv, summary.json and the heat maps into %1").arg(dir));
}

}  // namespace qnav
