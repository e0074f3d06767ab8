// Runs of millions of steps through the window's own ways in: File > Open experiment and the
// crash-restore of an autosave, past every thinning of the run's journal (RunJournal::
// kMaxCheckpoints checkpoints are passed at about 4.2 x 10^6 steps). The run made by qnav-cli,
// reopened in the window within its memory budget, saves again to the same bytes. Opt-in (label
// "slow"): `ctest -L slow`; QNAV_LONG_SESSION_EPISODES sets the size (default 40,000 episodes,
// about 10^7 steps).
#include "tests/widgets/support/TestSupport.h"
#include "widgets/session/HistoryBudget.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/Autosave.h"
#include "widgets/shell/MainWindow.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace qnav;

namespace {

/// The experiment file's JSON without the maze's file name (the CLI knows it, the window not).
QJsonObject withoutMazeFile(const QByteArray& text) {
    QJsonObject object = QJsonDocument::fromJson(text).object();
    object.remove("maze_file");
    return object;
}

}  // namespace

class LongSessionTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        const int episodes = qEnvironmentVariableIsSet("QNAV_LONG_SESSION_EPISODES")
                                 ? qEnvironmentVariableIntValue("QNAV_LONG_SESSION_EPISODES")
                                 : 40'000;
        file_ = dir_.filePath("long.json");
        QProcess cli;
        cli.start(QNAV_CLI_PATH, {"run", "--maze", "spiral", "--seed", "11", "--episodes",
                                  QString::number(episodes), "--steps", "1000", "--no-steps-csv",
                                  "--out", dir_.filePath("out"), "--save-experiment", file_});
        QVERIFY(cli.waitForFinished(-1));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        const QJsonObject saved = withoutMazeFile(testing::fileBytes(file_));
        steps_ = static_cast<std::size_t>(saved["run"].toObject()["steps"].toDouble());
        qInfo("the run: %zu steps, %lld checkpoints, spacing %d", steps_,
              static_cast<long long>(saved["run"].toObject()["checkpoints"].toArray().size()),
              saved["run"].toObject()["checkpoint_spacing_steps"].toInt());
        QVERIFY(steps_ > 4'300'000);  // past the first thinning
    }

    void opensWithinTheBudgetAndSavesTheSameBytes() {
        MainWindow window;  // its history budget, as a user's window has it
        QElapsedTimer clock;
        clock.start();
        QString error;
        QVERIFY2(window.files()->openExperiment(file_, &error, OnFailure::Quiet),
                 qPrintable(error));
        const double seconds = static_cast<double>(clock.elapsed()) / 1000.0;
        const auto& history = window.controller()->simulation().history();
        QCOMPARE(history.size(), steps_);
        qInfo(
            "opened %zu steps in %.1f s; resident now %.0f MB, at most %.0f MB; history %.0f MB "
            "resident",
            steps_, seconds, testing::statusMb("VmRSS"), testing::statusMb("VmHWM"),
            static_cast<double>(history.memoryBytes()) / 1048576.0);
        QVERIFY(history.usesStore());
        QVERIFY(history.memoryBytes() < (kDefaultHistoryMemoryMB + 16) << 20);
        QVERIFY2(
            window.files()->saveExperiment(dir_.filePath("again.json"), &error, OnFailure::Quiet),
            qPrintable(error));
        QVERIFY(withoutMazeFile(testing::fileBytes(dir_.filePath("again.json"))) ==
                withoutMazeFile(testing::fileBytes(file_)));
    }

    void aCrashCopyRestoresToTheSameBytes() {
        // The autosave of a killed QNav: its folder named after a process that is gone.
        const QString folder = QDir(Autosave::folder()).filePath("session-2147480002");
        QVERIFY(QDir().mkpath(folder));
        QVERIFY(QFile::copy(file_, QDir(folder).filePath("experiment.json")));
        QFile editor(QDir(folder).filePath("editor.json"));
        QVERIFY(editor.open(QIODevice::WriteOnly));
        editor.write(R"({"format": "qnav-autosave-editor", "version": 1, "maze_path": "",
                         "editing": false, "modified": false})");
        editor.close();
        MainWindow window;
        Autosave autosave({window.controller(), window.files(), window.mazeEditor()});
        QString error;
        QVERIFY2(autosave.restore(folder, &error), qPrintable(error));
        QCOMPARE(window.controller()->simulation().history().size(), steps_);
        QVERIFY2(window.files()->saveExperiment(dir_.filePath("restored.json"), &error,
                                                OnFailure::Quiet),
                 qPrintable(error));
        QVERIFY(withoutMazeFile(testing::fileBytes(dir_.filePath("restored.json"))) ==
                withoutMazeFile(testing::fileBytes(file_)));
        QDir(folder).removeRecursively();
    }

  private:
    QTemporaryDir dir_;
    QString file_;
    std::size_t steps_ = 0;
};

QTEST_MAIN(LongSessionTest)
#include "LongSessionTest.moc"
