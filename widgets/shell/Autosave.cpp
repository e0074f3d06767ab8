#include "widgets/shell/Autosave.h"

#include "core/common/AtomicFileSet.h"
#include "core/common/FileBytes.h"
#include "core/common/JsonText.h"
#include "core/formats/ExperimentFile.h"
#include "core/maze/MazeJson.h"
#include "widgets/editor/MazeCommands.h"
#include "widgets/editor/MazeDocument.h"
#include "widgets/editor/MazeEditor.h"
#include "widgets/session/FailureReport.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"

#include <QAbstractButton>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QStandardPaths>

#include <signal.h>
#include <cerrno>

namespace qnav {

namespace {

using json = nlohmann::json;

constexpr const char* kExperimentFile = "experiment.json";
constexpr const char* kEditorFile = "editor.json";
constexpr std::size_t kMaxEditorFileBytes = 64 * 1024 * 1024;

/// The process id a session folder is named after ("session-1234"), or 0.
qint64 processOf(const QString& sessionFolder) {
    const QString name = QFileInfo(sessionFolder).fileName();
    return name.startsWith("session-") ? name.mid(8).toLongLong() : 0;
}

bool processAlive(qint64 pid) {
    // kill(pid, 0) sends nothing: it only asks whether the process exists (EPERM: it does, as
    // another user's). A killed process its parent has not reaped yet still exists, as a zombie
    // ("Z" in /proc/PID/stat): it is gone all the same.
    if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM))
        return false;
    QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!stat.open(QIODevice::ReadOnly))
        return true;
    const QByteArray text = stat.readAll();
    const qsizetype afterName = text.lastIndexOf(')');  // "PID (name) STATE ..."
    return !(afterName > 0 && text.mid(afterName + 2, 1) == "Z");
}

}  // namespace

Autosave::Autosave(const Hooks& hooks, QObject* parent) : QObject(parent), hooks_(hooks) {
    connect(&timer_, &QTimer::timeout, this, [this] {
        if (changed_)
            saveNow();
    });
    auto* c = hooks_.controller;
    for (auto signal : {&SimulationController::stepped, &SimulationController::paramsChanged,
                        &SimulationController::mazeChanged, &SimulationController::learningReset})
        connect(c, signal, this, &Autosave::markChanged);
    connect(hooks_.editor->document(), &MazeDocument::changed, this, &Autosave::markChanged);
    connect(hooks_.editor->document(), &MazeDocument::dirtyChanged, this, &Autosave::markChanged);
}

QString Autosave::folder() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath("autosave");
}

QString Autosave::sessionFolder() const {
    return QDir(folder()).filePath(
        QStringLiteral("session-%1").arg(QCoreApplication::applicationPid()));
}

void Autosave::start(int intervalMs) {
    timer_.start(intervalMs);
}

