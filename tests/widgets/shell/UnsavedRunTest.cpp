// A learned run is never thrown away without asking: quitting, File > Open maze and Open
// experiment, a scenario from the Scenarios menu and a click on a sweep cell ask Save / Discard /
// Cancel, as unsaved maze edits do. Save saves the experiment first (a cancelled save keeps the
// run); Cancel keeps everything; nothing asks when the run is saved or nothing was learned, nor on
// the programmatic paths.
#include "core/formats/ExperimentFile.h"
#include "tests/widgets/support/DialogAnswers.h"
#include "tests/widgets/support/SweepForm.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/figures/SweepHeatMapView.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/ExperimentsMenu.h"
#include "widgets/shell/MainWindow.h"
#include "widgets/shell/ParameterSweepDialog.h"

#include <QMessageBox>
#include <QTemporaryDir>
#include <QtTest>

using namespace qnav;
using testing::DialogAnswers;

namespace {

QString spiralPath() {
    return QString(QNAV_MAZE_DIR) + "/spiral.json";
}

/// A window on the spiral with a run of `steps` decisions.
void learn(MainWindow& window, int steps) {
    QVERIFY(window.files()->openMaze(spiralPath(), nullptr, OnFailure::Quiet));
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.controller()->runSteps(steps);
}

std::size_t stepsOf(const MainWindow& window) {
    return window.controller()->simulation().history().size();
}

}  // namespace

class UnsavedRunTest : public QObject {
    Q_OBJECT
  private slots:
    void quittingAsksAndCancelKeepsTheWindowOpen() {
        MainWindow window;
        learn(window, 60);
        QVERIFY(window.files()->runUnsaved());
        {
            DialogAnswers answers{QMessageBox::Cancel};
            QVERIFY(!window.close());
            QVERIFY(answers.allAnswered());
            QVERIFY2(answers.questions.value(0).contains("60 step"),
                     qPrintable(answers.questions.value(0)));
        }
        QVERIFY(window.isVisible());
        QVERIFY(!window.closedWithNothingUnsaved());  // the autosave stays
        QCOMPARE(stepsOf(window), std::size_t(60));
        // File > Quit asks the same; Discard closes.
        DialogAnswers answers{QMessageBox::Discard};
        testing::actionNamed(&window, "Quit")->trigger();
        QVERIFY(answers.allAnswered());
        QVERIFY(!window.isVisible());
        QVERIFY(window.closedWithNothingUnsaved());  // the user's Discard: the autosave may go
    }

    void saveFromTheQuestionSavesBeforeClosingAndACancelledSaveKeepsTheRun() {
        QTemporaryDir dir;
        const QString file = dir.filePath("before-quitting.json");
        MainWindow window;
        learn(window, 45);
        {
            DialogAnswers answers{QMessageBox::Save, QString()};  // the save dialog cancelled
            QVERIFY(!window.close());
            QVERIFY(answers.allAnswered());
        }
        QVERIFY(window.isVisible());
        QVERIFY(!QFileInfo::exists(file));
        DialogAnswers answers{QMessageBox::Save, file};
        QVERIFY(window.close());
        QVERIFY(answers.allAnswered());
        QVERIFY(window.closedWithNothingUnsaved());
        const auto saved = loadExperimentFile(file.toStdString());
        QVERIFY(saved.ok() && saved->run);
        QCOMPARE(saved->run->steps, std::size_t(45));
    }

    void nothingAsksWhenTheRunIsSavedOrNothingWasLearned() {
        QTemporaryDir dir;
        MainWindow fresh;
        learn(fresh, 0);
        QVERIFY(!fresh.files()->runUnsaved());
        QVERIFY(fresh.close());  // no question (the watchdog fails a test on an unexpected one)
        QVERIFY(fresh.closedWithNothingUnsaved());

        MainWindow window;
        learn(window, 30);
        QString error;
        QVERIFY2(window.files()->saveExperiment(dir.filePath("run.json"), &error, OnFailure::Quiet),
                 qPrintable(error));
        QVERIFY(!window.files()->runUnsaved());
        // The programmatic open replaces the run without a word; after it the run is the file's.
        window.controller()->runSteps(5);
        QVERIFY(window.files()->runUnsaved());
        QVERIFY(window.files()->openExperiment(dir.filePath("run.json"), &error, OnFailure::Quiet));
        QCOMPARE(stepsOf(window), std::size_t(30));
        QVERIFY(!window.files()->runUnsaved());
        // An edited parameter after the save is a change to keep.
        SimulationParams params = window.controller()->params();
        params.eta = 0.25;
        window.controller()->setParams(params);
        QVERIFY(window.files()->runUnsaved());
        QVERIFY(window.files()->saveExperiment(dir.filePath("run.json"), &error, OnFailure::Quiet));
        QVERIFY(window.close());
    }

