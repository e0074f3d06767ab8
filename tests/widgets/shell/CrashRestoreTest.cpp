// Nothing lost on a crash. This program runs QNav's window in a child process
// of its own (the same program started with --child-run or --child-edit) that autosaves every
// 150 ms; the test kills it with SIGKILL, during a run and during editing, then starts a window
// as QNav starts, accepts the restore offer and finds the run (every step, the Q-table, tau) and
// the unsaved edits as the last autosave had them. After a clean exit nothing is offered.
#include "core/formats/ExperimentFile.h"
#include "core/maze/MazeJson.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/editor/MazeCommands.h"
#include "widgets/editor/MazeDocument.h"
#include "widgets/editor/MazeEditor.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/Autosave.h"
#include "widgets/shell/MainWindow.h"

#include <QAbstractButton>
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QProcess>
#include <QTimer>
#include <QtTest>

#include <iostream>

using namespace qnav;

namespace {

constexpr int kAutosaveIntervalMs = 150;

QString spiralPath() {
    return QString(QNAV_MAZE_DIR) + "/spiral.json";
}

/// The maze the editing child makes: the spiral with one more wall and another name.
Maze editedSpiral(const Maze& spiral) {
    Maze edited = spiral;
    edited.walls.push_back({{-1.25, 2.5}, {-0.25, 2.5}});
    edited.name = "Spiral with a wall added in the lesson";
    return edited;
}

/// A child's part: QNav's window autosaving while it runs or is edited, until it is killed.
int runChild(const QString& role) {
    MainWindow window;
    window.resize(1200, 800);
    if (!window.files()->openMaze(spiralPath(), nullptr, OnFailure::Quiet))
        return 3;
    window.show();
    Autosave autosave({window.controller(), window.files(), window.mazeEditor()});
    if (role == "clean") {  // saves, then exits as QNav does when its window closes
        autosave.saveNow();
        std::cout << autosave.sessionFolder().toStdString() << std::endl;
        autosave.discard();
        return 0;
    }
    if (role == "edit") {
        MazeEditor* editor = window.mazeEditor();
        editor->setEditMode(true);
        MazeDocument* document = editor->document();
        document->undoStack()->push(
            new ReplaceMazeCommand(document, editedSpiral(document->maze()), "lesson edit"));
    } else {
        SimulationParams params;
        params.episodes = 1000;
        window.controller()->setParams(params);
        window.controller()->setSpeedIndex(static_cast<int>(SimulationController::speeds().size()) -
                                           1);  // as fast as possible
        window.controller()->run();
    }
    autosave.start(kAutosaveIntervalMs);
    std::cout << autosave.sessionFolder().toStdString() << std::endl;
    return QApplication::exec();  // until killed
}

/// Starts this program as a child in `role`; returns its session folder (empty on failure).
QString startChild(QProcess& child, const QString& role) {
    child.start(QCoreApplication::applicationFilePath(), {"--child-" + role});
    if (!child.waitForReadyRead(20'000))
        return {};
    return QString::fromUtf8(child.readLine()).trimmed();
}

/// Waits until `folder` holds an autosave for which `ready` holds; false after 20 s.
bool waitForAutosave(const QString& folder, const std::function<bool(const Experiment&)>& ready) {
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < 20'000) {
        const auto read =
            loadExperimentFile(QDir(folder).filePath("experiment.json").toStdString());
        if (read.ok() && QFileInfo::exists(QDir(folder).filePath("editor.json")) && ready(*read))
            return true;
        QTest::qWait(50);
    }
    return false;
}

/// Answers the next message box (titled `title`, if given) with `button`; its text and
/// informative text go into `text` if given.
void answerNextQuestion(QMessageBox::StandardButton button, QString* text = nullptr,
                        const QString& title = {}) {
    auto* poll = new QTimer;
    QObject::connect(poll, &QTimer::timeout, [poll, button, text, title] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box || (!title.isEmpty() && box->windowTitle() != title))
            return;
        poll->stop();
        poll->deleteLater();
        if (text)
            *text = box->text() + "\n" + box->informativeText();
        box->button(button)->click();
    });
    poll->start(30);
}

