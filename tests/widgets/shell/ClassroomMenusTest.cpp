// The window's classroom menus: the Scenarios menu loads each scenario's maze, parameters and
// rewards, and File > Export figures writes the paper's figures for the current run.
#include "core/config/Scenarios.h"
#include "tests/core/experiments/PaperReportParsing.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/charts/ChosenStatesChart.h"
#include "widgets/panels/ChartsPanel.h"
#include "widgets/panels/ParametersPanel.h"
#include "widgets/panels/RewardTablesPanel.h"
#include "widgets/panels/ScenarioPanel.h"
#include "widgets/session/ParameterEditing.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/ClassroomMenus.h"
#include "widgets/shell/MainWindow.h"

#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QTemporaryDir>
#include "tests/support/ResultChecks.h"

#include <QFileInfo>
#include <QtTest>

using namespace qnav;

class ClassroomMenusTest : public QObject {
    Q_OBJECT
  private slots:
    void exportFiguresStartsInAFolderThatExists() {
        QTemporaryDir dir;
        QCOMPARE(ClassroomMenus::exportStartFolder(dir.path()), dir.path());
        const QString gone = dir.filePath("removed-since");
        const QString start = ClassroomMenus::exportStartFolder(gone);
        QVERIFY2(start != gone && QFileInfo(start).isDir(), qPrintable(start));
        QVERIFY(QFileInfo(ClassroomMenus::exportStartFolder(QString())).isDir());
    }

    void theHooksPlaceTheMenusAndTheSessionTheyLoad() {
        // A bare window: the menus go where the hooks say, into the session they are given.
        QMainWindow window;
        auto* controller = new SimulationController(&window);
        auto* files = new SessionFiles(controller, &window);
        ParametersPanel parameters;
        RewardTablesPanel rewards;
        auto* editing = new ParameterEditing(controller, &parameters, &rewards, &window);
        ChosenStatesChart chosen;
        chosen.setChosenStates({*rankStateFromLabel("312")});
        QMenu* file = window.menuBar()->addMenu("&File");
        file->addAction("Export A");
        QAction* separator = file->addSeparator();
        file->addAction("&Quit");
        QMenu* help = window.menuBar()->addMenu("&Help");
        ClassroomMenus menus({.window = &window,
                              .menuBefore = help->menuAction(),
                              .fileMenu = file,
                              .exportBefore = separator,
                              .controller = controller,
                              .files = files,
                              .parameters = editing,
                              .chosenStates = &chosen});
        QStringList top;
        for (QAction* action : window.menuBar()->actions())
            top << action->text();
        QCOMPARE(top, (QStringList{"&File", "&Scenarios", "&Help"}));
        QCOMPARE(file->actions().at(1)->objectName(), QString("exportPaperFigures"));
        QCOMPARE(file->actions().at(2), separator);

        const Scenario& scenario = scenarios().back();
        QString error;
        QVERIFY2(menus.loadScenario(scenario, &error), qPrintable(error));
        SimulationParams expected;
        QCOMPARE(testing::apply(expected, applyScenario(expected, scenario)), std::string());
        QCOMPARE(controller->params(), expected);
        QCOMPARE(parameters.params(), expected);
        QCOMPARE(rewards.model(RewardTableModel::Kind::SubHealth)->tables(), expected.rewards);
        QCOMPARE(QFileInfo(controller->mazePath()).fileName(),
                 QString::fromStdString(scenario.mazeFile));
        // The export draws Fig. 11 for the chosen chart's states.
        controller->runSteps(40);
        QTemporaryDir dir;
        QVERIFY2(menus.exportPaperFigures(dir.path(), &error), qPrintable(error));
        QVERIFY(testing::readText(dir.filePath("fig11_q_states.csv"))
                    .rfind("step,episode,Q_312_L,Q_312_R,Q_312_F\n", 0) == 0);
    }

    void scenarioMenuLoadsMazeParametersAndRewards() {
        MainWindow window;
        // Each scenario replaces a run of 5 steps: the question before that is UnsavedRunTest's.
        window.files()->setAsksBeforeDiscardingRun(false);
        QMenu* menu = nullptr;
        for (QAction* action : window.menuBar()->actions())
            if (action->menu() && action->menu()->title() == "&Scenarios")
                menu = action->menu();
        QVERIFY(menu);
        QCOMPARE(menu->actions().size(), static_cast<qsizetype>(scenarios().size()));
        for (const Scenario& scenario : scenarios()) {
            QAction* action =
                window.findChild<QAction*>(QString::fromStdString("scenario-" + scenario.name));
            QVERIFY2(action, scenario.name.c_str());
            window.controller()->runSteps(5);
            action->trigger();
            SimulationParams expected;
            QCOMPARE(testing::apply(expected, applyScenario(expected, scenario)), std::string());
            QCOMPARE(window.controller()->params(), expected);
            QCOMPARE(window.controller()->simulation().params(), expected);  // learning was reset
            QCOMPARE(window.controller()->simulation().history().size(), std::size_t(0));
            QCOMPARE(QFileInfo(window.controller()->mazePath()).fileName(),
                     QString::fromStdString(scenario.mazeFile));
            // Its text stays beside the run, and its chart is in front.
            auto* dock = window.findChild<QDockWidget*>("scenarioDock");
            QVERIFY(dock && !dock->isHidden());
            QVERIFY(window.scenarioPanel()->hasScenario());
            QCOMPARE(window.findChild<QLabel*>("scenarioDescription")->text(),
                     QString::fromStdString(scenario.description));
            QCOMPARE(window.chartsPanel()->currentFigure(),
                     ScenarioPanel::figureOf(scenario.watchedChart));
            QVERIFY(window.findChildren<QMessageBox*>().isEmpty());  // nothing over the maze
        }
        // Opening another maze by hand: the scenario no longer applies.
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        QVERIFY(!window.scenarioPanel()->hasScenario());
        QString error;
        QVERIFY(window.classroomMenus()->loadScenario(scenarios().back(), &error));
        // The last one taught the wrong habit: F in sub-health now pays 5.
        QCOMPARE(window.controller()->params().rewards.subHealth[0][2], 5.0);
    }

    void exportFiguresWritesTheCurrentRun() {
        MainWindow window;
        QVERIFY(window.findChild<QAction*>("exportPaperFigures"));
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/field-test.json", nullptr,
                                         OnFailure::Quiet));
        QTemporaryDir dir;
        QString error;
        QVERIFY(!window.classroomMenus()->exportPaperFigures(dir.path(), &error));
        QVERIFY(error.contains("run some steps first"));
        window.controller()->runSteps(160);
        QVERIFY2(window.classroomMenus()->exportPaperFigures(dir.path(), &error),
                 qPrintable(error));
        const std::string report = testing::readText(dir.filePath("report.md"));
        QVERIFY(report.find("`field-test.json`") != std::string::npos);
        QVERIFY(report.find("QNav's File > Export figures") != std::string::npos);
        QCOMPARE(qnav::testing::keyNumbers(report).at(report_keys::kSteps),
                 std::to_string(window.controller()->simulation().history().size()));
        for (const char* name : {"fig8_trajectory.png", "fig9_actions.svg", "fig10_q_history.csv",
                                 "fig11_q_states.png"})
            QVERIFY2(QFileInfo::exists(dir.filePath(name)), name);
    }
};

QTEST_MAIN(ClassroomMenusTest)
#include "ClassroomMenusTest.moc"
