// The session's files: steps.csv equal to the CLI's bytes, Q-table and experiment round trips,
// a bad file leaving the state as it was, and save dialogs that open in a folder that exists.
#include "tests/widgets/support/TestSupport.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QProcess>
#include <QProgressDialog>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <sys/stat.h>

using namespace qnav;

class SessionFilesTest : public QObject {
    Q_OBJECT
  private slots:
    void saveDialogsOpenInAFolderThatExists() {
        const QString documents =
            QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
        QVERIFY2(!QFileInfo::exists(documents), "the test's HOME has Documents: remove it");
        QCOMPARE(SessionFiles::saveFolder(), QDir::homePath());
        SimulationController c;
        SessionFiles files(&c, nullptr);
        const auto proposedBySaveExperiment = [&files] {
            QString proposed;
            QTimer answer;
            QObject::connect(&answer, &QTimer::timeout, [&] {
                if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
                    answer.stop();
                    proposed = dialog->directory().absolutePath() + "/" +
                               dialog->selectedFiles().value(0).section('/', -1);
                    dialog->reject();
                }
            });
            answer.start(30);
            const bool saved = files.chooseAndSaveExperiment();  // cancelled: false
            return saved ? QStringLiteral("saved although cancelled") : proposed;
        };
        QCOMPARE(proposedBySaveExperiment(), QDir::homePath() + "/experiment.json");
        QVERIFY(QDir().mkpath(documents));
        QCOMPARE(SessionFiles::saveFolder(), documents);
        QCOMPARE(proposedBySaveExperiment(), documents + "/experiment.json");
        QVERIFY(QDir(documents).removeRecursively());
    }

    void stepsCsvEqualsTheCliBytes() {
        QTemporaryDir dir;
        const QString maze = QString(QNAV_MAZE_DIR) + "/spiral.json";
        QProcess cli;
        cli.start(QNAV_CLI_PATH, {"run", "--maze", maze, "--seed", "7", "--steps", "300", "--set",
                                  "eta=0.4", "--out", dir.filePath("cli")});
        QVERIFY(cli.waitForFinished(60000));
        QCOMPARE(cli.exitCode(), 0);

        SimulationParams p;
        p.seed = 7;
        p.maxSteps = 300;
        p.eta = 0.4;
        SimulationController c;
        c.setParams(p);
        SessionFiles files(&c, nullptr);
        QVERIFY(files.openMaze(maze, nullptr, OnFailure::Quiet));
        c.runSteps(300);  // stops early if the episode ends, as the CLI's single episode does
        QString error;
        QVERIFY2(files.exportStepsCsv(dir.filePath("gui.csv"), &error, OnFailure::Quiet),
                 qPrintable(error));
        const QByteArray gui = testing::fileBytes(dir.filePath("gui.csv"));
        const QByteArray fromCli = testing::fileBytes(dir.filePath("cli/steps.csv"));
        QVERIFY(fromCli.size() > 10000);
        QCOMPARE(gui, fromCli);
    }

    void qTableRoundTripsThroughCsvAndJson() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        SessionFiles files(&c, nullptr);
        c.runSteps(200);
        const QTable learned = c.simulation().qTable();
        QTemporaryDir dir;
        for (const char* name : {"q.csv", "q.json"}) {
            QString error;
            QVERIFY2(files.exportQTable(dir.filePath(name), &error, OnFailure::Quiet),
                     qPrintable(error));
            c.resetLearning();
            QCOMPARE(c.simulation().qTable(), QTable(6));
            QVERIFY2(files.importQTable(dir.filePath(name), &error, OnFailure::Quiet),
                     qPrintable(error));
            QCOMPARE(c.simulation().qTable(), learned);
        }
        // A broken table is refused and the current one kept.
        QFile bad(dir.filePath("bad.csv"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("state,L,R,F\n123,1,2,x\n");
        bad.close();
        QString error;
        QVERIFY(!files.importQTable(dir.filePath("bad.csv"), &error, OnFailure::Quiet));
        QVERIFY(error.contains("line 2"));
        QCOMPARE(c.simulation().qTable(), learned);
        // A table of another version, and a state's row twice, are refused too.
        const auto writeTable = [&dir](const char* name, const QByteArray& text) {
            QFile file(dir.filePath(name));
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(text);
        };
        QByteArray future = testing::fileBytes(dir.filePath("q.json"));
        future.replace("\"version\": 1", "\"version\": 99");
        QVERIFY(future.contains("\"version\": 99"));
        writeTable("future.json", future);
        QVERIFY(!files.importQTable(dir.filePath("future.json"), &error, OnFailure::Quiet));
        QVERIFY2(error.contains("/version: expected 1"), qPrintable(error));
        QByteArray twice = testing::fileBytes(dir.filePath("q.csv"));
        twice += twice.mid(twice.indexOf('\n') + 1,
                           twice.indexOf('\n', twice.indexOf('\n') + 1) - twice.indexOf('\n'));
        writeTable("twice.csv", twice);
        QVERIFY(!files.importQTable(dir.filePath("twice.csv"), &error, OnFailure::Quiet));
        QVERIFY2(error.contains("again (it was on line 2)"), qPrintable(error));
        QCOMPARE(c.simulation().qTable(), learned);
    }

    void experimentRoundTrips() {
        SimulationParams p;
        p.beta = 0.35;
        p.rewards.health[2][1] = 4.0;
        SimulationController c;
        c.setParams(p);
        c.setMaze(testing::bundledMaze("field-test.json"), "field-test.json");
        SessionFiles files(&c, nullptr);
        c.runSteps(80);
        const QTable learned = c.simulation().qTable();
        QTemporaryDir dir;
        QString error;
        QVERIFY2(files.saveExperiment(dir.filePath("e.json"), &error, OnFailure::Quiet),
                 qPrintable(error));
        SimulationController other;
        SessionFiles otherFiles(&other, nullptr);
        QVERIFY2(otherFiles.openExperiment(dir.filePath("e.json"), &error, OnFailure::Quiet),
                 qPrintable(error));
        QCOMPARE(other.params().beta, 0.35);
        QCOMPARE(other.params().rewards.health[2][1], 4.0);
        QCOMPARE(other.maze(), c.maze());
        QCOMPARE(other.simulation().qTable(), learned);
    }

    void aBadMazeLeavesTheSessionAsItWas() {
        SimulationController c;
        SessionFiles files(&c, nullptr);
        QVERIFY(files.openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr, OnFailure::Quiet));
        c.runSteps(30);
        QTemporaryDir dir;
        QFile bad(dir.filePath("bad.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(
            "{\"format\": \"qnav-maze\", \"version\": 1, \"walls\": [{\"from\": [0, 0], \"to\": "
            "[0, 0]}],"
            " \"start\": {\"position\": [5, 5]}, \"exit\": {\"min\": [0, 0], \"max\": [1, 1]}}");
        bad.close();
        QString error;
        QVERIFY(!files.openMaze(dir.filePath("bad.json"), &error, OnFailure::Quiet));
        QVERIFY(error.contains("bad.json"));
        QVERIFY(error.contains("/walls/0"));
        QCOMPARE(c.simulation().history().size(), std::size_t(30));
        QCOMPARE(c.maze(), testing::bundledMaze());
    }

    /// An experiment file of about `episodes` x 200 steps, made by qnav-cli.
    static QString longExperiment(const QTemporaryDir& dir, int episodes) {
        QProcess cli;
        const QString file = dir.filePath(QStringLiteral("long-%1.json").arg(episodes));
        cli.start(QNAV_CLI_PATH, {"run", "--maze", "spiral", "--seed", "5", "--episodes",
                                  QString::number(episodes), "--no-steps-csv", "--out",
                                  dir.filePath("out"), "--save-experiment", file});
        if (!cli.waitForFinished(120000) || cli.exitCode() != 0)
            qWarning() << cli.readAllStandardError();
        return file;
    }

    void aLongRunReopensWithinTheMemoryBudget() {
        QTemporaryDir dir;
        const QString file = longExperiment(dir, 2500);  // about 500,000 steps: 32 MB of records
        SimulationController c;
        constexpr std::size_t kBudgetBytes = 4 << 20;
        c.setHistoryMemoryBudget(kBudgetBytes, dir.path(), std::size_t{1} << 30);
        SessionFiles files(&c, nullptr);
        QString error;
        QVERIFY2(files.openExperiment(file, &error, OnFailure::Quiet), qPrintable(error));
        const auto& history = c.simulation().history();
        QVERIFY(history.size() > 400'000);
        QVERIFY(history.usesStore());
        // The step records beyond the budget are in the store, not on the heap.
        QVERIFY2(history.memoryBytes() < kBudgetBytes + (2 << 20),
                 qPrintable(QString::number(history.memoryBytes())));
        // And they read back exactly: the run saves again to the same bytes.
        QVERIFY2(files.saveExperiment(dir.filePath("again.json"), &error, OnFailure::Quiet),
                 qPrintable(error));
        QJsonDocument original = QJsonDocument::fromJson(testing::fileBytes(file));
        QJsonObject withoutName = original.object();
        withoutName.remove(
            "maze_file");  // the CLI names the maze file; the window does not know it
        QCOMPARE(QJsonDocument::fromJson(testing::fileBytes(dir.filePath("again.json"))).object(),
                 withoutName);
    }

    void openingALongRunCanBeCancelledAndKeepsTheSession() {
        QTemporaryDir dir;
        const QString file = longExperiment(dir, 6000);  // over a million steps: seconds to open
        SimulationController c;
        SessionFiles files(&c, nullptr);
        QVERIFY(files.openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr, OnFailure::Quiet));
        c.runSteps(40);
        const QTable learned = c.simulation().qTable();
        // The progress dialog appears while it re-creates the run; Cancel it as a user would.
        bool sawProgress = false;
        QTimer cancelWhenShown;
        connect(&cancelWhenShown, &QTimer::timeout, this, [&] {
            for (QWidget* window : QApplication::topLevelWidgets())
                if (auto* progress = qobject_cast<QProgressDialog*>(window);
                    progress && progress->isVisible()) {
                    sawProgress = true;
                    progress->cancel();
                }
        });
        cancelWhenShown.start(20);
        QElapsedTimer clock;
        clock.start();
        QString error;
        QVERIFY(!files.openExperiment(file, &error, OnFailure::Quiet));
        cancelWhenShown.stop();
        QVERIFY(sawProgress);
        QVERIFY2(error.contains("cancelled"), qPrintable(error));
        QCOMPARE(c.simulation().history().size(), std::size_t(40));
        QCOMPARE(c.simulation().qTable(), learned);
    }

    void devicesPipesAndReadOnlyFilesAreRefused() {
        SimulationController c;
        SessionFiles files(&c, nullptr);
        QVERIFY(files.openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr, OnFailure::Quiet));
        c.runSteps(25);
        QTemporaryDir dir;
        const QString fifo = dir.filePath("pipe.json");
        QCOMPARE(::mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
        for (const QString& device : {QStringLiteral("/dev/zero"), fifo}) {
            QString error;
            QVERIFY(!files.openMaze(device, &error,
                                    OnFailure::Quiet));  // at once: no endless read, no wait
            QVERIFY2(error.contains(device) && error.contains("not a file"), qPrintable(error));
            QVERIFY(!files.openExperiment(device, &error, OnFailure::Quiet));
            QVERIFY2(error.contains(device) && error.contains("not a file"), qPrintable(error));
            QVERIFY(!files.importQTable(device, &error, OnFailure::Quiet));
            QVERIFY2(error.contains("not a file"), qPrintable(error));
        }
        QCOMPARE(c.simulation().history().size(), std::size_t(25));
        // A read-only file is not replaced by a save.
        const QString kept = dir.filePath("kept.json");
        QFile protectedFile(kept);
        QVERIFY(protectedFile.open(QIODevice::WriteOnly));
        protectedFile.write("the teacher's file");
        protectedFile.close();
        QVERIFY(
            protectedFile.setPermissions(QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther));
        QString error;
        QVERIFY(!files.saveExperiment(kept, &error, OnFailure::Quiet));
        QVERIFY2(error.contains("read-only"), qPrintable(error));
        QVERIFY(!files.exportStepsCsv(kept, &error, OnFailure::Quiet));
        QVERIFY(!files.exportQTable(kept, &error, OnFailure::Quiet));
        QCOMPARE(testing::fileBytes(kept), QByteArray("the teacher's file"));
    }

    // Asking for the message does not silence the dialog: only OnFailure::Quiet does. The one
    // dialog names what could not be done and gives the located message whole.
    void aFailureShowsTheDialogUnlessAskedToBeQuiet() {
        SimulationController c;
        SessionFiles files(&c, nullptr);
        QTemporaryDir dir;
        const QString bad = dir.filePath("bad.csv");
        {
            QFile file(bad);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("state,L,R,F\n123,1,2\n");
        }
        QString shownTitle, shownText;
        QTimer::singleShot(0, [&] {
            const auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (!box)
                return;
            shownTitle = box->windowTitle();
            shownText = box->text();
            QTimer::singleShot(0, box, &QMessageBox::accept);
        });
        QString error;
        QVERIFY(!files.importQTable(bad, &error));
        QCOMPARE(shownTitle, QStringLiteral("Cannot import the Q-table"));
        QVERIFY2(shownText.startsWith(bad + ": "), qPrintable(shownText));
        QCOMPARE(shownText, error);
        QVERIFY(c.simulation().qTable() == QTable(c.simulation().encoder().stateCount()));
    }
};

QTEST_MAIN(SessionFilesTest)
#include "SessionFilesTest.moc"
