#include "core/config/Presets.h"

#include "core/common/Translatable.h"
#include "core/config/ParamRegistry.h"

namespace qnav {

namespace {
// The paper's own numbers (Section IV); every other key keeps QNav's default.
const std::vector<std::pair<std::string, std::string>> kPaperNumbers{
    {"tau0", "0.9"},           {"tau_decay", "0.9"},
    {"protect_mm", "170"},     {"subhealth_mm", "300"},
    {"forward_mm", "100"},     {"backward_mm", "100"},
    {"turn_deg", "15"},        {"encoding", "rank"},
    {"learner", "q_learning"}, {"exploration", "boltzmann"},
    {"policy", "learned"},     {"protection", "1"}};

std::vector<std::pair<std::string, std::string>> paperWith(
    std::vector<std::pair<std::string, std::string>> extra) {
    auto settings = kPaperNumbers;
    settings.insert(settings.end(), extra.begin(), extra.end());
    return settings;
}

std::vector<Preset> buildPresets() {
    return {
        {"default",
         QNAV_TRANSLATABLE("Presets", "QNav defaults"),
         QNAV_TRANSLATABLE("Presets",
                           "The paper's method with QNav's defaults for what the paper leaves open "
                           "(eta, beta, a temperature floor, sonar noise)."),
         {}},
        {"paper", QNAV_TRANSLATABLE("Presets", "The paper's numbers"),
         QNAV_TRANSLATABLE("Presets",
                           "Q-learning with the paper's numbers (tau0 0.9 decaying by 0.9 a step, "
                           "170 mm protection, 300 mm sub-health, 100 mm and 15 deg actions); "
                           "QNav's defaults elsewhere."),
         kPaperNumbers},
        {"paper-literal", QNAV_TRANSLATABLE("Presets", "The paper taken literally"),
         QNAV_TRANSLATABLE(
             "Presets",
             "tau decays to 0 (no floor) and the sonar is noiseless: after about 50 steps the "
             "choice is greedy and the robot soon locks into a two-step loop (L, R, L, R in place, "
             "or F into a wall and backed off by the protection move); about one run in ten gets "
             "out within 1000 steps (see the tau-to-zero scenario)."),
         paperWith({{"tau_min", "0"}, {"sonar_noise_mm", "0"}})},
        {"sarsa",
         QNAV_TRANSLATABLE("Presets", "SARSA"),
         QNAV_TRANSLATABLE(
             "Presets", "On-policy SARSA instead of Q-learning; everything else as the defaults."),
         {{"learner", "sarsa"}}},
        {"expected-sarsa",
         QNAV_TRANSLATABLE("Presets", "Expected SARSA"),
         QNAV_TRANSLATABLE("Presets", "Expected SARSA instead of Q-learning."),
         {{"learner", "expected_sarsa"}}},
        {"epsilon-greedy",
         QNAV_TRANSLATABLE("Presets", "Epsilon-greedy Q-learning"),
         QNAV_TRANSLATABLE("Presets",
                           "Q-learning exploring epsilon-greedily (epsilon 0.1) instead of by "
                           "Boltzmann selection."),
         {{"exploration", "epsilon_greedy"}, {"epsilon", "0.1"}}},
        {"largest-distance",
         QNAV_TRANSLATABLE("Presets", "Head toward the largest distance"),
         QNAV_TRANSLATABLE(
             "Presets",
             "No learning: F when the front distance is largest, else turn toward the larger side. "
             "The behaviour-based approach the paper's introduction contrasts."),
         {{"policy", "largest_distance"}}},
        {"random",
         QNAV_TRANSLATABLE("Presets", "Random policy"),
         QNAV_TRANSLATABLE("Presets", "No learning: L, R and F with equal probability."),
         {{"policy", "random"}}},
        {"noiseless",
         QNAV_TRANSLATABLE("Presets", "Noiseless sonar"),
         QNAV_TRANSLATABLE("Presets",
                           "Ideal sonar: the rank state flips on tiny differences and the robot "
                           "can dither in place."),
         {{"sonar_noise_mm", "0"}}},
        {"large-discount",
         QNAV_TRANSLATABLE("Presets", "Large discount"),
         QNAV_TRANSLATABLE(
             "Presets",
             "beta = 0.95: turning in place between two rewarded states collects reward forever."),
         {{"beta", "0.95"}}},
        {"no-protection",
         QNAV_TRANSLATABLE("Presets", "No protection move"),
         QNAV_TRANSLATABLE("Presets",
                           "The protective backward move is off: the robot hits walls and must "
                           "learn from sub-health punishment alone."),
         {{"protection", "0"}}},
        {"rank-health",
         QNAV_TRANSLATABLE("Presets", "Rank and health state"),
         QNAV_TRANSLATABLE("Presets", "12 states: the rank state and whether it is sub-health."),
         {{"encoding", "rank_health"}}},
        {"binned",
         QNAV_TRANSLATABLE("Presets", "Binned distances"),
         QNAV_TRANSLATABLE(
             "Presets", "60 states: near/mid/far per direction, and the ranks where levels tie."),
         {{"encoding", "binned"}}},
    };
}
}  // namespace

const std::vector<Preset>& presets() {
    static const std::vector<Preset> all = buildPresets();
    return all;
}

const Preset* findPreset(const std::string& name) {
    for (const auto& preset : presets())
        if (preset.name == name)
            return &preset;
    return nullptr;
}

Result<SimulationParams> applyPreset(SimulationParams params, const std::string& name) {
    const Preset* preset = findPreset(name);
    if (!preset) {
        std::string known;
        for (const auto& p : presets())
            known += (known.empty() ? "" : ", ") + p.name;
        return errorAt("", "unknown preset \"" + name + "\" (known: " + known + ")");
    }
    for (const auto& [key, value] : preset->settings) {
        auto applied = setParameter(std::move(params), key, value);
        if (!applied.ok())
            return errorAt("", "preset " + name + ": " + applied.errorText());
        params = std::move(*applied);
    }
    return params;
}

}  // namespace qnav
