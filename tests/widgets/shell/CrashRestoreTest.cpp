// Issue 14, point 4: nothing lost on a crash. This program runs QNav's window in a child process
// of its own (the same program started with --child-run or --child-edit) that autosaves every
// 150 ms; the test kills it with SIGKILL, during a run and during editing, then starts a window
// as QNav starts, accepts the restore offer and finds the run (every step, the Q-table, tau) and
// the unsaved edits as the last autosave had them. After a clean exit nothing is offered.
#include "core/formats/ExperimentFile.h"
#include "core/maze/MazeJson.h"
#include "tests/widgets/TestSupport.h"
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
    if (!window.files()->openMaze(spiralPath(), nullptr, true))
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

/// Answers the next question box with `button`.
void answerNextQuestion(QMessageBox::StandardButton button) {
    auto* poll = new QTimer;
    QObject::connect(poll, &QTimer::timeout, [poll, button] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            poll->stop();
            poll->deleteLater();
            box->button(button)->click();
        }
    });
    poll->start(30);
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
        QVERIFY(window.files()->openMaze(spiralPath(), nullptr, true));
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
        QVERIFY(!QDir(folder).exists());
        QVERIFY(Autosave::orphanedSessions().isEmpty());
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
        QVERIFY(window.files()->openMaze(spiralPath(), nullptr, true));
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

        // A crash whose offer is declined: the session is dropped, and not offered again.
        const QString killed = startChild(child, "edit");
        QVERIFY(waitForAutosave(killed, [](const Experiment&) { return true; }));
        child.kill();
        QVERIFY(child.waitForFinished(10'000));
        MainWindow window;
        QVERIFY(window.files()->openMaze(spiralPath(), nullptr, true));
        Autosave autosave({window.controller(), window.files(), window.mazeEditor()});
        answerNextQuestion(QMessageBox::No);
        QVERIFY(!offerAutosaveRestore(autosave, &window));
        QVERIFY(!window.mazeEditor()->document()->isDirty());
        QVERIFY(Autosave::orphanedSessions().isEmpty());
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
