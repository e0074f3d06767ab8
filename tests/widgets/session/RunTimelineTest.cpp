// Which moment the window shows, without a window: a replayed step pauses the run and moves the
// slider and its label, the run keys act on the replay and never make a hidden step, and a
// reset takes the timeline live before any view hears of it.
#include "widgets/session/RunTimeline.h"

#include "tests/widgets/support/TestSupport.h"
#include "widgets/session/SimulationController.h"

#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QtTest>

using namespace qnav;

class RunTimelineTest : public QObject {
    Q_OBJECT
  private:
    struct Fixture {
        SimulationController controller;
        QSlider slider;
        QPushButton liveButton;
        QLabel label;
        RunTimeline timeline{{&controller, &slider, &liveButton, &label}};
        Fixture() {
            controller.setMaze(testing::bundledMaze(), "spiral.json");
            controller.runSteps(30);
        }
    };

  private slots:
    void aReplayedStepPausesAndMovesTheSlider() {
        Fixture f;
        QCOMPARE(f.slider.maximum(), 29);
        QCOMPARE(f.slider.value(), 29);
        QCOMPARE(f.label.text(), QStringLiteral("live \u00B7 30 steps"));
        QVERIFY(!f.liveButton.isEnabled());
        f.controller.run();
        QSignalSpy changed(&f.timeline, &RunTimeline::shownMomentChanged);
        f.timeline.showStep(9);
        QVERIFY(!f.controller.isRunning());
        QVERIFY(f.timeline.replaying());
        QCOMPARE(f.timeline.shownStep(), 9);
        QCOMPARE(f.label.text(), QStringLiteral("step 10 / 30"));
        QVERIFY(f.liveButton.isEnabled());
        QCOMPARE(changed.count(), 1);
        const auto replayed = f.timeline.replayedStep();
        QVERIFY(replayed.has_value());
        // The replayed decision is the recorded one.
        const StepRecord& recorded = f.controller.simulation().history().steps()[9];
        QCOMPARE(replayed->detail.record.action, recorded.action);
        QCOMPARE(replayed->detail.record.state, recorded.state);
        f.timeline.showStep(30);  // past the last: nothing
        QCOMPARE(f.timeline.shownStep(), 9);
        f.liveButton.click();
        QVERIFY(!f.timeline.replaying());
        QVERIFY(!f.timeline.replayedStep().has_value());
        QCOMPARE(changed.count(), 2);
    }

    void theRunKeysActOnTheReplay() {
        Fixture f;
        QSignalSpy messages(&f.timeline, &RunTimeline::message);
        f.timeline.previousStep();  // from live: the last recorded step
        QCOMPARE(f.timeline.shownStep(), 29);
        f.timeline.previousStep();
        QCOMPARE(f.timeline.shownStep(), 28);
        f.timeline.stepKey();  // N during a replay: the next recorded step, no decision
        QCOMPARE(f.timeline.shownStep(), 29);
        QCOMPARE(f.controller.simulation().history().size(), std::size_t(30));
        f.timeline.stepKey();  // after the last: live, and it says so
        QVERIFY(!f.timeline.replaying());
        QCOMPARE(f.controller.simulation().history().size(), std::size_t(30));
        QCOMPARE(messages.count(), 1);
        QVERIFY(messages.last().first().toString().contains("back to live"));
        f.timeline.stepKey();  // live: one decision
        QCOMPARE(f.controller.simulation().history().size(), std::size_t(31));
        f.timeline.nextStep();  // live: Right does nothing
        QVERIFY(!f.timeline.replaying());
        f.timeline.showStep(5);
        f.timeline.runKey();  // Space during a replay: live and running
        QVERIFY(!f.timeline.replaying());
        QVERIFY(f.controller.isRunning());
        QCOMPARE(messages.count(), 2);
        f.controller.pause();
    }

    void aResetGoesLiveBeforeTheViewsHearOfIt() {
        Fixture f;
        f.timeline.showStep(20);
        bool wasLiveAtReset = false;
        QSignalSpy resets(&f.timeline, &RunTimeline::runReset);
        connect(&f.timeline, &RunTimeline::runReset, this,
                [&](bool) { wasLiveAtReset = !f.timeline.replaying(); });
        f.controller.resetLearning();
        QCOMPARE(resets.count(), 1);
        QCOMPARE(resets.last().first().toBool(), false);
        QVERIFY(wasLiveAtReset);
        QCOMPARE(f.label.text(), QStringLiteral("live \u00B7 0 steps"));
        QVERIFY(!f.slider.isEnabled());
        f.controller.setMaze(testing::bundledMaze(), "spiral.json");
        bool newMaze = false;  // among the resets a new maze makes, one says it has its own maze
        for (int i = 1; i < resets.count(); ++i)
            newMaze = newMaze || resets.at(i).first().toBool();
        QVERIFY(newMaze);
    }
};

QTEST_MAIN(RunTimelineTest)
#include "RunTimelineTest.moc"
