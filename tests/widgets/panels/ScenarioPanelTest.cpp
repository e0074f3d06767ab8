// The scenario panel (widgets/panels/ScenarioPanel): the loaded scenario's text, a button to the
// chart it points at (asked for when it loads), and its run's figures, counted here again from
// the steps themselves.
#include "core/config/Scenarios.h"
#include "core/runner/Simulation.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/panels/ScenarioPanel.h"

#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

using namespace qnav;

class ScenarioPanelTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QLocale::setDefault(QLocale::c()); }

    void aScenarioShowsItsTextAndAsksForItsChart() {
        History empty;
        ScenarioPanel panel([&]() -> const History& { return empty; });
        QVERIFY(!panel.hasScenario());
        QVERIFY(panel.findChild<QPushButton*>("scenarioChartButton")->isHidden());
        QSignalSpy asked(&panel, &ScenarioPanel::chartRequested);
        const Scenario* tau = findScenario("tau-to-zero");
        QVERIFY(tau);
        panel.setScenario(*tau);
        QVERIFY(panel.hasScenario());
        QCOMPARE(panel.findChild<QLabel*>("scenarioTitle")->text(),
                 QString::fromStdString(tau->title));
        QCOMPARE(panel.findChild<QLabel*>("scenarioDescription")->text(),
                 QString::fromStdString(tau->description));
        QVERIFY(panel.findChild<QLabel*>("scenarioCommandLine")
                    ->text()
                    .contains("qnav-cli run --maze mazes/spiral.json --preset tau-to-zero"));
        QCOMPARE(asked.size(), 1);  // its chart, shown as it loads
        QCOMPARE(asked.at(0).at(0).value<HistoryCharts::Figure>(),
                 HistoryCharts::Figure::TauReward);
        auto* button = panel.findChild<QPushButton*>("scenarioChartButton");
        QVERIFY(!button->isHidden());
        QVERIFY(
            button->text().contains(HistoryCharts::figureTitle(HistoryCharts::Figure::TauReward)));
        button->click();
        QCOMPARE(asked.size(), 2);
        panel.clearScenario();
        QVERIFY(!panel.hasScenario());
        QVERIFY(button->isHidden());
    }

    void everyScenarioPointsAtTheChartItsTextNames() {
        // The texts that name Fig. 9 or the backward moves point at the action history.
        for (const Scenario& s : scenarios())
            if (s.description.find("Fig. 9") != std::string::npos)
                QCOMPARE(ScenarioPanel::figureOf(s.watchedChart), HistoryCharts::Figure::Actions);
        QCOMPARE(ScenarioPanel::figureOf(findScenario("paper-run")->watchedChart),
                 HistoryCharts::Figure::Actions);
    }

    void theFiguresAreTheRunsOwn() {
        SimulationParams params;
        params.maxSteps = 300;
        params.episodes = 3;
        Simulation sim(testing::bundledMaze(), params);
        sim.runAll();
        const History& history = sim.history();
        ScenarioPanel panel([&]() -> const History& { return history; });
        // Counted from the steps, not by the analysis the panel uses.
        int escaped = 0, collisions = 0, backBefore = 0, backAfter = 0, turns = 0;
        int pairs = 0, alternations = 0;
        for (const auto& e : history.episodes())
            escaped += e.escaped ? 1 : 0;
        for (std::size_t i = 0; i < history.size(); ++i) {
            const StepRecord& s = history.steps()[i];
            collisions += s.has(StepRecord::kCollided) ? 1 : 0;
            if (s.action == Action::Backward)
                (i < 150 ? backBefore : backAfter) += 1;
            turns += s.action == Action::Left || s.action == Action::Right ? 1 : 0;
            if (i > 0 && history.episodeOfStep(i) == history.episodeOfStep(i - 1)) {
                ++pairs;
                const Action before = history.steps()[i - 1].action;
                alternations += (before == Action::Left && s.action == Action::Right) ||
                                        (before == Action::Right && s.action == Action::Left)
                                    ? 1
                                    : 0;
            }
        }
        auto percent = [](double part, double whole) {
            return QString::number(whole > 0 ? 100.0 * part / whole : 0.0, 'f', 0);
        };
        const QStringList expected{
            QString("Steps: %1").arg(history.size()),
            QString("Episodes escaped: %1 of %2").arg(escaped).arg(history.episodes().size()),
            QString("Collisions: %1").arg(collisions),
            QString("Backward moves: %1 up to step 150, %2 after").arg(backBefore).arg(backAfter),
            QString("L-R alternations: %1 % of consecutive steps")
                .arg(percent(alternations, pairs)),
            QString("Turns (L or R): %1 % of steps")
                .arg(percent(turns, static_cast<double>(history.size())))};
        QCOMPARE(panel.runFigures(), expected);
        QVERIFY(backBefore + backAfter > 0 || turns > 0);  // a run with something to count
    }
};

QTEST_MAIN(ScenarioPanelTest)
#include "ScenarioPanelTest.moc"