    void openMazeAndOpenExperimentAskFirst() {
        QTemporaryDir dir;
        const QString experiment = dir.filePath("other.json");
        {
            MainWindow other;
            learn(other, 12);
            QString error;
            QVERIFY(other.files()->saveExperiment(experiment, &error, OnFailure::Quiet));
        }
        MainWindow window;
        learn(window, 80);
        QAction* openMaze = testing::actionNamed(&window, "Open maze\u2026");
        QAction* openExperiment = testing::actionNamed(&window, "Open experiment\u2026");
        QVERIFY(openMaze && openExperiment);
        {
            DialogAnswers answers{spiralPath(), QMessageBox::Cancel};
            openMaze->trigger();
            QVERIFY(answers.allAnswered());
            QCOMPARE(answers.questions.size(), 1);
        }
        QCOMPARE(stepsOf(window), std::size_t(80));  // kept
        {
            DialogAnswers answers{experiment, QMessageBox::Cancel};
            openExperiment->trigger();
            QVERIFY(answers.allAnswered());
        }
        QCOMPARE(stepsOf(window), std::size_t(80));
        {
            DialogAnswers answers{experiment, QMessageBox::Discard};
            openExperiment->trigger();
            QVERIFY(answers.allAnswered());
        }
        QCOMPARE(stepsOf(window), std::size_t(12));  // the file's run
        // The file's run is saved: opening a maze over it asks nothing.
        DialogAnswers answers{spiralPath()};
        openMaze->trigger();
        QVERIFY(answers.allAnswered());
        QCOMPARE(stepsOf(window), std::size_t(0));
    }

    void aScenarioFromTheMenuAsksFirst() {
        MainWindow window;
        learn(window, 50);
        QAction* scenario = window.findChild<QAction*>("scenario-forward-only");
        if (!scenario)  // whichever scenario comes first
            for (QAction* action : window.findChildren<QAction*>())
                if (action->objectName().startsWith("scenario-"))
                    scenario = action;
        QVERIFY(scenario);
        const SimulationParams before = window.controller()->params();
        {
            DialogAnswers answers{QMessageBox::Cancel};
            scenario->trigger();
            QVERIFY(answers.allAnswered());
        }
        QCOMPARE(stepsOf(window), std::size_t(50));
        QVERIFY(window.controller()->params() == before);
        DialogAnswers answers{QMessageBox::Discard};
        scenario->trigger();
        QVERIFY(answers.allAnswered());
        QCOMPARE(stepsOf(window), std::size_t(0));
    }

    void aSweepCellClickAsksFirst() {
        MainWindow window;
        const SimulationParams quick = testing::shortRuns(60);
        window.controller()->setParams(quick);
        learn(window, 40);
        ParameterSweepDialog* dialog = window.experimentsMenu()->openSweepDialog();
        testing::fillOneAxis(*dialog, "eta", "0.3,0.7", "1..2");
        QVERIFY(testing::sweepToTheEnd(*dialog));
        dialog->heatMapView()->resize(600, 400);
        const auto centre = dialog->heatMapView()->centreOf(1);
        QVERIFY(centre.has_value());
        QSignalSpy chosen(dialog, &ParameterSweepDialog::cellChosen);
        {
            DialogAnswers answers{QMessageBox::Cancel};
            QTest::mouseClick(dialog->heatMapView(), Qt::LeftButton, {}, centre->toPoint());
            QVERIFY(answers.allAnswered());
        }
        QCOMPARE(chosen.count(), 1);
        const SimulationParams before = window.controller()->params();
        QCOMPARE(before, quick);  // kept: the run's own
        QCOMPARE(stepsOf(window), std::size_t(40));
        DialogAnswers answers{QMessageBox::Discard};
        QTest::mouseClick(dialog->heatMapView(), Qt::LeftButton, {}, centre->toPoint());
        QVERIFY(answers.allAnswered());
        const SimulationParams& cell = window.controller()->params();
        QVERIFY(cell.eta == 0.3 || cell.eta == 0.7);  // the cell loaded
        QVERIFY(!(cell == quick));
        QCOMPARE(stepsOf(window), std::size_t(0));
    }

    void anImportedQTableIsAChangeToKeep() {
        QTemporaryDir dir;
        MainWindow window;
        learn(window, 20);
        QString error;
        QVERIFY(window.files()->exportQTable(dir.filePath("q.csv"), &error, OnFailure::Quiet));
        QVERIFY(window.files()->openMaze(spiralPath(), &error, OnFailure::Quiet));
        QVERIFY(!window.files()->runUnsaved());
        QVERIFY(window.files()->importQTable(dir.filePath("q.csv"), &error, OnFailure::Quiet));
        QVERIFY(window.files()->runUnsaved());  // learned values, in no experiment file
        // A scripted window (--screenshot) asks nothing, whatever is unsaved.
        window.files()->setAsksBeforeDiscardingRun(false);
        QVERIFY(window.close());
    }
};

QTEST_MAIN(UnsavedRunTest)
#include "UnsavedRunTest.moc"
