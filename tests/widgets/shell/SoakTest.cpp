// A run of hours in the window: the spiral at the fastest speed for
// QNAV_SOAK_MINUTES minutes (default 60), the window's own history budget (MainWindow's
// defaults: 160 MB resident, an 8192 MB store that fills after about 35 minutes here). The run
// must never pause, its resident memory must stay within 256 MB (docs/hardening.md), and once the
// store is full its oldest steps are let go; a scrub to the run's first minutes then shows those
// steps exactly, made again from the run's checkpoints. QNAV_SOAK_STORE_MB makes the store smaller,
// so that a short soak lets steps go too. Opt-in (label "slow"): `ctest -L slow -R soak`; prints a
// line a minute (the figures for the notes).
#include "core/runner/QTableCursor.h"
#include "tests/widgets/support/ShownStep.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/session/HistoryBudget.h"
#include "widgets/session/RunPresenter.h"
#include "widgets/session/RunTimeline.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"

#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <filesystem>

using namespace qnav;

namespace {

int environmentInt(const char* name, int fallback) {
    return qEnvironmentVariableIsSet(name) ? qEnvironmentVariableIntValue(name) : fallback;
}

}  // namespace

class SoakTest : public QObject {
    Q_OBJECT
  private slots:
    void anHourAtFullSpeedNeverPausesStaysInItsBudgetAndScrubsBackExactly() {
        const int minutes = environmentInt("QNAV_SOAK_MINUTES", 60);
        const int storeMb = environmentInt("QNAV_SOAK_STORE_MB", 0);
        constexpr double kBudgetMb = 256.0;  // docs/hardening.md's promise for a live run
        MainWindow window;
        QTemporaryDir store;
        if (storeMb > 0)  // before the maze: its run is made with this store
            window.controller()->setHistoryMemoryBudget(std::size_t{kDefaultHistoryMemoryMB} << 20,
                                                        store.path(),
                                                        static_cast<std::size_t>(storeMb) << 20);
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        SimulationParams params = window.controller()->params();
        params.episodes = 1'000'000;  // never ends within the hour
        window.controller()->setParams(params);
        window.controller()->resetLearning();
        window.controller()->setSpeedIndex(static_cast<int>(SimulationController::speeds().size()) -
                                           1);  // as fast as it can
        window.resize(1600, 1000);
        window.show();
        bool ended = false;
        connect(&window, &MainWindow::liveRunEnded, this, [&] { ended = true; });
        window.runLiveFor(minutes * 60.0);
        const History& history = window.controller()->simulation().history();
        QElapsedTimer clock;
        clock.start();
        std::size_t stepsAfterFirstMinute = 0;
        int minute = 0;
        while (!ended) {
            QTest::qWait(1000);
            if (ended)
                break;
            QVERIFY2(window.controller()->isRunning(), "the run paused");
            QVERIFY(!window.controller()->historyFull());
            if (clock.elapsed() < (minute + 1) * 60'000)
                continue;
            ++minute;
            const double rssMb = testing::statusMb("VmRSS");
            if (minute == 1)
                stepsAfterFirstMinute = history.size();
            qInfo("minute %d: %zu steps, %zu let go, resident %.0f MB (history %.0f MB)", minute,
                  history.size(), history.stepsLetGo(), rssMb,
                  static_cast<double>(history.memoryBytes()) / 1048576.0);
        }
        const std::size_t steps = history.size();
        const double mostMb = testing::statusMb("VmHWM");  // the most resident at any moment so far
        qInfo("%d minutes: %zu steps, %zu let go, resident now %.0f MB, at most %.0f MB", minutes,
              steps, history.stepsLetGo(), testing::statusMb("VmRSS"), mostMb);
        QVERIFY(mostMb <= kBudgetMb);
        QVERIFY(steps > stepsAfterFirstMinute);
        if (minutes >= 45 || storeMb > 0)
            QVERIFY2(history.stepsLetGo() > 0, "the store never filled");
        // Scrubs to the run's first seconds and to the end of its first minute: steps the store
        // let go, made again, as a run made by hand (all but its last steps on disk) had them.
        Simulation twin(window.controller()->maze(), params);
        twin.setScanRear(true);
        twin.keepHistoryResidentWithin(std::size_t{16} << 20, store.path().toStdString(),
                                       std::size_t{1} << 34);
        const auto* status = window.findChild<QLabel*>("statusText");
        QVERIFY(status);
        for (const std::size_t index : {std::size_t{999}, stepsAfterFirstMinute - 1}) {
            while (twin.stepIndex() <= index)
                twin.step({});
            QElapsedTimer scrub;
            scrub.start();
            window.timeline()->showStep(static_cast<int>(index));
            qInfo("scrubbed to step %zu (%s) in %.2f s", index + 1,
                  index < history.firstStoredStep() ? "let go, made again" : "still stored",
                  static_cast<double>(scrub.elapsed()) / 1000.0);
            testing::compareShownStep(window, twin.history().steps().back(), twin.qTable());
            if (QTest::currentTestFailed())
                return;
            QVERIFY2(status->text().contains(QString("step %L1 of").arg(index + 1)) ||
                         status->text().contains(QString("step %1 of").arg(index + 1)),
                     qPrintable(status->text()));
        }
        window.timeline()->goLive();
    }
};

QTEST_MAIN(SoakTest)
#include "SoakTest.moc"
