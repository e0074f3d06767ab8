#pragma once
// The File menu's work: open a maze (dialog, recent files, drag and drop), save and open a whole
// experiment, export steps.csv (the same bytes as qnav-cli for the same maze, parameters and
// seed), export and import the Q-table. Every failure shows the failure dialog (FailureReport.h)
// that names the file and the place, unless asked to be quiet, and leaves the current state as
// it was. The files are read and written by the core, as qnav-cli reads and writes them.

#include "core/formats/ExperimentFile.h"
#include "widgets/session/FailureReport.h"

#include <QObject>
#include <QStringList>

#include <functional>
#include <memory>

class QWidget;

namespace qnav {

class SimulationController;

class SessionFiles : public QObject {
    Q_OBJECT
  public:
    SessionFiles(SimulationController* controller, QWidget* dialogParent);

    /// Loads a maze file; on failure shows the dialog (unless Quiet), puts the message into
    /// `error` when given, and returns false, changing nothing. So do the others.
    bool openMaze(const QString& path, QString* error = nullptr,
                  OnFailure onFailure = OnFailure::ShowDialog);
    /// Opens an experiment file: the whole run of a version 2 file, re-created. `mazePath`, the
    /// maze file the run's maze came from, if known (the experiment is no maze file: Save maze
    /// asks where).
    bool openExperiment(const QString& path, QString* error = nullptr,
                        OnFailure onFailure = OnFailure::ShowDialog, const QString& mazePath = {});
    bool saveExperiment(const QString& path, QString* error = nullptr,
                        OnFailure onFailure = OnFailure::ShowDialog);
    /// The session as an experiment file holds it: maze, parameters, Q-table and the run.
    Experiment experiment() const;
    bool exportStepsCsv(const QString& path, QString* error = nullptr,
                        OnFailure onFailure = OnFailure::ShowDialog);
    /// .csv or .json by suffix.
    bool exportQTable(const QString& path, QString* error = nullptr,
                      OnFailure onFailure = OnFailure::ShowDialog);
    bool importQTable(const QString& path, QString* error = nullptr,
                      OnFailure onFailure = OnFailure::ShowDialog);

    QStringList recentMazes() const;

    /// Installs the question asked before a user's action replaces the current maze (the maze
    /// editor asks about unsaved edits); it returns false to keep the current maze.
    void setReplaceMazeGuard(std::function<bool()> guard);
    /// Asks the guard (true when none is installed), then confirmDiscardRun. The programmatic
    /// openMaze and openExperiment do not ask; the user's ways of opening (dialogs, recent
    /// files, drops, scenarios) ask first.
    bool confirmReplaceMaze();

    /// A learned run that no save holds: steps made, or the parameters or the Q-table changed,
    /// since the last save or open, and something learned (a step, or a Q-value not zero).
    bool runUnsaved() const;
    /// After the run was put back from somewhere the user did not save it to (an autosave): the
    /// next replacement asks again.
    void markRunUnsaved() { runChangedSinceSave_ = true; }
    /// When the user's action would throw away an unsaved run: asks Save / Discard / Cancel.
    /// True when the run may go: nothing unsaved, saved (Save experiment's dialog) or discarded;
    /// false on Cancel or a cancelled or failed save.
    bool confirmDiscardRun();
    /// Off for a scripted window (--screenshot): nothing asks, whatever is unsaved.
    void setAsksBeforeDiscardingRun(bool asks) { asksBeforeDiscardingRun_ = asks; }

    /// Where save dialogs start: Documents when it exists, else the home folder (never the
    /// working folder, which a menu entry makes "/" or the install folder).
    static QString saveFolder();
    /// confirmReplaceMaze, then openMaze; false when the user kept the maze or the file failed.
    bool openMazeAfterConfirm(const QString& path);

  public slots:
    void chooseAndOpenMaze();
    void chooseAndOpenExperiment();
    /// True when the experiment was saved.
    bool chooseAndSaveExperiment();
    void chooseAndExportStepsCsv();
    void chooseAndExportQTable();
    void chooseAndImportQTable();

  signals:
    void recentMazesChanged();
    void statusMessage(const QString& text);

  private:
    /// The progress dialog's steps, and how it polls the re-creation.
    static constexpr int kProgressSteps = 1000;
    static constexpr int kProgressPollMs = 50;
    /// A re-creation shorter than this shows no dialog at all.
    static constexpr int kProgressShownAfterMs = 400;
    /// recreateRun of `experiment`'s run on a worker thread, with a progress dialog that can
    /// cancel it (the error kRecreateCancelled then); the window stays responsive meanwhile.
    Result<std::unique_ptr<Simulation>> recreateWithProgress(const Experiment& experiment,
                                                             const QString& path);
    void rememberMaze(const QString& path);
    bool fail(const QString& title, const QString& message, QString* error, OnFailure onFailure);
    SimulationController* controller_;
    QWidget* dialogParent_;
    std::function<bool()> replaceMazeGuard_;
    bool runChangedSinceSave_ = false;
    bool asksBeforeDiscardingRun_ = true;
};

}  // namespace qnav
