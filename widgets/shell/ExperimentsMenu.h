#pragma once
// The window's Experiments menu: Parameter sweep... opens the sweep dialog for the open maze and
// parameters, and a cell chosen there is loaded into the window to watch (its values, its
// typical seed, learning reset).

#include <QObject>
#include <QPointer>

class QAction;
class QMainWindow;

namespace qnav {

class ParameterEditing;
class ParameterSweepDialog;
class SessionFiles;
class SimulationController;
struct SimulationParams;

class ExperimentsMenu : public QObject {
    Q_OBJECT
  public:
    /// What the window lends the menu; the window owns all of it and outlives the menu.
    struct Hooks {
        QMainWindow* window = nullptr;
        QAction* menuBefore = nullptr;  ///< the menu goes before this one (null: at the end)
        SimulationController* controller = nullptr;
        SessionFiles* files = nullptr;  ///< asks before a cell replaces an unsaved run
        ParameterEditing* parameters = nullptr;
    };
    explicit ExperimentsMenu(const Hooks& hooks);

    /// Opens the dialog (a new one for the current maze and parameters unless one is open).
    ParameterSweepDialog* openSweepDialog();
    /// Loads a sweep cell's parameters and seed into the window, learning reset (a click on a
    /// cell asks first when the run it replaces is not saved; this does not).
    void watch(const SimulationParams& params);

  private:
    Hooks hooks_;
    QPointer<ParameterSweepDialog> dialog_;
};

}  // namespace qnav
