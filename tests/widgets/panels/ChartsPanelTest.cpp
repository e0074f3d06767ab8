// The chart tabs: one per figure, the figure on screen is the current tab's, Fig. 11's state
// pickers follow the encoding and choose the states, and the step range of a chart over steps
// reaches whoever listens.
#include "core/learning/StateEncoder.h"
#include "widgets/charts/ActionValueToggleGrid.h"
#include "widgets/charts/ChosenStatesChart.h"
#include "widgets/charts/HistorySeries.h"
#include "widgets/charts/StepRangeChartView.h"
#include "widgets/panels/ChartsPanel.h"

#include <QChartView>
#include <QComboBox>
#include <QSignalSpy>
#include <QtTest>

using namespace qnav;

class ChartsPanelTest : public QObject {
    Q_OBJECT
  private slots:
    void oneTabPerFigureAndTheCurrentOneIsOnScreen() {
        const StateEncoder encoder(StateEncoding::Rank, 300, 1000);
        ChartsPanel panel([&encoder]() -> const StateEncoder& { return encoder; });
        QCOMPARE(panel.count(), HistoryCharts::kFigureCount);
        QCOMPARE(panel.tabText(0), QString("All Q-values"));
        QCOMPARE(panel.tabText(4), QString("tau and reward"));
        QCOMPARE(panel.visibleFigures(), 0u);  // not shown yet
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QCOMPARE(panel.visibleFigures(),
                 HistoryCharts::figureBit(HistoryCharts::Figure::AllQValues));
        panel.setCurrentIndex(2);
        QCOMPARE(panel.visibleFigures(), HistoryCharts::figureBit(HistoryCharts::Figure::Actions));
        for (int f = 0; f < HistoryCharts::kFigureCount; ++f) {
            const auto figure = static_cast<HistoryCharts::Figure>(f);
            QCOMPARE(panel.view(figure)->chart(), panel.charts()->chart(figure));
            // Every chart over steps zooms; the learning curve is per episode.
            QCOMPARE(qobject_cast<StepRangeChartView*>(panel.view(figure)) != nullptr,
                     figure != HistoryCharts::Figure::LearningCurve);
        }
        QVERIFY(panel.widget(0)->findChild<ActionValueToggleGrid*>());
    }

    void theStatePickersFollowTheEncodingAndChooseFig11sStates() {
        StateEncoder encoder(StateEncoding::Rank, 300, 1000);
        ChartsPanel panel([&encoder]() -> const StateEncoder& { return encoder; });
        const auto boxes = panel.findChildren<QComboBox*>("chosenStateBox");
        QCOMPARE(boxes.size(), 2);
        QCOMPARE(boxes[0]->count(), 6);
        QCOMPARE(boxes[0]->currentText(), QString("[2 3 1]"));
        QCOMPARE(boxes[1]->currentText(), QString("[2 1 3]"));
        QSignalSpy chosen(&panel, &ChartsPanel::chosenStatesChanged);
        boxes[1]->setCurrentIndex(0);
        QCOMPARE(chosen.count(), 1);
        QCOMPARE(panel.charts()->chosenStatesChart()->chosenStates(), (std::vector<int>{3, 0}));
        // Another encoding: the pickers list its states once the charts have its lines.
        encoder = StateEncoder(StateEncoding::Binned, 300, 1000);
        panel.charts()->update(HistorySeries(), encoder);
        QCOMPARE(boxes[0]->count(), kBinnedStateCount);
        QCOMPARE(boxes[1]->itemText(26),
                 QString::fromStdString(stateVectorText(encoder.label(26))));
        QCOMPARE(chosen.count(), 1);  // refilling chooses nothing
    }

    void aDraggedStepRangeReachesTheListeners() {
        const StateEncoder encoder(StateEncoding::Rank, 300, 1000);
        ChartsPanel panel([&encoder]() -> const StateEncoder& { return encoder; });
        QSignalSpy range(&panel, &ChartsPanel::stepRangeChosen);
        QSignalSpy whole(&panel, &ChartsPanel::wholeRunRequested);
        auto* view =
            qobject_cast<StepRangeChartView*>(panel.view(HistoryCharts::Figure::TauReward));
        QVERIFY(view);
        emit view->stepRangeChosen(100.0, 250.0);
        emit view->wholeRunRequested();
        QCOMPARE(range.count(), 1);
        QCOMPARE(range.at(0).at(0).toDouble(), 100.0);
        QCOMPARE(range.at(0).at(1).toDouble(), 250.0);
        QCOMPARE(whole.count(), 1);
    }
};

QTEST_MAIN(ChartsPanelTest)
#include "ChartsPanelTest.moc"
