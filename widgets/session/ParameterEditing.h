#pragma once
// The two panels that edit the run's parameters, kept in step with the controller: an edit in
// the parameter panel or in a reward table goes to the run (those that act only after a reset
// wait for it, and the panel's banner says so), and parameters set from elsewhere (the command
// line, a scenario) show in both panels.

#include <QObject>

namespace qnav {

class ParametersPanel;
class RewardTablesPanel;
class SimulationController;
struct SimulationParams;

class ParameterEditing : public QObject {
    Q_OBJECT
  public:
    /// Connects the panels to `controller`; none is owned, all must outlive this object.
    ParameterEditing(SimulationController* controller, ParametersPanel* parameters,
                     RewardTablesPanel* rewards, QObject* parent = nullptr);

    /// Shows `params` in both panels, with no change waiting for a reset (the caller sets the
    /// controller's parameters and resets learning).
    void showParams(const SimulationParams& params);

  private:
    /// The parameter panel's banner: what waits for the next episode or a reset.
    void showPending();

    SimulationController* controller_;
    ParametersPanel* parameters_;
    RewardTablesPanel* rewards_;
};

}  // namespace qnav
