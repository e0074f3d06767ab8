#pragma once
// The QNav window. It only assembles: the maze view with its timeline in the middle, docks for
// the parameters (ParametersPanel), the Q-table (ActionValueTableModel), the reward tables
// (RewardTablesPanel), "This step", the charts (ChartsPanel), the loaded scenario
// (ScenarioPanel), the menus and the tool bar, the
// maze editor (MazeEditor), the classroom menus (ClassroomMenus) and the Experiments menu
// (ExperimentsMenu), each given what it needs.
// The behaviour lives in those classes and in SimulationController (running), RunTimeline (live
// or a replayed step), RunPresenter (the views at that moment), ParameterEditing (edits to the
// run), SessionFiles (files) and PresentationMode.

#include <QElapsedTimer>
#include <QMainWindow>

#include <vector>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QPushButton;
class QSlider;
class QTextBrowser;
class QToolBar;

namespace qnav {

class ActionValueTableModel;
class ChartsPanel;
class ClassroomMenus;
class ExperimentsMenu;
class RunPresenter;
class RunTimeline;
class MazeEditor;
class MazeScene;
class MazeView;
class ParameterEditing;
class PresentationMode;
class ScenarioPanel;
class SessionFiles;
class SimulationController;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // The parts, all owned by the window (Qt parent).
    SimulationController* controller() const { return controller_; }
    SessionFiles* files() const { return files_; }
    RunPresenter* presenter() const { return presenter_; }
    RunTimeline* timeline() const { return timeline_; }
    ParameterEditing* parameterEditing() const { return parameterEditing_; }
    ChartsPanel* chartsPanel() const { return chartsPanel_; }
    MazeView* mazeView() const { return view_; }
    MazeScene* mazeScene() const { return scene_; }
    ActionValueTableModel* actionValueModel() const { return actionValueModel_; }
    MazeEditor* mazeEditor() const { return editor_; }
    ClassroomMenus* classroomMenus() const { return classroomMenus_; }
    ExperimentsMenu* experimentsMenu() const { return experimentsMenu_; }
    PresentationMode* presentationMode() const { return presentation_; }
    ScenarioPanel* scenarioPanel() const { return scenarioPanel_; }

    /// Lays the docks out for a screen of `available` size (tabs where they would not fit whole);
    /// done at start-up for the window's screen (public for the geometry tests).
    void arrangeDocksFor(const QSize& available);
    /// Puts every run-mode dock in view and refreshes all panels, for --screenshot.
    void prepareForScreenshot();
    /// Help > Keyboard shortcuts: every action's keys, read from the actions.
    QString shortcutsHtml() const;
    /// Help > About: the version, what QNav is and the paper it reimplements.
    QString aboutHtml() const;
    /// The window has closed with nothing left unsaved: saved, discarded by the user, or
    /// nothing to lose. Until then an autosave is the only copy of the run.
    bool closedWithNothingUnsaved() const { return closedWithNothingUnsaved_; }
    /// Plays the run live for `seconds`, then pauses it and says so (--run-seconds without
    /// --screenshot); the window stays open.
    void runLiveFor(double seconds);

  signals:
    /// runLiveFor's time is up: the run is paused.
    void liveRunEnded();

  protected:
    void closeEvent(QCloseEvent* event) override;
    /// The window manager frames the window only once it is shown, and a restored position was
    /// fitted without the frame: the frame's first moves fit it to the screen again.
    void moveEvent(QMoveEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

  private:
    /// View > Map of places: what to colour the places by, and at which heading.
    void addPlaceMapMenu(QMenu* viewMenu);
    /// How long after start-up the frame's moves are still the window manager's placing.
    static constexpr int kPlacingMs = 2000;
    void buildCentral();
    void buildDocks();
    void buildActions();
    void rebuildRecentMenu();
    void restoreSettings();
    /// Shrinks and moves the window into its screen's available geometry (a saved geometry of a
    /// larger screen, or the default size on a projector).
    void fitToScreen();

    void showAbout();
    void showShortcuts();

    SimulationController* controller_ = nullptr;
    SessionFiles* files_ = nullptr;
    MazeScene* scene_ = nullptr;
    MazeView* view_ = nullptr;
    QSlider* timelineSlider_ = nullptr;
    QLabel* timelineLabel_ = nullptr;
    QPushButton* liveButton_ = nullptr;
    ActionValueTableModel* actionValueModel_ = nullptr;
    ParameterEditing* parameterEditing_ = nullptr;
    QTextBrowser* decisionText_ = nullptr;
    ChartsPanel* chartsPanel_ = nullptr;
    /// The docks of run mode, in the order they were made (the editor hides them while editing).
    std::vector<QDockWidget*> runDocks_;
    QDockWidget* paramsDock_ = nullptr;
    QDockWidget* qDock_ = nullptr;
    QDockWidget* rewardsDock_ = nullptr;
    QDockWidget* decisionDock_ = nullptr;
    QDockWidget* chartsDock_ = nullptr;
    ScenarioPanel* scenarioPanel_ = nullptr;
    QDockWidget* scenarioDock_ = nullptr;  ///< hidden until a scenario loads
    RunTimeline* timeline_ = nullptr;
    RunPresenter* presenter_ = nullptr;
    PresentationMode* presentation_ = nullptr;
    QMenu* fileMenu_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QAction* quitSeparator_ = nullptr;  ///< in the File menu, after the exports
    QAction* helpMenuAction_ = nullptr;
    QToolBar* simulationToolBar_ = nullptr;
    QAction* runAction_ = nullptr;
    QAction* saveExperimentAction_ = nullptr;
    QLabel* statusLabel_ = nullptr;
    QLabel* runIndicator_ = nullptr;
    QLabel* messageLabel_ = nullptr;
    std::vector<QAction*> historyKeys_;  ///< Left / Right through the history (not in edit mode)
    QSlider* speedSlider_ = nullptr;
    QLabel* speedLabel_ = nullptr;
    MazeEditor* editor_ = nullptr;
    ClassroomMenus* classroomMenus_ = nullptr;
    ExperimentsMenu* experimentsMenu_ = nullptr;
    bool closedWithNothingUnsaved_ = false;
    QElapsedTimer placingClock_;  ///< started when the saved geometry is put back
};

}  // namespace qnav
