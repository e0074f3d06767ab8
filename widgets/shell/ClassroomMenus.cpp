#include "widgets/shell/ClassroomMenus.h"

#include "core/config/BundledMazes.h"
#include "core/config/Scenarios.h"
#include "widgets/charts/ChosenStatesChart.h"
#include "widgets/figures/ReproduceFigures.h"
#include "widgets/panels/CoreText.h"
#include "widgets/panels/ScenarioPanel.h"
#include "widgets/session/FailureReport.h"
#include "widgets/session/ParameterEditing.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/session/SimulationController.h"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStatusBar>

namespace qnav {

ClassroomMenus::ClassroomMenus(const Hooks& hooks) : QObject(hooks.window), hooks_(hooks) {
    QMainWindow* window = hooks_.window;
    auto* scenarios = new QMenu(QObject::tr("&Scenarios"), window);
    scenarios->setToolTipsVisible(true);
    for (const Scenario& scenario : qnav::scenarios()) {
        QAction* action = scenarios->addAction(coreText("Scenarios", scenario.title));
        action->setObjectName(QStringLiteral("scenario-") + QString::fromStdString(scenario.name));
        action->setToolTip(coreText("Scenarios", scenario.description));
        action->setStatusTip(QString::fromStdString(scenario.name));
        QObject::connect(action, &QAction::triggered, window,
                         [this, &scenario] { chooseScenario(scenario); });
    }
    window->menuBar()->insertMenu(hooks_.menuBefore, scenarios);

    if (QMenu* file = hooks_.fileMenu) {
        auto* exportFigures =
            new QAction(QObject::tr("Export fi&gures (Figs. 8 to 11 and report)\u2026"), window);
        exportFigures->setObjectName("exportPaperFigures");
        exportFigures->setToolTip(
            QObject::tr("The same files as qnav-cli reproduce, for the current run"));
        QObject::connect(exportFigures, &QAction::triggered, window,
                         [this] { chooseDirectoryAndExport(); });
        file->insertAction(hooks_.exportBefore, exportFigures);
    }
}

void ClassroomMenus::chooseScenario(const Scenario& scenario) {
    if (!hooks_.files->confirmReplaceMaze())  // the scenario's maze replaces the current one
        return;
    QString error;
    if (!loadScenario(scenario, &error)) {
        showFailure(hooks_.window, QObject::tr("Cannot load the scenario"), error);
        return;
    }
    hooks_.window->statusBar()->showMessage(
        QObject::tr("Scenario: %1").arg(coreText("Scenarios", scenario.title)), 10000);
    // Kept beside the run rather than in a message box over the maze: the class reads it while
    // the robot learns.
    for (QWidget* w = hooks_.scenarioPanel; w; w = w->parentWidget())
        if (auto* dock = qobject_cast<QDockWidget*>(w)) {
            dock->show();
            dock->raise();
            break;
        }
}

QString ClassroomMenus::exportStartFolder(const QString& remembered) {
    // A folder that exists: the dialog cannot choose one that does not (its button stays grey).
    // The last one used if it is still there, else the user's documents (or home).
    if (!remembered.isEmpty() && QFileInfo(remembered).isDir())
        return remembered;
    return SessionFiles::saveFolder();
}

void ClassroomMenus::chooseDirectoryAndExport() {
    QSettings settings;
    const QString start =
        exportStartFolder(settings.value(settings_keys::kExportFiguresDir).toString());
    const QString dir = QFileDialog::getExistingDirectory(
        hooks_.window, QObject::tr("Export the paper's figures into"), start);
    if (dir.isEmpty())
        return;
    settings.setValue(settings_keys::kExportFiguresDir, dir);
    QString error;
    if (!exportPaperFigures(dir, &error)) {
        showFailure(hooks_.window, QObject::tr("Cannot export the figures"), error);
        return;
    }
    hooks_.window->statusBar()->showMessage(
        QObject::tr("Wrote Figs. 8 to 11 (.png, .svg, .csv) and report.md into %1").arg(dir), 8000);
}

bool ClassroomMenus::loadScenario(const Scenario& scenario, QString* error) {
    const QString maze =
        QString::fromStdString(findBundledMaze(scenario.mazeFile).value_or("").string());
    if (maze.isEmpty()) {
        if (error)
            *error = QObject::tr("The bundled maze %1 is not installed.")
                         .arg(QString::fromStdString(scenario.mazeFile));
        return false;
    }
    // A scenario starts from the defaults, like `--preset NAME`.
    const auto applied = applyScenario(SimulationParams{}, scenario);
    if (!applied.ok()) {
        if (error)
            *error = QString::fromStdString(applied.errorText());
        return false;
    }
    const SimulationParams& params = *applied;
    SimulationController* controller = hooks_.controller;
    const SimulationParams previous = controller->params();
    controller->setParams(params);
    if (!hooks_.files->openMaze(maze, error, OnFailure::Quiet)) {
        controller->setParams(previous);
        return false;
    }
    controller->resetLearning();  // the new maze and every parameter from the first step
    hooks_.parameters->showParams(params);
    if (hooks_.scenarioPanel)
        hooks_.scenarioPanel->setScenario(scenario);
    return true;
}

bool ClassroomMenus::exportPaperFigures(const QString& dir, QString* error) {
    const Simulation& simulation = hooks_.controller->simulation();
    if (simulation.history().size() == 0) {
        if (error)
            *error = QObject::tr("Nothing has run yet: run some steps first (Space or N).");
        return false;
    }
    PaperFigureOptions options;
    options.report.mazeFile = QFileInfo(hooks_.controller->mazePath()).fileName().toStdString();
    options.report.madeBy = "QNav's File > Export figures";
    options.chosenStates = hooks_.chosenStates->chosenStates();  // Fig. 11 as the window shows it
    return writePaperFigures(simulation, dir, options, error);
}

}  // namespace qnav
