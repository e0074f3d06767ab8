// Every learner in the window: the values dock names what it shows (states or linear Q's
// features) and marks the state the robot is in, "This step" writes the learner's own update
// with its numbers (the traces a step moved, the features and the step they took), the charts
// name their rows, and a replayed step shows that moment's values and text.
#include "core/config/ParamRegistry.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/charts/AllActionValuesChart.h"
#include "widgets/charts/HistoryCharts.h"
#include "widgets/panels/ActionValueTableModel.h"
#include "widgets/panels/ChartsPanel.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/session/RunTimeline.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/ClassroomMenus.h"
#include "widgets/shell/MainWindow.h"

#include <QChart>
#include <QDockWidget>
#include <QTableView>
#include <QTextBrowser>
#include <QtTest>

using namespace qnav;

namespace {

void openWithLearner(MainWindow& window, const std::string& learner, const std::string& encoding) {
    QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                     OnFailure::Quiet));
    SimulationParams p = window.controller()->params();
    p = *setParameter(p, "learner", learner);
    p = *setParameter(p, "encoding", encoding);
    window.controller()->setParams(p);
    window.controller()->resetLearning();
}

QString decisionText(const MainWindow& window) {
    return window.findChild<QTextBrowser*>("decisionText")->toPlainText();
}

/// Steps until a learned step changed more than one value (a trace learner's or linear Q's).
void stepToAManyValueUpdate(MainWindow& window) {
    for (int i = 0; i < 400; ++i) {
        window.controller()->stepOnce();
        if (window.controller()->lastDecision().changes.size() > 1)
            return;
    }
    QFAIL("no step changed more than one value");
}

}  // namespace

class LearnerViewsTest : public QObject {
    Q_OBJECT
  private slots:
    void theTraceLearnersWriteTheTracesTheirStepMoved_data() {
        QTest::addColumn<QString>("learner");
        QTest::addColumn<QString>("encoding");
        QTest::newRow("q_lambda rank") << "q_lambda"
                                       << "rank";
        QTest::newRow("sarsa_lambda binned") << "sarsa_lambda"
                                             << "binned";
    }
    void theTraceLearnersWriteTheTracesTheirStepMoved() {
        QFETCH(QString, learner);
        QFETCH(QString, encoding);
        MainWindow window;
        window.resize(1200, 800);
        openWithLearner(window, learner.toStdString(), encoding.toStdString());
        window.show();
        stepToAManyValueUpdate(window);
        QCOMPARE(window.findChild<QDockWidget*>("qTableDock")->windowTitle(), QString("Q-table"));
        const QString text = decisionText(window);
        QVERIFY2(text.contains(QString::fromUtf8("\u03B4 = r")), qPrintable(text));
        QVERIFY2(text.contains("(e = 1.000)"), qPrintable(text));
        QVERIFY2(text.contains(QString::fromUtf8("\u03B7 \u00D7 \u03B4 \u00D7 e")),
                 qPrintable(text));
        // Every value the step moved is listed with its trace (up to six, then a count).
        // The step's own value (trace 1) comes first.
        const auto& changes = window.controller()->lastDecision().changes;
        const auto own =
            std::max_element(changes.begin(), changes.end(),
                             [](const auto& x, const auto& y) { return x.weight < y.weight; });
        const QString first = QString::fromUtf8("%1 \u2192 %2 (e = 1.000)")
                                  .arg(QLocale().toString(own->before, 'f', 2),
                                       QLocale().toString(own->after, 'f', 2));
        QVERIFY2(text.contains(first), qPrintable(text));
        // A replayed step shows its own update, not the live one's.
        const int live = static_cast<int>(window.controller()->simulation().history().size());
        window.timeline()->showStep(live - 2);
        QVERIFY(window.timeline()->replaying());
        QVERIFY(decisionText(window).contains(QString("Step %1").arg(live - 1)));
    }

