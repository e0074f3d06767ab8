#pragma once
// Nothing lost on a crash. While QNav runs, the session is written every few
// seconds of change into the user's data folder (<AppDataLocation>/autosave/session-PID/): the
// run as an experiment file of version 2 (its inputs plus checkpoints: opening it re-creates every
// step, core/formats/SavedRun.h) and the maze editor's unsaved edits. Each save is atomic
// (core/common/AtomicFileSet.h: the two files appear together, whole, or not at all). A clean
// exit with nothing unsaved removes the folder; a folder whose process is gone (a crash, a kill
// -9) is offered for restoring at the next start, and stays until the user deletes it or it has
// been restored and saved again as this process's session.

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

class QWidget;

namespace qnav {

class MazeEditor;
class SessionFiles;
class SimulationController;

class Autosave : public QObject {
    Q_OBJECT
  public:
    /// The window's parts it saves and restores; the window owns them and outlives this.
    struct Hooks {
        SimulationController* controller = nullptr;
        SessionFiles* files = nullptr;
        MazeEditor* editor = nullptr;
    };
    /// Seconds of change between two saves unless set otherwise.
    static constexpr int kDefaultIntervalMs = 5000;

    explicit Autosave(const Hooks& hooks, QObject* parent = nullptr);

    /// Where every QNav process autosaves: <AppDataLocation>/autosave.
    static QString folder();
    /// This process's session folder in it.
    QString sessionFolder() const;

    /// Starts saving, every `intervalMs` while something changed.
    void start(int intervalMs = kDefaultIntervalMs);
    /// Writes the session now. False, with the reason, when it cannot (nothing is half-written).
    bool saveNow(QString* error = nullptr);
    /// A clean exit: stops and removes this process's session folder.
    void discard();

    /// Session folders of QNav processes that are gone, newest first.
    static QStringList orphanedSessions();
    /// Puts an orphaned session back: its run (history, charts, state) and the editor's unsaved
    /// edits (in edit mode if it was). False, with the reason, and nothing changed, if it cannot.
    bool restore(const QString& sessionFolder, QString* error = nullptr);

  private:
    void markChanged() { changed_ = true; }

    Hooks hooks_;
    QTimer timer_;
    bool changed_ = true;
};

/// At start-up: when QNav processes that are gone left sessions, offers (in `parent`) the newest:
/// Restore, Keep for later (also Esc) or Delete. Only Delete, or a restore that worked and has
/// been autosaved as this process's session, removes its folder; a restore that fails says where
/// the copy stays. The older sessions stay as they are. True when one was restored.
bool offerAutosaveRestore(Autosave& autosave, QWidget* parent);

}  // namespace qnav
