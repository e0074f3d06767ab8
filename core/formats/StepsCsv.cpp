#include "core/formats/StepsCsv.h"

#include "core/common/NumberFormat.h"
#include "core/formats/QTableFiles.h"
#include "core/runner/QTableCursor.h"
#include "core/runner/Simulation.h"

#include <algorithm>

namespace qnav {

std::string stepsCsvHeader(const StateEncoder& encoder, const ValueReplayRule& rule) {
    std::string header =
        "episode,step,t_episode,x_m,y_m,heading_deg,left_mm,right_mm,front_mm,state,action,"
        "collided,"
        "next_left_mm,next_right_mm,next_front_mm,next_state,sub_health,reward,tau,q_sa_before,"
        "q_sa_after,escaped";
    if (learnsNetwork(rule.learner))
        return header + "\n";  // a network: no table of values to write per step
    if (learnsLinearWeights(rule.learner)) {
        const LinearFeatures features(rule.features);
        for (int f = 0; f < features.count(); ++f)
            for (Action a : kLearnedActions)
                header += "," + weightColumnName(features, f, a);
        return header + "\n";
    }
    for (int s = 0; s < encoder.stateCount(); ++s)
        for (Action a : kLearnedActions)
            header += "," + qColumnName(encoder, s, a);
    return header + "\n";
}

void writeStepsCsv(std::ostream& out, const History& history, const StateEncoder& encoder) {
    StepsCsvWriter(out, history, encoder).writeNewSteps();
}

StepsCsvWriter::StepsCsvWriter(std::ostream& out, const History& history,
                               const StateEncoder& encoder)
    : out_(out), encoder_(encoder), cursor_(history) {
    out_ << stepsCsvHeader(encoder_, history.valueReplayRule());
    line_.reserve(1024);
}

void StepsCsvWriter::writeNewSteps() {
    const StateEncoder& encoder = encoder_;
    QTableCursor& cursor = cursor_;
    std::string& line = line_;
    const bool network = learnsNetwork(cursor.history().valueReplayRule().learner);
    while (cursor.advance()) {
        const StepRecord& step = cursor.step();
        line.clear();
        auto field = [&line](auto&& append) {
            append();
            line += ',';
        };
        field([&] { appendInteger(line, cursor.episode().episode); });
        field([&] { appendInteger(line, static_cast<long long>(cursor.stepInEpisode()) + 1); });
        field([&] { appendNumber(line, step.tEpisodeS); });
        field([&] { appendNumber(line, step.xM); });
        field([&] { appendNumber(line, step.yM); });
        field([&] { appendNumber(line, step.headingDeg); });
        for (auto mm : step.readingsMm)
            field([&] { appendInteger(line, mm); });
        field([&] { line += encoder.label(step.state); });
        field([&] { appendInteger(line, actionIndex(step.action)); });
        field([&] { line += step.has(StepRecord::kCollided) ? '1' : '0'; });
        for (auto mm : step.nextReadingsMm)
            field([&] { appendInteger(line, mm); });
        field([&] { line += encoder.label(step.nextState); });
        field([&] { line += step.has(StepRecord::kSubHealth) ? '1' : '0'; });
        field([&] { appendNumber(line, step.reward); });
        field([&] { appendNumber(line, step.tau); });
        const bool protection = step.action == Action::Backward;
        field([&] {
            if (!protection && !network)  // DQN's history keeps Q(o, a) after the step only
                appendNumber(line, cursor.qBefore());
        });
        field([&] {
            if (!protection)
                appendNumber(line, cursor.qAfter());
        });
        line += step.has(StepRecord::kEscaped) ? '1' : '0';
        for (double v : cursor.table().values()) {
            line += ',';
            appendNumber(line, v);
        }
        line += '\n';
        out_ << line;
    }
}

std::size_t runWritingStepsCsv(Simulation& simulation, std::ostream& out) {
    StepsCsvWriter csv(out, simulation.history(), simulation.encoder());
    std::size_t mostBytes = simulation.history().memoryBytes();
    while (!simulation.allEpisodesDone()) {
        simulation.step();
        if (simulation.history().size() - csv.stepsWritten() >= kStreamedStepsAtOnce) {
            mostBytes = std::max(mostBytes, simulation.history().memoryBytes());
            csv.writeNewSteps();
            simulation.releaseStepsBefore(csv.stepsWritten());
        }
    }
    mostBytes = std::max(mostBytes, simulation.history().memoryBytes());
    csv.writeNewSteps();
    return mostBytes;
}

void runReleasingSteps(Simulation& simulation) {
    while (!simulation.allEpisodesDone()) {
        simulation.step();
        if (simulation.history().size() - simulation.history().firstHeldStep() >=
            kStreamedStepsAtOnce)
            simulation.releaseStepsBefore(simulation.history().size());
    }
}

}  // namespace qnav
