#include "core/experiments/PaperReportMarkdown.h"

#include "core/experiments/PaperVerdicts.h"

#include "core/common/NumberFormat.h"
#include "core/config/ParamRegistry.h"
#include "core/learning/RewardTables.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace qnav {

namespace report_keys {
std::string backwardBefore(std::size_t splitStep) {
    return "backward moves in steps 1 to " + std::to_string(splitStep);
}
std::string backwardAfter(std::size_t splitStep) {
    return "backward moves after step " + std::to_string(splitStep);
}
}  // namespace report_keys

namespace {

double largestReward(const RewardTable& table) {
    double largest = -INFINITY;
    for (const auto& row : table)
        for (double r : row)
            largest = std::max(largest, r);
    return largest;
}

double smallestReward(const RewardTable& table) {
    double smallest = INFINITY;
    for (const auto& row : table)
        for (double r : row)
            smallest = std::min(smallest, r);
    return smallest;
}

}  // namespace

std::string paperReportMarkdown(const Simulation& simulation, const PaperFindings& f,
                                const PaperReportOptions& options) {
    namespace keys = report_keys;
    const SimulationParams& p = simulation.params();
    const std::size_t split = options.backwardSplitStep;
    const auto& settle = options.settle;
    const std::string window = std::to_string(settle.windowSteps);
    const std::string threshold = formatNumber(settle.thresholdQ);
    const std::string finalRange =
        f.trailingRange.empty() ? "0" : formatFixed(f.trailingRange.back(), 2);
    std::string fig11Names;  // "[2 3 1] and [2 1 3]"
    for (std::size_t i = 0; i < options.fig11States.size(); ++i)
        fig11Names += (i == 0                                ? ""
                       : i + 1 == options.fig11States.size() ? " and "
                                                             : ", ") +
                      stateVectorText(options.fig11States[i]);
    std::ostringstream md;

    md << "# Reproducing the paper's experiment\n\n"
       << "One run of QNav set beside the claims of Section V of *A Reinforcement Learning Based "
          "Robotic Navigation System* (Figs. 8 to 11). Made by "
       << (options.madeBy.empty() ? std::string("QNav") : options.madeBy) << ".\n\n"
       << "- Maze: `" << options.mazeFile << "` (" << simulation.maze().name << ")\n"
       << "- Seed: " << p.seed << (options.seedNote.empty() ? "" : " (" + options.seedNote + ")")
       << "\n"
       << "- Parameters: eta " << formatNumber(p.eta) << ", beta " << formatNumber(p.beta)
       << ", tau0 " << formatNumber(p.tau0) << " decaying by " << formatNumber(p.tauDecay)
       << " a step to a floor of " << formatNumber(p.tauMin) << ", sonar noise "
       << formatNumber(p.sonarNoiseMm) << " mm, protection below " << formatNumber(p.protectMm)
       << " mm" << (p.protection ? "" : " (off)") << ", sub-health below "
       << formatNumber(p.subHealthMm) << " mm, F " << formatNumber(p.forwardMm) << " mm, L/R "
       << formatNumber(p.turnDeg) << " deg, at most " << p.maxSteps << " steps an episode, "
       << p.episodes << " episode(s)\n"
       << "- Reward tables: "
       << (p.rewards == RewardTables::paper() ? "the paper's Figs. 5 and 6" : "edited (see below)")
       << "\n\n";

    // --- the claims -------------------------------------------------------------------------
    const bool escaped = f.escape.firstEscapeEpisode.has_value();
    const std::string escapeText =
        escaped ? "yes, after " + std::to_string(*f.escape.firstEscapeStepInEpisode) +
                      " steps of episode " + std::to_string(*f.escape.firstEscapeEpisode)
                : "no, not within " + std::to_string(f.steps) + " steps";
    const double rateBefore = f.backward.ratePer100Before();
    const double rateAfter = f.backward.ratePer100After();
    std::string settleText;
    if (f.qSettleStep)
        settleText = "settled after step " + std::to_string(*f.qSettleStep);
    else
        settleText =
            "not settled by the end: the largest " + window + "-step range was still " + finalRange;
    settleText += "; the greedy policy settled after step " + std::to_string(f.greedySettleStep);
    const std::string learningText =
        f.escape.firstEscapeRunStep
            ? std::to_string(*f.escape.firstEscapeRunStep) +
                  " steps to the first escape, counted over the run (" + std::to_string(f.steps) +
                  " in the run)"
            : std::to_string(f.steps) + " steps in the run, none of them out";
    const PaperVerdicts verdict = judgePaperClaims(f, options);

    md << "## The paper's claims and this run\n\n"
       << "| the paper says | figure | this run | verdict |\n|---|---|---|---|\n"
       << "| the robot moves out of the spiral maze | Fig. 8 | " << escapeText << " | "
       << verdict.escape.text << " |\n"
       << "| \"only 300 learning steps can be obtained\" | Fig. 10 | " << learningText << " | "
       << verdict.learningSteps.text << " |\n"
       << "| \"after 150 steps, the action of moving backward has rarely appeared\" | Fig. 9 | "
       << f.backward.before << " backward moves in steps 1 to " << split << " ("
       << formatFixed(rateBefore, 1) << " per 100 steps), " << f.backward.after << " after ("
       << formatFixed(rateAfter, 1) << " per 100 steps) | " << verdict.backward.text << " |\n"
       << "| \"the Q values converge after 300 steps\" | Figs. 10 and 11 | " << settleText << " | "
       << verdict.qSettle.text << " |\n"
       << "| early on the robot moves back and forth, later its trajectory is smoother | Fig. 8 "
          "| L-R alternations in "
       << formatPercent(f.alternationBefore) << " of step pairs up to step " << split << ", "
       << formatPercent(f.alternationAfter) << " after | " << verdict.smoother.text << " |\n\n";

    md << "### Key numbers\n\n| quantity | value |\n|---|---|\n"
       << "| " << keys::kSteps << " | " << f.steps << " |\n"
       << "| " << keys::kEpisodes << " | " << f.escape.episodes << " |\n"
       << "| " << keys::kEscaped << " | " << (escaped ? "yes" : "no") << " |\n"
       << "| " << keys::kEscapeStep << " | "
       << (escaped ? std::to_string(*f.escape.firstEscapeStepInEpisode) : "none") << " |\n"
       << "| " << keys::backwardBefore(split) << " | " << f.backward.before << " |\n"
       << "| " << keys::backwardAfter(split) << " | " << f.backward.after << " |\n"
       << "| " << keys::kCollisions << " | " << f.collisions << " |\n"
       << "| " << keys::kQSettle << " | "
       << (f.qSettleStep ? std::to_string(*f.qSettleStep) : "none") << " |\n"
       << "| " << keys::kGreedySettle << " | " << f.greedySettleStep << " |\n\n";

    // --- how -------------------------------------------------------------------------------
    md << "### How the numbers are measured\n\n"
       << "- Steps are decision steps counted over the whole run from 1, protection moves "
          "included, as on the x axis of Figs. 9 to 11.\n"
       << "- **Q-values settle** after step S when, at every later step, no Q(s, a) has moved by "
       << threshold << " or more within the last " << window
       << " steps (the largest max - min of any one Q(s, a) over the tables after the last "
       << window << " steps is below " << threshold << "; column `largest_q_range_" << window
       << "` of " << kFig10QHistoryName
       << ".csv). \"none\" means the last window was still above it.\n"
       << "- **The greedy policy settles** after the last step that changed the action with the "
          "largest Q-value (the first on ties) in any state.\n"
       << "- **Backward moves** are the protective moves (action 3) in steps 1 to " << split
       << " and after; rates are per 100 steps of each part.\n"
       << "- **L-R alternations**: of the pairs of consecutive steps in an episode, those that "
          "are a left turn then a right turn or the other way round: turning back and forth in "
          "place.\n\n"
       << "### How the verdicts are reached\n\n"
       << paperCriteriaMarkdown(options) << "\n";

    if (!f.qSettleStep)
        md << "Why the Q-values need not settle here: with eta = " << formatNumber(p.eta)
           << " each visit moves Q(s, a) " << formatNumber(100.0 * p.eta)
           << "% of the way to its new target, and the target of the same action in the same "
              "state jumps with the next observation, between the health reward ("
           << (p.rewards == RewardTables::paper() ? "Fig. 5" : "edited") << ", up to "
           << formatNumber(largestReward(p.rewards.health)) << ") and the sub-health one ("
           << (p.rewards == RewardTables::paper() ? "Fig. 6" : "edited") << ", down to "
           << formatNumber(smallestReward(p.rewards.subHealth))
           << "). The values stay in a band (here " << formatFixed(f.minimumQ, 2) << " to "
           << formatFixed(f.maximumQ, 2)
           << ") but keep moving within it; what the robot does, the greedy policy, settles much "
              "sooner. The paper's \"converge\" reads its plots by eye over 300 steps.\n\n";

    // --- context ---------------------------------------------------------------------------
    if (options.context) {
        const auto& c = *options.context;
        md << "## This run among seeds " << c.firstSeed << " to " << c.lastSeed << "\n\n"
           << "Same maze and parameters, episode 1 of each seed (a run that did not get out "
              "counts as its step limit):\n\n"
           << "- got out: " << c.escape.successes << " of " << c.escape.trials << " ("
           << formatPercent(c.escape.estimate) << ", Wilson 95% interval "
           << formatPercent(c.escape.low) << " to " << formatPercent(c.escape.high) << ")\n"
           << "- steps: median " << formatNumber(c.steps.median) << ", quartiles "
           << formatNumber(c.steps.lower) << " to " << formatNumber(c.steps.upper) << "; "
           << c.seedsFaster << " of " << c.escape.trials
           << " seeds took fewer steps than this run\n"
           << "- backward moves: median " << formatNumber(c.backwardMoves.median) << ", quartiles "
           << formatNumber(c.backwardMoves.lower) << " to " << formatNumber(c.backwardMoves.upper)
           << "\n\n";
    }

    // --- figures -----------------------------------------------------------------------------
    md << "## Figures\n\n"
       << "Each figure is a .png and a .svg drawn by the same code as QNav's window, and the .csv "
          "with the numbers behind it.\n\n"
       << "### Fig. 8: the trajectory\n\n![Fig. 8](" << kFig8TrajectoryName << ".png)\n\n"
       << "Episode " << (f.trajectoryEpisode + 1)
       << " drawn over the maze, coloured by time from blue (first step) to red (last). "
          "`"
       << kFig8TrajectoryName << ".csv`: the pose after each step.\n\n"
       << "### Fig. 9: the action switching history\n\n![Fig. 9](" << kFig9ActionsName
       << ".png)\n\nThe action of every step: 0 = L (turn left 15 deg), 1 = R (turn right), 2 = F "
          "(forward 100 mm), 3 = Back (the protection move), as in the paper. `"
       << kFig9ActionsName << ".csv`.\n\n"
       << "### Fig. 10: all Q-values\n\n![Fig. 10](" << kFig10QHistoryName
       << ".png)\n\nEvery Q(s, a) after every step. `" << kFig10QHistoryName
       << ".csv` also holds the largest " << window << "-step range.\n\n"
       << "### Fig. 11: the Q-values of states " << fig11Names << "\n\n![Fig. 11]("
       << kFig11QStatesName << ".png)\n\n`" << kFig11QStatesName << ".csv`.\n\n";

    if (!(p.rewards == RewardTables::paper())) {
        md << "## Reward tables used\n\n| state | health L R F | sub-health L R F "
              "|\n|---|---|---|\n";
        for (std::size_t s = 0; s < kRankStateLabels.size(); ++s) {
            md << "| " << kRankStateLabels[s] << " |";
            for (const auto* table : {&p.rewards.health, &p.rewards.subHealth}) {
                for (double v : (*table)[s])
                    md << ' ' << formatNumber(v);
                md << " |";
            }
            md << '\n';
        }
        md << '\n';
    }

    md << "## What differs from the paper\n\n"
       << "The paper ran a real AmigoBot among cones and boxes; this is a Box2D simulation of it "
          "with six front sonars modelled as 30 degree cones and Gaussian noise. The paper does "
          "not give eta, beta or when an episode ends; QNav ends an episode when the robot's "
          "centre enters the exit region or at the step limit.\n";
    return md.str();
}

}  // namespace qnav
