#pragma once
// steps.csv and qtable.csv of docs/cli.md. Numbers are written in their shortest exact
// form, so a reader can replay every row with the paper's rules and get the same values.
//
// steps.csv columns: episode,step,t_episode,x_m,y_m,heading_deg,left_mm,right_mm,front_mm,state,
// action,collided,next_left_mm,next_right_mm,next_front_mm,next_state,sub_health,reward,tau,
// q_sa_before,q_sa_after,escaped, then Q_<state>_<L|R|F> for every state in row order (for
// linear Q the weights instead, w_<feature>_<L|R|F> for every feature in row order; for DQN
// nothing, and its q_sa_before is empty: its history keeps Q(o, a) after each step only).
// On protection rows (action 3) q_sa_before and q_sa_after are empty: Q has no column for B.

#include "core/learning/StateEncoder.h"
#include "core/runner/History.h"
#include "core/runner/QTableCursor.h"

#include <ostream>
#include <string>

namespace qnav {

/// The header of a run with this encoder and value rule (History::valueReplayRule).
std::string stepsCsvHeader(const StateEncoder& encoder, const ValueReplayRule& rule);
/// Streams the history to `out` in chunks (for large histories).
void writeStepsCsv(std::ostream& out, const History& history, const StateEncoder& encoder);

/// steps.csv written while the run goes on: the header at once, then on each writeNewSteps() the
/// rows of the steps recorded since the last one (the history grows in between). The caller may
/// then release the steps written (History::releaseStepsBefore(stepsWritten())): the writer
/// never reads a step again once its row is out.
class StepsCsvWriter {
  public:
    StepsCsvWriter(std::ostream& out, const History& history, const StateEncoder& encoder);
    /// Writes the rows of every step recorded and not yet written.
    void writeNewSteps();
    /// Rows written so far.
    std::size_t stepsWritten() const { return cursor_.stepsWalked(); }

  private:
    std::ostream& out_;
    const StateEncoder& encoder_;
    QTableCursor cursor_;
    std::string line_;
};

class Simulation;

/// How many steps runWritingStepsCsv makes between two writes (then lets them go): 16 chunks of
/// step records, about 4 MB, enough that the writes cost nothing extra.
inline constexpr std::size_t kStreamedStepsAtOnce = std::size_t{1} << 16;

/// Runs `simulation` to the end of its episodes while writing its steps.csv to `out`, releasing
/// the steps written (History::releaseStepsBefore): however many decisions it makes, the history
/// holds at most about kStreamedStepsAtOnce steps plus the episodes' records. The bytes are those
/// of runAll() then writeStepsCsv(). Returns the most History::memoryBytes() held at any time.
std::size_t runWritingStepsCsv(Simulation& simulation, std::ostream& out);
/// Runs `simulation` to the end of its episodes as runWritingStepsCsv does, writing nothing:
/// the steps are let go as they are made (`qnav-cli run --no-steps-csv` of millions of steps).
void runReleasingSteps(Simulation& simulation);

}  // namespace qnav
