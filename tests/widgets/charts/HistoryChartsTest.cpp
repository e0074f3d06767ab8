// The charts of the paper's figures: a hidden figure gets no points but its lines follow the state
// count; Fig. 11 drops chosen states the encoding does not have; presentation mode widens the
// Q-value lines and enlarges the fonts.
#include "core/runner/Simulation.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/charts/AllActionValuesChart.h"
#include "widgets/charts/ChosenStatesChart.h"
#include "widgets/charts/HistoryCharts.h"
#include "widgets/charts/HistorySeries.h"
#include "widgets/charts/PlotLineLayer.h"

#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QSignalSpy>
#include <QValueAxis>
#include <QtTest>

#include <memory>

using namespace qnav;

namespace {

/// A run of `steps` decisions with `encoding`, and its series.
struct Run {
    Run(StateEncoding encoding, int steps) {
        SimulationParams params;
        params.encoding = encoding;
        params.maxSteps = steps;
        simulation = std::make_unique<Simulation>(testing::bundledMaze(), params);
        simulation->runAll();
        series.consume(simulation->history(), simulation->encoder().stateCount());
    }
    std::unique_ptr<Simulation> simulation;
    HistorySeries series;
};

QStringList lineNames(const QChart* chart) {
    QStringList names;
    for (const QAbstractSeries* series : chart->series())
        names << series->name();
    return names;
}

}  // namespace

class HistoryChartsTest : public QObject {
    Q_OBJECT
  private slots:
    void aHiddenFigureFollowsTheStatesButDrawsNothing() {
        const Run run(StateEncoding::Rank, 120);
        HistoryCharts charts;
        AllActionValuesChart* values = charts.allActionValuesChart();
        QSignalSpy rebuilt(values, &AllActionValuesChart::linesRebuilt);
        charts.update(run.series, run.simulation->encoder(),
                      HistoryCharts::figureBit(HistoryCharts::Figure::Actions));
        QCOMPARE(rebuilt.count(), 1);
        QCOMPARE(values->stateCount(), 6);
        QVERIFY(values->series(5, 2));
        QCOMPARE(values->series(5, 2)->name(), QString("[3 2 1] F"));
        QVERIFY(!values->series(6, 0));
        QVERIFY(values->layer()->points(0).isEmpty());
        QCOMPARE(charts.chosenStatesChart()->chart()->series().size(), 6);
        // Shown: the points come, the lines stay.
        charts.update(run.series, run.simulation->encoder());
        QCOMPARE(rebuilt.count(), 1);
        QVERIFY(!values->layer()->points(0).isEmpty());
        QCOMPARE(HistoryCharts::figureTitle(HistoryCharts::Figure::AllQValues),
                 charts.chart(HistoryCharts::Figure::AllQValues)->title());
    }

    void theLearningCurveCountsStepsFromZero() {
        SimulationParams params;
        params.maxSteps = 400;
        params.episodes = 6;
        Simulation sim(testing::bundledMaze(), params);
        sim.runAll();
        HistorySeries series;
        series.consume(sim.history(), sim.encoder().stateCount());
        HistoryCharts charts;
        charts.update(series, sim.encoder());
        const QChart* chart = charts.chart(HistoryCharts::Figure::LearningCurve);
        const auto* steps = qobject_cast<QValueAxis*>(chart->axes(Qt::Vertical).front());
        const auto* episodes = qobject_cast<QValueAxis*>(chart->axes(Qt::Horizontal).front());
        QCOMPARE(steps->min(), 0.0);  // no axis below zero steps
        double most = 0;
        for (const auto& e : sim.history().episodes())
            most = std::max<double>(most, static_cast<double>(e.stepCount));
        QVERIFY(steps->max() >= most && steps->max() <= 2.0 * most);
        QCOMPARE(episodes->min(), 0.5);
        QCOMPARE(episodes->max(), 6.5);  // the episodes there are, no further
    }

