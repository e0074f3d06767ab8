#pragma once
// The maze editor inside a main window (given as MazeEditor::Hooks): an "Edit maze" mode with its
// tool bar, property, validation and undo-history docks, the maze file actions, and the hand-over
// to the simulation. Entering edit mode pauses the run; leaving it (or pressing Run) applies the
// edited maze if it changed, keeping the Q-table. While the edited maze has errors, Run is blocked
// with the reason.

#include "core/maze/MazeImporters.h"

#include <QMessageBox>
#include <QObject>
#include <QPointer>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

class QAction;
class QDockWidget;
class QLabel;
class QMainWindow;
class QMenu;
class QToolBar;
class QLineEdit;

namespace qnav {

class EditorTools;
class MazeDocument;
class MazeScene;
class MazeView;
class SessionFiles;
class SimulationController;
class ValidationPanel;

class MazeEditor : public QObject {
    Q_OBJECT
  public:
    /// What the window lends the editor: where it docks and which menu and tool bar it joins,
    /// and the session it edits the maze of. The window owns all of it and outlives the editor.
    struct Hooks {
        /// Takes the editor's docks, tool bar, status-bar label and dialogs; owns the editor.
        QMainWindow* window = nullptr;
        SimulationController* controller = nullptr;
        /// Asks the editor before a user's action replaces a maze with unsaved edits.
        SessionFiles* files = nullptr;
        /// The maze view and its scene, which show the edited maze in edit mode.
        MazeScene* scene = nullptr;
        MazeView* view = nullptr;
        /// The maze file actions (New, Import, Save...) go at its top.
        QMenu* fileMenu = nullptr;
        /// Edit maze joins it, after a separator.
        QToolBar* simulationToolBar = nullptr;
        /// The run-mode docks (parameters, Q-table, charts...), hidden in edit mode.
        std::vector<QDockWidget*> runDocks;
    };

    /// Adds the editor to `hooks.window` (which owns it).
    explicit MazeEditor(const Hooks& hooks);

    MazeDocument* document() const { return document_; }
    EditorTools* tools() const { return tools_; }
    ValidationPanel* validationPanel() const { return validation_; }
    QAction* editAction() const { return editAction_; }
    QAction* saveMazeAction() const { return saveMazeAction_; }
    QToolBar* toolBar() const { return toolBar_; }
    bool isEditing() const { return editing_; }

    /// Imports `path` (micromouse text, .maz, ARIA .map or QNav JSON; see MazeImporters) as one
    /// undoable replacement of the edited maze, with no file name yet (Save asks where), and
    /// enters edit mode. When the file does not import: false, `error` names the file and the
    /// place of each problem, and the document is unchanged.
    bool importMaze(const QString& path, const MazeImportOptions& options,
                    QString* error = nullptr);
    /// Saves the document to `path` (atomic); false and `error` on failure.
    bool saveMazeAs(const QString& path, QString* error = nullptr);
    /// Asks whether to save unsaved changes; false when the user cancels. Every way of replacing
    /// the maze asks: New, templates, closing, and (through SessionFiles) File > Open, Open
    /// recent, drops, experiments and scenarios.
    bool confirmDiscardOrSave();
    /// The question confirmDiscardOrSave asks: returns Save, Discard or Cancel. A message box
    /// unless replaced (tests answer it without a modal dialog).
    using UnsavedChangesPrompt = std::function<QMessageBox::StandardButton()>;
    void setUnsavedChangesPrompt(UnsavedChangesPrompt prompt);
    /// The question askAndImportMaze asks: the import options for a file, or none to cancel.
    /// An ImportDialog unless replaced (tests answer it without a modal dialog).
    using ImportOptionsPrompt = std::function<std::optional<MazeImportOptions>(const QString&)>;
    void setImportOptionsPrompt(ImportOptionsPrompt prompt);

  public slots:
    void setEditMode(bool on);
    void newMaze();
    void newFromTemplate();
    /// File > Import maze: a file, then its cell size or scale (ImportDialog).
    void chooseAndImportMaze();
    /// Asks the cell size or scale for `path` (a file dropped on the window, or chosen), then
    /// imports it; a file that does not import says why in a dialog.
    void askAndImportMaze(const QString& path);
    void saveMaze();
    void chooseAndSaveMazeAs();
    /// Where Save maze as starts: the maze's own file, unless it has none or it is a bundled
    /// template; then the maze's name in the user's documents folder.
    QString proposedSavePath() const;

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void buildActions();
    void buildDocks();
    /// Pushes the edited maze to the simulation if it differs from what is running.
    void applyToSimulation();
    void updateRunBlocker();
    /// Edit mode gives the maze the room of the run-mode docks (parameters, Q-table, charts...):
    /// hides those that are open and shows them again after.
    void hideRunDocks(bool hide);
    void updateTitle();

    Hooks hooks_;
    MazeDocument* document_;
    EditorTools* tools_;
    ValidationPanel* validation_ = nullptr;
    QAction* editAction_ = nullptr;
    QToolBar* toolBar_ = nullptr;
    QLineEdit* nameEdit_ = nullptr;  ///< the maze's name, in the editor's tool bar
    QLabel* cursorLabel_ = nullptr;
    std::vector<QDockWidget*> docks_;
    std::vector<QPointer<QDockWidget>> hiddenRunDocks_;
    UnsavedChangesPrompt unsavedChangesPrompt_;
    ImportOptionsPrompt importOptionsPrompt_;
    QAction* saveMazeAction_ = nullptr;
    bool editing_ = false;
    bool trailWasVisible_ = true;
    bool docksSized_ = false;
};

}  // namespace qnav