bool Autosave::saveNow(QString* error) {
    const SimulationController& c = *hooks_.controller;
    const MazeDocument& document = *hooks_.editor->document();
    try {
        const QString dir = sessionFolder();
        if (!QDir().mkpath(dir))
            throw std::runtime_error(dir.toStdString() + ": cannot create the folder");
        json editor = {{"format", "qnav-autosave-editor"},
                       {"version", 1},
                       {"maze_path", c.mazePath().toStdString()},
                       {"editing", hooks_.editor->isEditing()},
                       {"modified", document.isDirty()}};
        if (document.isDirty())
            editor["maze"] = mazeToJsonValue(document.maze());
        AtomicFileSet files;
        files.stage(QDir(dir).filePath(kExperimentFile).toStdString(),
                    experimentToJson(hooks_.files->experiment()));
        files.stage(QDir(dir).filePath(kEditorFile).toStdString(), editor.dump(1) + "\n");
        files.commit();
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    changed_ = false;
    return true;
}

void Autosave::discard() {
    timer_.stop();
    QDir(sessionFolder()).removeRecursively();
}

QStringList Autosave::orphanedSessions() {
    QDir dir(folder());
    QStringList orphans;
    const auto entries = dir.entryInfoList({"session-*"}, QDir::Dirs | QDir::NoDotAndDotDot,
                                           QDir::Time);  // newest first
    for (const QFileInfo& entry : entries) {
        const qint64 pid = processOf(entry.filePath());
        if (pid != QCoreApplication::applicationPid() && !processAlive(pid))
            orphans << entry.filePath();
    }
    return orphans;
}

bool Autosave::restore(const QString& sessionFolder, QString* error) {
    const QString editorPath = QDir(sessionFolder).filePath(kEditorFile);
    const auto fail = [error](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    // The editor's part first: if it does not read, nothing has changed yet.
    const auto text = readFileBytes(editorPath.toStdString(), kMaxEditorFileBytes);
    if (!text.ok())
        return fail(tr("%1: %2").arg(editorPath, QString::fromStdString(text.errorText())));
    const auto parsed = parseJsonText(*text);
    if (!parsed.ok() || !parsed->is_object() ||
        stringMember(*parsed, "format") != "qnav-autosave-editor")
        return fail(tr("%1: not a QNav autosave").arg(editorPath));
    const json& editor = *parsed;
    const QString mazePath =
        QString::fromStdString(stringMember(editor, "maze_path").value_or(std::string()));
    const bool editing = editor.value("editing", false) == true;
    std::optional<Maze> edited;
    if (const auto maze = editor.find("maze"); maze != editor.end()) {
        auto read = mazeFromJsonValue(*maze);
        if (!read.ok())
            return fail(
                tr("%1: /maze%2").arg(editorPath, QString::fromStdString(read.errorText())));
        edited = std::move(*read);
    }
    QString problem;
    if (!hooks_.files->openExperiment(QDir(sessionFolder).filePath(kExperimentFile), &problem,
                                      OnFailure::Quiet, mazePath))
        return fail(problem);
    MazeEditor& mazeEditor = *hooks_.editor;
    if (edited) {
        // The unsaved edits as one step on the run's maze: still unsaved, and undoable.
        MazeDocument* document = mazeEditor.document();
        document->undoStack()->push(
            new ReplaceMazeCommand(document, *edited, tr("unsaved edits restored")));
    }
    if (editing)
        mazeEditor.setEditMode(true);
    hooks_.files->markRunUnsaved();  // the autosave was the only copy: quitting asks
    emit hooks_.files->statusMessage(
        tr("Restored the session saved at %1: %n step(s)%2", nullptr,
           static_cast<int>(hooks_.controller->simulation().history().size()))
            .arg(QLocale().toString(QFileInfo(editorPath).lastModified().time()),
                 edited ? tr(", unsaved maze edits") : QString()));
    return true;
}

bool offerAutosaveRestore(Autosave& autosave, QWidget* parent) {
    const QStringList orphans = Autosave::orphanedSessions();
    if (orphans.isEmpty())
        return false;
    const QFileInfo newest(orphans.front());
    const QString where = QDir::toNativeSeparators(newest.filePath());
    QMessageBox box(QMessageBox::Question, Autosave::tr("Restore the last session?"),
                    Autosave::tr("QNav did not close properly last time. Restore the session it "
                                 "saved at %1, with its run and any unsaved maze edits?")
                        .arg(QLocale().toString(newest.lastModified(), QLocale::ShortFormat)),
                    QMessageBox::Yes | QMessageBox::No | QMessageBox::Discard, parent);
    box.button(QMessageBox::Yes)->setText(Autosave::tr("&Restore"));
    box.button(QMessageBox::No)->setText(Autosave::tr("&Keep for later"));
    box.button(QMessageBox::Discard)->setText(Autosave::tr("&Delete"));
    box.setDefaultButton(QMessageBox::Yes);
    box.setEscapeButton(QMessageBox::No);  // a closed box keeps the copy
    QString details = Autosave::tr(
                          "Keep for later leaves the copy in %1 and offers it again at the next "
                          "start; only Delete removes it.")
                          .arg(where);
    if (orphans.size() > 1)
        details += QStringLiteral(" ") + Autosave::tr("%n older session(s) stay in %1 as they are.",
                                                      nullptr, static_cast<int>(orphans.size() - 1))
                                             .arg(QDir::toNativeSeparators(Autosave::folder()));
    box.setInformativeText(details);
    box.exec();
    const auto answer = box.standardButton(box.clickedButton());
    if (answer == QMessageBox::Discard) {
        QDir(newest.filePath()).removeRecursively();
        return false;
    }
    if (answer != QMessageBox::Yes)
        return false;
    QString error;
    if (!autosave.restore(newest.filePath(), &error)) {
        showFailure(parent, Autosave::tr("Cannot restore the session"),
                    Autosave::tr("%1\n\nThe copy stays in %2: QNav offers it again at "
                                 "the next start, and the folder can be sent with a "
                                 "report of the problem.")
                        .arg(error, where));
        return false;
    }
    // The old copy goes once the restored session is saved as this process's own.
    if (autosave.saveNow())
        QDir(newest.filePath()).removeRecursively();
    return true;
}

}  // namespace qnav