/// Closes the next question box with Esc, as a user who only wants it gone.
void pressEscapeOnNextQuestion() {
    auto* poll = new QTimer;
    QObject::connect(poll, &QTimer::timeout, [poll] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            poll->stop();
            poll->deleteLater();
            QTest::keyClick(box, Qt::Key_Escape);
        }
    });
    poll->start(30);
}

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(bytes);
}

}  // namespace

class CrashRestoreTest : public QObject {
    Q_OBJECT
  private slots:
    void init() {
        QDir(Autosave::folder()).removeRecursively();  // nothing left by another test
    }

    void aRunKilledWithSigkillIsRestoredStepForStep() {
        QProcess child;
        const QString folder = startChild(child, "run");
        QVERIFY2(!folder.isEmpty(), "the child did not start");
        QVERIFY2(waitForAutosave(folder,
                                 [](const Experiment& e) { return e.run && e.run->steps > 2000; }),
                 "no autosave of a run past 2000 steps");
        child.kill();  // SIGKILL: no clean-up of any kind
        QVERIFY(child.waitForFinished(10'000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        // What the last autosave had: the run to restore.
        const auto saved =
            loadExperimentFile(QDir(folder).filePath("experiment.json").toStdString());
        QVERIFY(saved.ok() && saved->run);

        MainWindow window;
        QVERIFY(window.files()->openMaze(spiralPath(), nullptr, OnFailure::Quiet));
        window.show();
        Autosave autosave({window.controller(), window.files(), window.mazeEditor()});
        QCOMPARE(Autosave::orphanedSessions(), QStringList{folder});
        answerNextQuestion(QMessageBox::Yes);
        QVERIFY(offerAutosaveRestore(autosave, &window));
        const Simulation& sim = window.controller()->simulation();
        QCOMPARE(sim.history().size(), saved->run->steps);
        QCOMPARE(sim.qTable().values(), saved->run->qTable);
        QCOMPARE(sim.tau(), saved->run->tau);
        QVERIFY(!window.controller()->isRunning());
        // The copy moved: saved again as this process's session, the old folder gone.
        QVERIFY(!QDir(folder).exists());
        QVERIFY(QFileInfo::exists(QDir(autosave.sessionFolder()).filePath("experiment.json")));
        QVERIFY(Autosave::orphanedSessions().isEmpty());
        QVERIFY(window.files()->runUnsaved());  // no file of the user's holds it: quitting asks
    }

    void editsKilledWithSigkillAreRestoredUnsaved() {
        QProcess child;
        const QString folder = startChild(child, "edit");
        QVERIFY2(!folder.isEmpty(), "the child did not start");
        QVERIFY(waitForAutosave(folder, [](const Experiment&) { return true; }));
        QTest::qWait(2 * kAutosaveIntervalMs);  // the edit is in the editor's file too
        child.kill();
        QVERIFY(child.waitForFinished(10'000));

        MainWindow window;
        QVERIFY(window.files()->openMaze(spiralPath(), nullptr, OnFailure::Quiet));
        window.show();
        const Maze expected = editedSpiral(window.controller()->maze());
        Autosave autosave({window.controller(), window.files(), window.mazeEditor()});
        answerNextQuestion(QMessageBox::Yes);
        QVERIFY(offerAutosaveRestore(autosave, &window));
        MazeEditor* editor = window.mazeEditor();
        QVERIFY(editor->isEditing());
        QVERIFY(editor->document()->isDirty());  // restored, still to be saved
        QCOMPARE(editor->document()->maze(), expected);
        QCOMPARE(editor->document()->path(), spiralPath());
        editor->document()->undoStack()->undo();  // one undo gives the maze before the edits
        QCOMPARE(editor->document()->maze(), window.controller()->maze());
    }

    void declinedOrAfterACleanExitNothingIsRestored() {
        QProcess child;
        const QString folder = startChild(child, "clean");
        QVERIFY(child.waitForFinished(20'000));
        QCOMPARE(child.exitCode(), 0);
        QVERIFY(!QDir(folder).exists());
        QVERIFY(Autosave::orphanedSessions().isEmpty());

        // A crash whose offer is put off (Keep for later, or Esc): the copy stays, offered again;
        // only Delete removes it.
        const QString killed = startChild(child, "edit");
        QVERIFY(waitForAutosave(killed, [](const Experiment&) { return true; }));
        child.kill();
        QVERIFY(child.waitForFinished(10'000));
        MainWindow window;
        QVERIFY(window.files()->openMaze(spiralPath(), nullptr, OnFailure::Quiet));
        Autosave autosave({window.controller(), window.files(), window.mazeEditor()});
        QString question;
        answerNextQuestion(QMessageBox::No, &question);
        QVERIFY(!offerAutosaveRestore(autosave, &window));
        QVERIFY(!window.mazeEditor()->document()->isDirty());
        QCOMPARE(Autosave::orphanedSessions(), QStringList{killed});
        QVERIFY2(question.contains(QDir::toNativeSeparators(killed)), qPrintable(question));
        pressEscapeOnNextQuestion();
        QVERIFY(!offerAutosaveRestore(autosave, &window));
        QCOMPARE(Autosave::orphanedSessions(), QStringList{killed});
        answerNextQuestion(QMessageBox::Discard);
        QVERIFY(!offerAutosaveRestore(autosave, &window));
        QVERIFY(Autosave::orphanedSessions().isEmpty());
        QVERIFY(!QDir(killed).exists());
    }

    void aFailedRestoreKeepsTheCopyAndSaysWhere() {
        const QString broken = QDir(Autosave::folder()).filePath("session-2147480001");
        QVERIFY(QDir().mkpath(broken));
        writeFile(QDir(broken).filePath("editor.json"), "{\"format\": \"something else\"}");
        MainWindow window;
        QVERIFY(window.files()->openMaze(spiralPath(), nullptr, OnFailure::Quiet));
        window.controller()->runSteps(25);
        Autosave autosave({window.controller(), window.files(), window.mazeEditor()});
        QString warning;
        answerNextQuestion(QMessageBox::Yes, nullptr, "Restore the last session?");
        answerNextQuestion(QMessageBox::Ok, &warning, "Cannot restore the session");
        QVERIFY(!offerAutosaveRestore(autosave, &window));
        QVERIFY2(warning.contains("not a QNav autosave") &&
                     warning.contains(QDir::toNativeSeparators(broken)),
                 qPrintable(warning));
        QVERIFY(QFileInfo::exists(QDir(broken).filePath("editor.json")));  // kept, to retry or send
        QCOMPARE(window.controller()->simulation().history().size(), std::size_t(25));
    }

    void ofSeveralSessionsTheNewestIsOfferedAndTheOthersStay() {
        QStringList folders;
        for (const char* name :
             {"session-2147480011", "session-2147480012", "session-2147480013"}) {
            folders << QDir(Autosave::folder()).filePath(name);
            QVERIFY(QDir().mkpath(folders.back()));
            writeFile(QDir(folders.back()).filePath("editor.json"), "{}");
            QTest::qWait(20);  // newest last, by time
        }
        QCOMPARE(Autosave::orphanedSessions().value(0), folders.back());
        MainWindow window;
        Autosave autosave({window.controller(), window.files(), window.mazeEditor()});
        QString question;
        answerNextQuestion(QMessageBox::Discard, &question);
        QVERIFY(!offerAutosaveRestore(autosave, &window));
        QVERIFY2(question.contains("2 older session") &&
                     question.contains(QDir::toNativeSeparators(Autosave::folder())),
                 qPrintable(question));
        QVERIFY(!QDir(folders.back()).exists());  // the one deleted
        QCOMPARE(Autosave::orphanedSessions(), (QStringList{folders[1], folders[0]}));
    }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    if (argc > 1 && QString(argv[1]).startsWith("--child-"))
        return runChild(QString(argv[1]).mid(8));
    CrashRestoreTest test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "CrashRestoreTest.moc"