    void linearQShowsItsWeightsFeaturesAndStep() {
        MainWindow window;
        window.resize(1200, 800);
        openWithLearner(window, "linear_q", "binned");  // 60 states, 25 features: never confused
        window.show();
        stepToAManyValueUpdate(window);
        QCOMPARE(window.findChild<QDockWidget*>("qTableDock")->windowTitle(),
                 QString("Weights (linear Q)"));
        auto* view = window.findChild<QTableView*>("qTableView");
        const auto* model = view->model();
        QCOMPARE(model->rowCount(),
                 window.controller()->simulation().agent().linearFeatures().count());
        QCOMPARE(model->headerData(0, Qt::Vertical).toString(), QString("left near 0 mm"));
        QCOMPARE(model->headerData(0, Qt::Horizontal).toString(), QString("w L"));
        QVERIFY(model->data(model->index(0, ActionValueTableModel::PLeft)).toString().isEmpty());
        QVERIFY(model->data(model->index(0, 0), Qt::ToolTipRole)
                    .toString()
                    .startsWith("w(left near 0 mm, L)"));
        const QString text = decisionText(window);
        QVERIFY2(text.contains(QString::fromUtf8("|\u03C6|\u00B2")), qPrintable(text));
        QVERIFY2(text.contains("w(bias, "), qPrintable(text));
        QVERIFY2(text.contains(QString::fromUtf8("(\u03C6 = 1.000)")), qPrintable(text));
        // The charts name features, not states.
        window.prepareForScreenshot();
        auto* chart = window.chartsPanel()->charts()->allActionValuesChart();
        QVERIFY(chart->chart()->title().startsWith("Linear Q's weights"));
        QCOMPARE(chart->stateCount(),
                 window.controller()->simulation().agent().linearFeatures().count());
        // Back to a table: the dock says so again.
        SimulationParams p = window.controller()->params();
        p = *setParameter(p, "learner", "q_learning");
        window.controller()->setParams(p);
        window.controller()->resetLearning();
        QCOMPARE(window.findChild<QDockWidget*>("qTableDock")->windowTitle(), QString("Q-table"));
        QCOMPARE(model->rowCount(), kBinnedStateCount);
    }

    void dqnShowsTheNetworksValuesAndItsTrainingStep() {
        MainWindow window;
        window.resize(1200, 800);
        openWithLearner(window, "dqn", "rank");
        window.show();
        window.controller()->runSteps(60);  // past the first minibatch (32 transitions)
        QCOMPARE(window.findChild<QDockWidget*>("qTableDock")->windowTitle(),
                 QString("Network Q (DQN)"));
        const auto* model = window.findChild<QTableView*>("qTableView")->model();
        QCOMPARE(model->rowCount(), 1);
        QCOMPARE(model->headerData(0, Qt::Vertical).toString(), QString::fromUtf8("\u25B6 o"));
        const auto& sim = window.controller()->simulation();
        const auto q =
            sim.agent().actionValues(sim.currentState(), sim.environment().observation().distances);
        QCOMPARE(model->data(model->index(0, 0), Qt::ToolTipRole)
                     .toString()
                     .section(" = ", 1, 1)
                     .section(" ", 0, 0),
                 QLocale().toString(q[0], 'g', 10));
        const QString text = decisionText(window);
        QVERIFY2(text.contains("minibatch of 32 transitions"), qPrintable(text));
        QVERIFY2(text.contains("mean Huber loss"), qPrintable(text));
        window.prepareForScreenshot();
        QVERIFY(window.chartsPanel()->charts()->allActionValuesChart()->chart()->title().startsWith(
            "No table of Q-values"));
        // The Q-table menu items refuse, saying why, and change nothing.
        QTemporaryDir dir;
        QString error;
        QVERIFY(!window.files()->exportQTable(dir.filePath("q.csv"), &error, OnFailure::Quiet));
        QVERIFY2(error.contains("neural network"), qPrintable(error));
        QVERIFY(!window.files()->importQTable(dir.filePath("q.csv"), &error, OnFailure::Quiet));
        // The paper's figures follow a Q-table: refused with a reason, nothing written.
        QVERIFY(!window.classroomMenus()->exportPaperFigures(dir.filePath("figures"), &error));
        QVERIFY2(error.contains("dqn"), qPrintable(error));
        QVERIFY(!QFile::exists(dir.filePath("figures/fig10_q_history.csv")));
    }

