#pragma once
// The classroom additions to QNav's window: a Scenarios menu (core/config/Scenarios.h, the same
// list as `qnav-cli scenarios`) that loads a scenario's maze and parameters and keeps what to
// watch for beside the run (ScenarioPanel, which shows the chart it points at), and File > Export
// figures..., which writes the paper's Figs. 8 to 11 and report.md for the current run with the
// same code as `qnav-cli reproduce`.

#include <QObject>
#include <QString>

class QAction;
class QMainWindow;
class QMenu;

namespace qnav {

class ChosenStatesChart;
class ParameterEditing;
class ScenarioPanel;
class SessionFiles;
class SimulationController;
struct Scenario;

class ClassroomMenus : public QObject {
    Q_OBJECT
  public:
    /// What the window lends the menus: where they go and the session they load scenarios into.
    /// The window owns all of it and outlives the menus.
    struct Hooks {
        /// The menu bar, dialogs and status messages; owns the menus.
        QMainWindow* window = nullptr;
        /// The Scenarios menu goes before this top-level menu's action (Help stays last); null:
        /// at the end.
        QAction* menuBefore = nullptr;
        /// File > Export figures goes into this menu, before `exportBefore` (the separator after
        /// the other exports; null: at the end).
        QMenu* fileMenu = nullptr;
        QAction* exportBefore = nullptr;
        /// The session a scenario loads into and whose run the figures show.
        SimulationController* controller = nullptr;
        /// Asks before a scenario's maze replaces the current one (unsaved edits).
        SessionFiles* files = nullptr;
        /// Shows a loaded scenario's parameters and reward tables in the panels.
        ParameterEditing* parameters = nullptr;
        /// Keeps the loaded scenario's text and figures beside the run (in a dock).
        ScenarioPanel* scenarioPanel = nullptr;
        /// Fig. 11 as the window shows it: its states go into the exported figures.
        ChosenStatesChart* chosenStates = nullptr;
    };

    /// Adds both menus (called once, by the window).
    explicit ClassroomMenus(const Hooks& hooks);

    /// Loads the scenario into the window: its maze, its parameters and reward tables, learning
    /// reset; the scenario panel shows it. Returns false and sets `error` when the maze cannot be
    /// found or loaded.
    bool loadScenario(const Scenario& scenario, QString* error);

    /// Writes the four figures, their CSV files and report.md for the window's current run into
    /// `dir`. Returns false and sets `error` on failure (also when nothing has run yet).
    bool exportPaperFigures(const QString& dir, QString* error);

    /// Where File > Export figures starts: `remembered` (the last folder used) if it still
    /// exists, else the user's documents folder or home; never a folder that does not exist.
    static QString exportStartFolder(const QString& remembered);

  private:
    /// The user chose `scenario` from the menu: ask, load, and bring its panel to the front.
    void chooseScenario(const Scenario& scenario);
    /// File > Export figures: a directory, then exportPaperFigures.
    void chooseDirectoryAndExport();

    Hooks hooks_;
};

}  // namespace qnav
