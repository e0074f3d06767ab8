#include "widgets/session/SessionFiles.h"

#include "core/common/AtomicFileSet.h"
#include "core/formats/ExperimentFile.h"
#include "core/formats/QTableFiles.h"
#include "core/formats/StepsCsv.h"
#include "core/maze/MazeJson.h"
#include "widgets/session/FailureReport.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/session/SimulationController.h"

#include <QDir>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <climits>
#include <functional>
#include <ostream>
#include <thread>

namespace qnav {

namespace {
constexpr int kMaxRecent = 8;

/// Writes what `write` streams to `path` through the core's atomic writer (core/common/
/// AtomicFileSet.h), as qnav-cli does: whole or not at all, flushed to the disk, mode and links
/// kept, a read-only file refused, and a failure said in one line (a full disk as one).
bool writeStreamed(const QString& path, const std::function<void(std::ostream&)>& write,
                   QString* error) {
    try {
        AtomicFileSet files;
        files.stage(path.toStdString(), write);
        files.commit();
    } catch (const std::exception& e) {
        *error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

bool writeText(const QString& path, const std::string& text, QString* error) {
    return writeStreamed(
        path,
        [&text](std::ostream& out) {
            out.write(text.data(), static_cast<std::streamsize>(text.size()));
        },
        error);
}

/// "FILE: PLACE: what" for the first error of a core reader's result.
template <typename T>
QString locatedError(const QString& path, const Result<T>& result) {
    return path + ": " + QString::fromStdString(result.errorText());
}
}  // namespace

SessionFiles::SessionFiles(SimulationController* controller, QWidget* dialogParent)
    : QObject(dialogParent), controller_(controller), dialogParent_(dialogParent) {
    const auto changed = [this] { runChangedSinceSave_ = true; };
    connect(controller_, &SimulationController::stepped, this, changed);
    connect(controller_, &SimulationController::paramsChanged, this, changed);
    // The run of an experiment file is that file's (an autosave's is not: Autosave says so).
    connect(controller_, &SimulationController::savedRunAdopted, this,
            [this] { runChangedSinceSave_ = false; });
}

bool SessionFiles::fail(const QString& title, const QString& message, QString* error,
                        OnFailure onFailure) {
    return reportFailure(dialogParent_, title, message, error, onFailure);
}

QStringList SessionFiles::recentMazes() const {
    return QSettings().value(settings_keys::kRecentMazes).toStringList();
}

void SessionFiles::setReplaceMazeGuard(std::function<bool()> guard) {
    replaceMazeGuard_ = std::move(guard);
}

bool SessionFiles::confirmReplaceMaze() {
    return (!replaceMazeGuard_ || replaceMazeGuard_()) && confirmDiscardRun();
}

bool SessionFiles::runUnsaved() const {
    if (!runChangedSinceSave_)
        return false;
    const Simulation& sim = controller_->simulation();
    const auto& values = sim.qTable().values();
    return sim.history().size() > 0 ||
           std::any_of(values.begin(), values.end(), [](double q) { return q != 0.0; });
}

bool SessionFiles::confirmDiscardRun() {
    if (!asksBeforeDiscardingRun_ || !runUnsaved())
        return true;
    const auto answer = QMessageBox::question(
        dialogParent_, tr("Unsaved run"),
        tr("The run of %n step(s) has changes that are not saved. Save the experiment first, or "
           "discard the run?",
           nullptr, static_cast<int>(controller_->simulation().history().size())),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return chooseAndSaveExperiment();   // a cancelled or failed save keeps the run
    return answer == QMessageBox::Discard;  // Cancel, or the box closed: keep everything
}

QString SessionFiles::saveFolder() {
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return !documents.isEmpty() && QFileInfo(documents).isDir() ? documents : QDir::homePath();
}

bool SessionFiles::openMazeAfterConfirm(const QString& path) {
    return confirmReplaceMaze() && openMaze(path);
}

void SessionFiles::rememberMaze(const QString& path) {
    QStringList recent = recentMazes();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecent)
        recent.removeLast();
    QSettings settings;
    settings.setValue(settings_keys::kRecentMazes, recent);
    settings.setValue(settings_keys::kLastMaze, absolute);
    emit recentMazesChanged();
}

bool SessionFiles::openMaze(const QString& path, QString* error, OnFailure onFailure) {
    const auto result = loadMazeFile(path.toStdString());
    if (!result.ok())
        return fail(
            tr("Cannot open the maze"),
            QString::fromStdString(formatIssues(path.toStdString(), result.issues)).trimmed(),
            error, onFailure);
    try {
        controller_->setMaze(*result.value, path);
    } catch (const std::exception& e) {
        return fail(tr("Cannot open the maze"), path + ": " + QString::fromUtf8(e.what()), error,
                    onFailure);
    }
    rememberMaze(path);
    runChangedSinceSave_ = false;  // a new run, nothing learned yet
    emit statusMessage(tr("Opened %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool SessionFiles::openExperiment(const QString& path, QString* error, OnFailure onFailure,
                                  const QString& mazePath) {
    const auto loaded = loadExperimentFile(path.toStdString());
    if (!loaded.ok())
        return fail(tr("Cannot open the experiment"), locatedError(path, loaded), error, onFailure);
    const Experiment& experiment = *loaded;
    if (experiment.run) {
        // The whole run, made again step for step; nothing changes until it has been.
        auto recreated = recreateWithProgress(experiment, path);
        if (!recreated.ok() && recreated.firstError()->message == kRecreateCancelled) {
            if (error)
                *error = tr("Opening %1 was cancelled").arg(path);
            emit statusMessage(tr("Opening %1 was cancelled; the session is as it was")
                                   .arg(QFileInfo(path).fileName()));
            return false;
        }
        if (!recreated.ok())
            return fail(tr("Cannot open the experiment"), locatedError(path, recreated), error,
                        onFailure);
        controller_->adoptSavedRun(experiment.maze, mazePath, experiment.params,
                                   std::move(*recreated));
        emit statusMessage(tr("Opened experiment %1 at step %2")
                               .arg(QFileInfo(path).fileName())
                               .arg(experiment.run->steps));
        return true;
    }
    // A version 1 file: the maze, the parameters and the Q-table, a new episode.
    try {
        const SimulationParams previous = controller_->params();
        controller_->setParams(experiment.params);
        try {
            controller_->setMaze(experiment.maze, mazePath);
        } catch (...) {
            controller_->setParams(previous);
            throw;
        }
        if (experiment.qTable)
            controller_->simulation().setQTable(*experiment.qTable);
    } catch (const std::exception& e) {
        return fail(tr("Cannot open the experiment"), path + ": " + QString::fromUtf8(e.what()),
                    error, onFailure);
    }
    controller_->resetEpisode();
    emit statusMessage(tr("Opened experiment %1").arg(QFileInfo(path).fileName()));
    return true;
}

Experiment SessionFiles::experiment() const {
    // The run itself (inputs plus checkpoints): opening it re-creates every step, so the charts,
    // the timeline and the run's state come back, and going on gives the same steps.
    // The parameters are the session's: edits that wait for the next episode or reset included.
    Experiment session = experimentOf(controller_->simulation());
    session.params = controller_->params();
    return session;
}

Result<std::unique_ptr<Simulation>> SessionFiles::recreateWithProgress(const Experiment& experiment,
                                                                       const QString& path) {
    // On a thread of its own, so that the window stays alive: a run of millions of steps takes
    // seconds to re-create. The dialog shows how far it has got and can cancel it; the
    // re-created history gets the session's memory budget before its first step.
    std::atomic<std::size_t> stepsDone{0};
    std::atomic<bool> cancel{false}, finished{false};
    std::string budgetProblem;
    RecreateOptions options;
    options.progress = [&stepsDone](std::size_t done, std::size_t) { stepsDone = done; };
    options.cancelRequested = [&cancel] { return cancel.load(); };
    options.prepareHistory = [this, &budgetProblem](History& history) {
        try {
            controller_->prepareHistory(history);
        } catch (const std::exception& e) {
            budgetProblem = e.what();  // nothing lost: the history stays on the heap
        }
    };
    Result<std::unique_ptr<Simulation>> result;
    std::thread worker([&] {
        result = recreateRun(experiment.maze, *experiment.run, options);
        finished = true;
    });
    const std::size_t total = std::max<std::size_t>(experiment.run->steps, 1);
    QProgressDialog progress(tr("Re-creating the %Ln step(s) of %1...", nullptr,
                                static_cast<int>(std::min<std::size_t>(total, INT_MAX)))
                                 .arg(QFileInfo(path).fileName()),
                             tr("Cancel"), 0, kProgressSteps, dialogParent_);
    progress.setWindowTitle(tr("Opening the experiment"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(kProgressShownAfterMs);
    progress.setAutoClose(false);
    progress.setAutoReset(false);
    QEventLoop loop;
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (progress.wasCanceled())
            cancel = true;
        if (finished) {
            loop.quit();
            return;
        }
        progress.setValue(static_cast<int>(stepsDone * kProgressSteps / total));
    });
    poll.start(kProgressPollMs);
    if (!finished)
        loop.exec();
    worker.join();
    if (!budgetProblem.empty())
        emit statusMessage(tr("The reopened run's history stays in memory: %1")
                               .arg(QString::fromStdString(budgetProblem)));
    return result;
}

bool SessionFiles::saveExperiment(const QString& path, QString* error, OnFailure onFailure) {
    QString problem;
    if (!writeText(path, experimentToJson(experiment()), &problem))
        return fail(tr("Cannot save"), problem, error, onFailure);
    runChangedSinceSave_ = false;
    emit statusMessage(tr("Saved experiment %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool SessionFiles::exportStepsCsv(const QString& path, QString* error, OnFailure onFailure) {
    const auto& sim = controller_->simulation();
    QString problem;
    const auto write = [&sim](std::ostream& out) {
        writeStepsCsv(out, sim.history(), sim.encoder());
    };
    if (!writeStreamed(path, write, &problem))
        return fail(tr("Cannot export"), problem, error, onFailure);
    emit statusMessage(
        tr("Wrote %1 steps to %2").arg(sim.history().size()).arg(QFileInfo(path).fileName()));
    return true;
}

bool SessionFiles::exportQTable(const QString& path, QString* error, OnFailure onFailure) {
    const auto& sim = controller_->simulation();
    const bool json = QFileInfo(path).suffix().toLower() == "json";
    std::string text;
    if (learnsNetwork(sim.agent().learner()))
        return fail(tr("Cannot export"),
                    tr("This run learns with dqn, a neural network with no table of values; "
                       "save the experiment to keep the network."),
                    error, onFailure);
    if (learnsLinearWeights(sim.agent().learner()))  // linear Q's weights, a row per feature
        text = json ? linearWeightsJson(sim.qTable(), sim.agent().linearFeatures()).dump(2) + "\n"
                    : linearWeightsCsv(sim.qTable(), sim.agent().linearFeatures());
    else
        text = json ? qTableToJson(sim.qTable(), sim.encoder()).dump(2) + "\n"
                    : qTableCsv(sim.qTable(), sim.encoder());
    QString problem;
    if (!writeText(path, text, &problem))
        return fail(tr("Cannot export"), problem, error, onFailure);
    emit statusMessage(tr("Wrote the Q-table to %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool SessionFiles::importQTable(const QString& path, QString* error, OnFailure onFailure) {
    auto& sim = controller_->simulation();
    if (!isTabular(sim.agent().learner()))
        return fail(tr("Cannot import the Q-table"),
                    tr("This run learns with %1, whose values are not a Q-table of states; "
                       "choose a tabular learner and Reset learning to import one.")
                        .arg(QString::fromUtf8(learnerName(sim.agent().learner()).data())),
                    error, onFailure);
    const auto table = loadQTableFile(path.toStdString(), sim.encoder());
    if (!table.ok())
        return fail(tr("Cannot import the Q-table"), locatedError(path, table), error, onFailure);
    sim.setQTable(*table);
    controller_->resetEpisode();
    emit statusMessage(tr("Imported the Q-table from %1; learning continues from it")
                           .arg(QFileInfo(path).fileName()));
    return true;
}

void SessionFiles::chooseAndOpenMaze() {
    const QString path = QFileDialog::getOpenFileName(
        dialogParent_, tr("Open maze"), QSettings().value(settings_keys::kLastMaze).toString(),
        tr("QNav mazes (*.json);;All files (*)"));
    if (!path.isEmpty())
        openMazeAfterConfirm(path);
}

void SessionFiles::chooseAndOpenExperiment() {
    const QString path = QFileDialog::getOpenFileName(dialogParent_, tr("Open experiment"), {},
                                                      tr("QNav experiments (*.json)"));
    if (!path.isEmpty() && confirmReplaceMaze() && openExperiment(path))
        runChangedSinceSave_ = false;  // a version 1 file's Q-table is the file's too
}

bool SessionFiles::chooseAndSaveExperiment() {
    const QString path = QFileDialog::getSaveFileName(
        dialogParent_, tr("Save experiment"), QDir(saveFolder()).filePath("experiment.json"),
        tr("QNav experiments (*.json)"));
    return !path.isEmpty() && saveExperiment(path);
}

void SessionFiles::chooseAndExportStepsCsv() {
    const QString path =
        QFileDialog::getSaveFileName(dialogParent_, tr("Export steps.csv"),
                                     QDir(saveFolder()).filePath("steps.csv"), tr("CSV (*.csv)"));
    if (!path.isEmpty())
        exportStepsCsv(path);
}

void SessionFiles::chooseAndExportQTable() {
    const QString path = QFileDialog::getSaveFileName(dialogParent_, tr("Export Q-table"),
                                                      QDir(saveFolder()).filePath("qtable.csv"),
                                                      tr("CSV (*.csv);;JSON (*.json)"));
    if (!path.isEmpty())
        exportQTable(path);
}

void SessionFiles::chooseAndImportQTable() {
    const QString path = QFileDialog::getOpenFileName(dialogParent_, tr("Import Q-table"), {},
                                                      tr("Q-tables (*.csv *.json)"));
    if (!path.isEmpty())
        importQTable(path);
}

}  // namespace qnav