    void chosenStatesTheEncodingLacksDropOut() {
        const Run binned(StateEncoding::Binned, 60);
        const Run rank(StateEncoding::Rank, 60);
        ChosenStatesChart chart;
        QCOMPARE(chart.chosenStates(),
                 (std::vector<int>{*rankStateFromLabel("231"), *rankStateFromLabel("213")}));
        chart.setChosenStates({20});
        chart.update(binned.series, binned.simulation->encoder());
        QCOMPARE(chart.chosenStates(), (std::vector<int>{20}));
        const QString state =
            QString::fromStdString(stateVectorText(binned.simulation->encoder().label(20)));
        QCOMPARE(lineNames(chart.chart()), (QStringList{state + " L", state + " R", state + " F"}));
        // Six states have no state 20: no lines, rather than lines of a state that is not there.
        chart.update(rank.series, rank.simulation->encoder());
        QVERIFY(chart.chosenStates().empty());
        QVERIFY(chart.chart()->series().isEmpty());
        chart.setChosenStates({20, 1});
        chart.update(rank.series, rank.simulation->encoder());
        QCOMPARE(chart.chosenStates(), (std::vector<int>{1}));
        QCOMPARE(lineNames(chart.chart()), (QStringList{"[1 3 2] L", "[1 3 2] R", "[1 3 2] F"}));
    }

    void presentationScaleWidensTheQValueLinesAndFonts() {
        const Run run(StateEncoding::Rank, 60);
        HistoryCharts charts;
        charts.update(run.series, run.simulation->encoder());
        const QFont ownTitle = charts.chart(HistoryCharts::Figure::TauReward)->titleFont();
        const QFont ownLabels =
            charts.chart(HistoryCharts::Figure::TauReward)->axes().back()->labelsFont();
        QLineSeries* value = charts.allActionValuesChart()->series(0, 0);
        auto* chosen =
            qobject_cast<QLineSeries*>(charts.chosenStatesChart()->chart()->series().front());
        QCOMPARE(value->pen().widthF(), 1.0);
        QCOMPARE(chosen->pen().widthF(), 2.0);
        charts.setPresentationScale(1.6);
        charts.update(run.series, run.simulation->encoder());
        value = charts.allActionValuesChart()->series(0, 0);
        chosen = qobject_cast<QLineSeries*>(charts.chosenStatesChart()->chart()->series().front());
        QCOMPARE(value->pen().widthF(), 2.0);
        QCOMPARE(chosen->pen().widthF(), 3.2);
        for (int f = 0; f < HistoryCharts::kFigureCount; ++f) {
            const QChart* chart = charts.chart(static_cast<HistoryCharts::Figure>(f));
            QCOMPARE(chart->titleFont().pointSizeF(), 11.0 * 1.6);
            QVERIFY(chart->titleFont().bold());
            QCOMPARE(chart->legend()->font().pointSizeF(), 8.5 * 1.6);
            for (const QAbstractAxis* axis : chart->axes()) {
                QCOMPARE(axis->labelsFont().pointSizeF(), 8.5 * 1.6);
                QCOMPARE(axis->titleFont().pointSizeF(), 9.0 * 1.6);
            }
        }
        // Back to 1: the charts' own fonts, not the sizes a scale of 1 would compute.
        charts.setPresentationScale(1.0);
        charts.update(run.series, run.simulation->encoder());
        QCOMPARE(charts.chart(HistoryCharts::Figure::TauReward)->titleFont(), ownTitle);
        QCOMPARE(charts.chart(HistoryCharts::Figure::TauReward)->axes().back()->labelsFont(),
                 ownLabels);
        QCOMPARE(charts.allActionValuesChart()->series(0, 0)->pen().widthF(), 1.0);
        QCOMPARE(qobject_cast<QLineSeries*>(charts.chosenStatesChart()->chart()->series().front())
                     ->pen()
                     .widthF(),
                 2.0);
    }

    void fullRedrawsAreCountedPerFigure() {
        const Run run(StateEncoding::Rank, 60);
        HistoryCharts charts;
        charts.update(run.series, run.simulation->encoder());
        QChartView view(charts.chart(HistoryCharts::Figure::AllQValues));  // owns the chart now
        view.resize(600, 300);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.viewport()->repaint();
        QVERIFY(charts.fullRedrawCount(HistoryCharts::Figure::AllQValues) >= 1);
        // The others are on no screen: nothing drawn, let alone redrawn.
        QCOMPARE(charts.fullRedrawCount(HistoryCharts::Figure::Actions), 0);
        QCOMPARE(charts.fullRedrawCount(HistoryCharts::Figure::TauReward), 0);
    }
};

QTEST_MAIN(HistoryChartsTest)
#include "HistoryChartsTest.moc"
