#include "core/config/Scenarios.h"

#include "core/common/Translatable.h"
#include "core/config/ParamSources.h"
#include "core/config/Presets.h"
#include "core/learning/StateEncoder.h"

#include <iomanip>
#include <sstream>

namespace qnav {

namespace {

/// F rewarded in every sub-health state: the wrong habit of driving at walls.
std::vector<RewardEdit> forwardRewardedWhenSubHealth(double reward) {
    std::vector<RewardEdit> edits;
    for (const auto label : kRankStateLabels)
        edits.push_back({true, std::string(label), Action::Forward, reward});
    return edits;
}

// The numbers in the descriptions come from tests/core/config/ScenariosTest.cpp, which checks each
// claim over many seeds with a margin; change both together.
std::vector<Scenario> buildScenarios() {
    return {
        {"paper-run",
         QNAV_TRANSLATABLE("Scenarios", "The paper's run"),
         "spiral.json",
         "paper",
         {},
         {},
         QNAV_TRANSLATABLE(
             "Scenarios",
             "The spiral of Fig. 1 with the paper's numbers (tau0 0.9 decaying by 0.9 a step, 170 "
             "mm protection, 300 mm sub-health, 100 mm and 15 degree actions) and QNav's defaults "
             "for what the paper leaves open. Nearly every run gets out, the median run in about "
             "240 steps (the paper's maze allowed about 300). Watch the action history (Fig. 9): "
             "in most runs the robot backs up (code 3) less often after step 150 than before it, "
             "and in most it never backs up after step 150 at all, as the paper reports."),
         WatchedChart::Actions},
        {"tau-to-zero",
         QNAV_TRANSLATABLE("Scenarios", "The paper taken literally: tau decays to 0"),
         "spiral.json",
         "paper-literal",
         {},
         {},
         QNAV_TRANSLATABLE(
             "Scenarios",
             "tau keeps shrinking by 0.9 a step with no floor, and the sonar is noiseless: after "
             "about 50 steps the robot always takes the action with the largest Q-value. It soon "
             "locks into a two-step loop, turning L, R, L, R in place or driving F into a wall and "
             "being backed off by the protection move, over and over. Only about one run in ten "
             "gets out within 1000 steps, against nearly all with the defaults."),
         WatchedChart::TauReward},
        {"noiseless-dither",
         QNAV_TRANSLATABLE("Scenarios", "Noiseless sonar: the robot dithers"),
         "spiral.json",
         "noiseless",
         {},
         {},
         QNAV_TRANSLATABLE("Scenarios",
                           "Ideal sonar, everything else as the defaults. Between walls the rank "
                           "state flips on a few millimetres of difference, and where both flips "
                           "pay (R in 132 and L in 312 both earn 5 in Fig. 5) the robot swings L, "
                           "R, L, R in place. Compared with the defaults' 50 mm of noise, L-R "
                           "alternations are about three times as frequent and only about half the "
                           "runs get out within 1000 steps: a little noise breaks the ties."),
         WatchedChart::Actions},
        {"large-discount-spin",
         QNAV_TRANSLATABLE("Scenarios", "A large discount: turning in place pays forever"),
         "spiral.json",
         "large-discount",
         {},
         {},
         QNAV_TRANSLATABLE(
             "Scenarios",
             "beta = 0.95: the value of the next state counts almost as much as the reward itself, "
             "so turning in place between two states whose turns are rewarded (R in 123 pays 1, "
             "then L in 312 pays 5 and leads back to 123) looks as good as driving on. Watch the "
             "robot stop in a corridor and spin: most of its steps become turns, and only about "
             "half the runs get out within 1000 steps, against nearly all with beta = 0.2."),
         WatchedChart::Actions},
        {"no-protection-bumps",
         QNAV_TRANSLATABLE("Scenarios", "No protection move"),
         "spiral.json",
         "no-protection",
         {},
         {},
         QNAV_TRANSLATABLE(
             "Scenarios",
             "The protective backward move is off: nothing stops the robot at 170 mm, so it drives "
             "into walls (each blocked move counts as a collision) and learns to keep off them "
             "from the sub-health punishments of Fig. 6 alone. Watch the collisions: more than "
             "twice as many as with protection, and more than half the runs hit a wall at least "
             "once (about a quarter with protection). Yet it gets out just as often and a little "
             "sooner, since backing up costs steps too."),
         WatchedChart::LearningCurve},
        {"field-test-cones",
         QNAV_TRANSLATABLE("Scenarios", "The field test: a maze of cones and boxes"),
         "field-test.json",
         "paper",
         {},
         {},
         QNAV_TRANSLATABLE(
             "Scenarios",
             "The maze of the paper's field test (Fig. 7): the inner wall of the spiral is a line "
             "of plastic cones, the outer loop a row of boxes, and sonar rays can slip between the "
             "cones. With the paper's numbers nearly every run gets out, the median run in about "
             "220 steps, with only a few backward moves."),
         WatchedChart::LearningCurve},
        {"traces-reach-back",
         QNAV_TRANSLATABLE("Scenarios", "Eligibility traces pass the reward back"),
         "spiral.json",
         "default",
         {{"learner", "sarsa_lambda"}},
         {},
         QNAV_TRANSLATABLE(
             "Scenarios",
             "SARSA(lambda): every state and action of the episode keeps a trace, 1 when it is "
             "taken and beta x lambda = 0.16 of it less for each learning step since, and each "
             "step's TD error moves every traced value by eta x delta times its trace. Watch This "
             "step list the values a step moved: about three at once on average, against exactly "
             "one for the paper's Q-learning, and in Fig. 10 several lines move together. The "
             "robot still gets out of nearly every run."),
         WatchedChart::AllQValues},
        {"table-against-network",
         QNAV_TRANSLATABLE("Scenarios", "A table against a neural network"),
         "spiral.json",
         "default",
         {{"learner", "dqn"}, {"episodes", "5"}},
         {},
         QNAV_TRANSLATABLE(
             "Scenarios",
             "The same robot and rewards, but Q comes from a small neural network (DQN) trained on "
             "minibatches of replayed transitions instead of a table of six states. It starts "
             "slower: its first episode takes about half again as many steps as the table's on "
             "the same seeds, since its values begin as random weights and it trains only once "
             "its replay ring holds a minibatch. By episode 5 both get out of nearly every run in "
             "about the same number of steps. Watch the learning curve, and This step's loss."),
         WatchedChart::LearningCurve},
        {"wrong-habit",
         QNAV_TRANSLATABLE("Scenarios", "Teaching a wrong habit: F rewarded in sub-health"),
         "spiral.json",
         "default",
         {},
         forwardRewardedWhenSubHealth(5.0),
         QNAV_TRANSLATABLE(
             "Scenarios",
             "The sub-health table (Fig. 6) is edited so that F earns +5 in every state instead of "
             "a punishment. The robot learns to drive at the walls: F into sub-health, the "
             "protection move backs it off, F again. Watch the backward moves (code 3 in Fig. 9) "
             "pile up into the hundreds and the collisions multiply; only about one run in three "
             "gets out within 1000 steps. \"Restore the paper's values\" in the Reward tables dock "
             "undoes it."),
         WatchedChart::Actions},
    };
}

}  // namespace

const std::vector<Scenario>& scenarios() {
    static const std::vector<Scenario> all = buildScenarios();
    return all;
}

const Scenario* findScenario(const std::string& name) {
    for (const auto& scenario : scenarios())
        if (scenario.name == name)
            return &scenario;
    return nullptr;
}

Result<SimulationParams> applyScenario(SimulationParams params, const Scenario& scenario) {
    auto failed = [&](const std::string& what) {
        return errorAt("", "scenario " + scenario.name + ": " + what);
    };
    auto preset = applyPreset(std::move(params), scenario.preset);
    if (!preset.ok())
        return failed(preset.errorText());
    params = std::move(*preset);
    for (const auto& [key, value] : scenario.settings) {
        auto applied = applySetting(std::move(params), key + "=" + value);
        if (!applied.ok())
            return failed(applied.errorText());
        params = std::move(*applied);
    }
    for (const auto& edit : scenario.rewardEdits) {
        const auto state = rankStateFromLabel(edit.state);
        if (!state || edit.action == Action::Backward)
            return failed("bad reward edit " + rewardEditText(edit));
        auto& table = edit.subHealth ? params.rewards.subHealth : params.rewards.health;
        table[static_cast<std::size_t>(*state)]
             [static_cast<std::size_t>(actionIndex(edit.action))] = edit.reward;
    }
    return params;
}

Result<SimulationParams> applyPresetOrScenario(SimulationParams params, const std::string& name) {
    if (findPreset(name))
        return applyPreset(std::move(params), name);
    if (const Scenario* scenario = findScenario(name))
        return applyScenario(std::move(params), *scenario);
    std::string known;
    for (const auto& p : presets())
        known += (known.empty() ? "" : ", ") + p.name;
    std::string classroom;
    for (const auto& s : scenarios())
        classroom += (classroom.empty() ? "" : ", ") + s.name;
    return errorAt("", "unknown preset or scenario \"" + name + "\" (presets: " + known +
                           "; scenarios: " + classroom + ")");
}

std::string rewardEditText(const RewardEdit& edit) {
    std::ostringstream out;
    out << (edit.subHealth ? "sub-health " : "health ") << edit.state << ' '
        << actionLetter(edit.action) << " = " << edit.reward;
    return out.str();
}

}  // namespace qnav
