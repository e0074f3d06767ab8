#include "widgets/session/SessionFiles.h"

#include "core/formats/ExperimentFile.h"
#include "core/formats/QTableFiles.h"
#include "core/formats/StepsCsv.h"
#include "core/maze/MazeJson.h"
#include "widgets/session/SimulationController.h"

#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSaveFile>
#include <QSettings>
#include <QStandardPaths>

#include <algorithm>
#include <array>
#include <functional>
#include <ostream>
#include <streambuf>

namespace qnav {

namespace {
constexpr int kMaxRecent = 8;

/// A std::ostream's buffer over a Qt device, so that the core's streaming writers (steps.csv of
/// a long run) write into a QSaveFile in pieces instead of through one string of the whole file.
class DeviceStreamBuffer final : public std::streambuf {
  public:
    explicit DeviceStreamBuffer(QIODevice& device) : device_(device) {
        setp(buffer_.data(), buffer_.data() + buffer_.size());
    }
    ~DeviceStreamBuffer() override { sync(); }
    bool failed() const { return failed_; }

  protected:
    int_type overflow(int_type c) override {
        if (sync() != 0)
            return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override {
        const qint64 pending = pptr() - pbase();
        if (pending > 0 && device_.write(pbase(), pending) != pending)
            failed_ = true;
        setp(buffer_.data(), buffer_.data() + buffer_.size());
        return failed_ ? -1 : 0;
    }

  private:
    QIODevice& device_;
    std::array<char, 1 << 16> buffer_{};
    bool failed_ = false;
};

/// Writes what `write` streams to `path` through a QSaveFile: whole or not at all.
bool writeStreamed(const QString& path, const std::function<void(std::ostream&)>& write,
                   QString* error) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        *error = QObject::tr("%1: cannot write: %2").arg(path, file.errorString());
        return false;
    }
    bool failed = false;
    {
        DeviceStreamBuffer buffer(file);
        std::ostream out(&buffer);
        write(out);
        out.flush();
        failed = buffer.failed();
    }
    if (failed)
        file.cancelWriting();
    if (failed || !file.commit()) {
        *error = QObject::tr("%1: cannot write: %2").arg(path, file.errorString());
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

bool readText(const QString& path, std::string& text, QString* error, qint64 limit = 64 << 20) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QObject::tr("%1: cannot open: %2").arg(path, file.errorString());
        return false;
    }
    if (file.size() > limit) {
        *error = QObject::tr("%1: the file is too large").arg(path);
        return false;
    }
    const QByteArray bytes = file.readAll();
    text.assign(bytes.constData(), static_cast<std::size_t>(bytes.size()));
    return true;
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

bool SessionFiles::fail(const QString& title, const QString& message, QString* error, bool quiet) {
    if (error)
        *error = message;
    if (!quiet)
        QMessageBox::warning(dialogParent_, title, message);
    return false;
}

QStringList SessionFiles::recentMazes() const {
    return QSettings().value("recentMazes").toStringList();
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
    settings.setValue("recentMazes", recent);
    settings.setValue("lastMaze", absolute);
    emit recentMazesChanged();
}

bool SessionFiles::openMaze(const QString& path, QString* error, bool quiet) {
    const auto result = loadMazeFile(path.toStdString());
    if (!result.ok())
        return fail(
            tr("Cannot open the maze"),
            QString::fromStdString(formatIssues(path.toStdString(), result.issues)).trimmed(),
            error, quiet);
    try {
        controller_->setMaze(*result.value, path);
    } catch (const std::exception& e) {
        return fail(tr("Cannot open the maze"), path + ": " + QString::fromUtf8(e.what()), error,
                    quiet);
    }
    rememberMaze(path);
    runChangedSinceSave_ = false;  // a new run, nothing learned yet
    emit statusMessage(tr("Opened %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool SessionFiles::openExperiment(const QString& path, QString* error, bool quiet,
                                  const QString& mazePath) {
    std::string text;
    QString problem;
    if (!readText(path, text, &problem))
        return fail(tr("Cannot open the experiment"), problem, error, quiet);
    const auto loaded = experimentFromJson(text);
    if (!loaded.ok())
        return fail(tr("Cannot open the experiment"),
                    path + ": " + QString::fromStdString(loaded.errorText()), error, quiet);
    const Experiment& experiment = *loaded;
    if (experiment.run) {
        // The whole run, made again step for step; nothing changes until it has been.
        auto recreated = recreateRun(experiment.maze, *experiment.run);
        if (!recreated.ok())
            return fail(tr("Cannot open the experiment"),
                        path + ": " + QString::fromStdString(recreated.errorText()), error, quiet);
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
                    error, quiet);
    }
    controller_->resetEpisode();
    emit statusMessage(tr("Opened experiment %1").arg(QFileInfo(path).fileName()));
    return true;
}

Experiment SessionFiles::experiment() const {
    // The run itself (inputs plus checkpoints): opening it re-creates every step, so the charts,
    // the timeline and the run's state come back, and going on gives the same steps.
    return {controller_->maze(), controller_->params(), controller_->simulation().qTable(),
            savedRunOf(controller_->simulation())};
}

bool SessionFiles::saveExperiment(const QString& path, QString* error) {
    QString problem;
    if (!writeText(path, experimentToJson(experiment()), &problem))
        return fail(tr("Cannot save"), problem, error, error != nullptr);
    runChangedSinceSave_ = false;
    emit statusMessage(tr("Saved experiment %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool SessionFiles::exportStepsCsv(const QString& path, QString* error) {
    const auto& sim = controller_->simulation();
    QString problem;
    const auto write = [&sim](std::ostream& out) {
        writeStepsCsv(out, sim.history(), sim.encoder());
    };
    if (!writeStreamed(path, write, &problem))
        return fail(tr("Cannot export"), problem, error, error != nullptr);
    emit statusMessage(
        tr("Wrote %1 steps to %2").arg(sim.history().size()).arg(QFileInfo(path).fileName()));
    return true;
}

bool SessionFiles::exportQTable(const QString& path, QString* error) {
    const auto& sim = controller_->simulation();
    const bool json = QFileInfo(path).suffix().toLower() == "json";
    const std::string text = json ? qTableToJson(sim.qTable(), sim.encoder()).dump(2) + "\n"
                                  : qTableCsv(sim.qTable(), sim.encoder());
    QString problem;
    if (!writeText(path, text, &problem))
        return fail(tr("Cannot export"), problem, error, error != nullptr);
    emit statusMessage(tr("Wrote the Q-table to %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool SessionFiles::importQTable(const QString& path, QString* error, bool quiet) {
    std::string text;
    QString problem;
    if (!readText(path, text, &problem, 1 << 20))
        return fail(tr("Cannot import the Q-table"), problem, error, quiet);
    auto& sim = controller_->simulation();
    const auto table = QFileInfo(path).suffix().toLower() == "json"
                           ? qTableFromJsonText(text, sim.encoder())
                           : qTableFromCsv(text, sim.encoder());
    if (!table.ok())
        return fail(tr("Cannot import the Q-table"),
                    path + ": " + QString::fromStdString(table.errorText()), error, quiet);
    sim.setQTable(*table);
    controller_->resetEpisode();
    emit statusMessage(tr("Imported the Q-table from %1; learning continues from it")
                           .arg(QFileInfo(path).fileName()));
    return true;
}

void SessionFiles::chooseAndOpenMaze() {
    const QString path = QFileDialog::getOpenFileName(dialogParent_, tr("Open maze"),
                                                      QSettings().value("lastMaze").toString(),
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