    // View > Map of places: the states the robot tells apart, each state's row wearing its
    // colour, then the greedy action's field; off again hides it.
    void theMapOfPlacesShowsStatesThenTheGreedyField() {
        MainWindow window;
        window.resize(1200, 800);
        openWithLearner(window, "q_learning", "rank");
        window.show();
        window.controller()->runSteps(100);
        auto* scene = window.findChild<MazeScene*>();
        QVERIFY(scene);
        QVERIFY(!scene->placeMap()->isVisible());
        window.findChild<QAction*>("placeMapStates")->trigger();
        QVERIFY(scene->placeMap()->isVisible());
        QVERIFY(scene->placeMap()->map().places.size() > 500);
        QCOMPARE(scene->placeMap()->colouring(), PlaceMapItem::Colouring::States);
        const auto* model = window.findChild<QTableView*>("qTableView")->model();
        QVERIFY(model->headerData(2, Qt::Vertical, Qt::DecorationRole).canConvert<QPixmap>());
        // At the robot's heading by default; a fixed heading on request.
        const double robotHeading = window.controller()->displayPose().headingRad;
        QCOMPARE(scene->placeMap()->map().headingRad, robotHeading);
        window.findChild<QAction*>("placeMapEast")->trigger();
        QCOMPARE(scene->placeMap()->map().headingRad, 0.0);
        window.findChild<QAction*>("placeMapValues")->trigger();
        QCOMPARE(scene->placeMap()->colouring(), PlaceMapItem::Colouring::Values);
        const auto& place = scene->placeMap()->map().places.front();
        const QRow row = window.controller()->simulation().qTable().row(place.state);
        QCOMPARE(place.greedyAction, firstGreedyActionIndex(row));
        window.findChild<QAction*>("placeMapOff")->trigger();
        QVERIFY(!scene->placeMap()->isVisible());
        QVERIFY(!model->headerData(2, Qt::Vertical, Qt::DecorationRole).isValid());
    }

    // A DQN session saved and opened again goes on exactly: the checkpoints keep the network,
    // Adam's moments and the replay ring; the run after the reopening is the run that went on.
    void aDqnSessionSavedAndOpenedGoesOnExactly() {
        QTemporaryDir dir;
        const QString file = dir.filePath("dqn.qnav.json");
        QString error;
        MainWindow straight;
        openWithLearner(straight, "dqn", "rank");
        straight.controller()->runSteps(5000);  // past a checkpoint mid-run
        QVERIFY2(straight.files()->saveExperiment(file, &error, OnFailure::Quiet),
                 qPrintable(error));
        MainWindow opened;
        QVERIFY2(opened.files()->openExperiment(file, &error, OnFailure::Quiet), qPrintable(error));
        const Simulation& a = straight.controller()->simulation();
        const Simulation& b = opened.controller()->simulation();
        QCOMPARE(b.history().size(), a.history().size());
        QCOMPARE(b.agent().learnedState(), a.agent().learnedState());
        straight.controller()->runSteps(300);
        opened.controller()->runSteps(300);
        QCOMPARE(b.history().steps()[b.history().size() - 1].update,
                 a.history().steps()[a.history().size() - 1].update);
        QCOMPARE(b.agent().learnedState(), a.agent().learnedState());
    }

    void linearQRefusesAQTableImportAndKeepsItsWeights() {
        QTemporaryDir dir;
        MainWindow window;
        openWithLearner(window, "linear_q", "rank");
        window.controller()->runSteps(50);
        const auto before = window.controller()->simulation().qTable().values();
        const QString table = dir.filePath("table.csv");
        QFile file(table);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(
            "state,L,R,F\n123,1,2,3\n132,1,2,3\n213,1,2,3\n231,1,2,3\n312,1,2,3\n321,1,2,3\n");
        file.close();
        QString error;
        QVERIFY(!window.files()->importQTable(table, &error, OnFailure::Quiet));
        QVERIFY2(error.contains("linear_q"), qPrintable(error));
        QCOMPARE(window.controller()->simulation().qTable().values(), before);
        // Its export is the weights, a row per feature.
        const QString out = dir.filePath("weights.csv");
        QVERIFY(window.files()->exportQTable(out, nullptr, OnFailure::Quiet));
        QFile written(out);
        QVERIFY(written.open(QIODevice::ReadOnly));
        QVERIFY(written.readLine().startsWith("feature,L,R,F"));
    }
};

QTEST_MAIN(LearnerViewsTest)
#include "LearnerViewsTest.moc"
