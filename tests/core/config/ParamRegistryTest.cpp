// The one list of parameter keys, its bounds and text forms; config files, --set and presets.
#include "core/config/ParamRegistry.h"

#include "core/config/ParamSources.h"
#include "core/config/Presets.h"

#include "tests/support/ResultChecks.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <unistd.h>

namespace qnav {
namespace {

using json = nlohmann::json;

TEST(ParamRegistry, EveryContractKeyExists) {
    // docs/cli.md.
    for (const char* key : {"eta", "beta", "tau0", "tau_decay", "tau_min", "protect_mm",
                            "subhealth_mm", "forward_mm", "backward_mm", "turn_deg",
                            "sonar_noise_mm", "sonar_rays", "max_steps", "episodes", "seed"})
        EXPECT_NE(findParameter(key), nullptr) << key;
    EXPECT_EQ(findParameter("foo"), nullptr);
    std::set<std::string> keys;
    for (const auto& spec : parameterSpecs()) {
        EXPECT_TRUE(keys.insert(spec.key).second) << "duplicate " << spec.key;
        EXPECT_FALSE(spec.description.empty()) << spec.key;
        EXPECT_FALSE(spec.group.empty()) << spec.key;
    }
}

TEST(ParamRegistry, DefaultsReadBackUnchanged) {
    const SimulationParams defaults;
    for (const auto& spec : parameterSpecs()) {
        SimulationParams p = defaults;
        EXPECT_EQ(testing::apply(p, spec.set(p, spec.get(defaults))), "") << spec.key;
        EXPECT_EQ(p, defaults) << spec.key;
    }
    EXPECT_EQ(findParameter("eta")->get(defaults), "0.5");
    EXPECT_EQ(findParameter("protect_mm")->get(defaults), "170");
    EXPECT_EQ(findParameter("encoding")->get(defaults), "rank");
}

TEST(ParamRegistry, SettingValues) {
    SimulationParams p;
    EXPECT_EQ(testing::apply(p, setParameter(p, "eta", "0.25")), "");
    EXPECT_EQ(p.eta, 0.25);
    EXPECT_EQ(testing::apply(p, setParameter(p, "max_steps", "1234")), "");
    EXPECT_EQ(p.maxSteps, 1234);
    EXPECT_EQ(testing::apply(p, setParameter(p, "seed", "18446744073709551615")), "");
    EXPECT_EQ(p.seed, 18446744073709551615ull);
    EXPECT_EQ(testing::apply(p, setParameter(p, "learner", "expected_sarsa")), "");
    EXPECT_EQ(p.learner, LearnerKind::ExpectedSarsa);
    EXPECT_EQ(testing::apply(p, setParameter(p, "protection", "false")), "");
    EXPECT_FALSE(p.protection);
    EXPECT_EQ(testing::apply(p, setParameter(p, "protection", "1")), "");
    EXPECT_TRUE(p.protection);
    EXPECT_EQ(testing::apply(p, setParameter(p, "encoding", "binned")), "");
    EXPECT_EQ(p.encoding, StateEncoding::Binned);
    EXPECT_EQ(testing::apply(p, setParameter(p, "tau_min", "0")), "");  // the paper taken literally
    EXPECT_EQ(p.tauMin, 0.0);
}

// A choice's name, as files and the GUI write it, reads back as the same value; another is refused.
TEST(ParamRegistry, EveryChoiceIsReadBackByItsName) {
    SimulationParams p;
    for (auto k :
         {LearnerKind::QLearning, LearnerKind::Sarsa, LearnerKind::ExpectedSarsa,
          LearnerKind::QLambda, LearnerKind::SarsaLambda, LearnerKind::LinearQ, LearnerKind::Dqn}) {
        EXPECT_EQ(testing::apply(p, setParameter(p, "learner", std::string(learnerName(k)))), "");
        EXPECT_EQ(p.learner, k);
    }
    for (auto k : {TraceKind::Replacing, TraceKind::Accumulating}) {
        EXPECT_EQ(testing::apply(p, setParameter(p, "traces", std::string(traceKindName(k)))), "");
        EXPECT_EQ(p.traces, k);
    }
    for (auto k : {PolicyKind::Learned, PolicyKind::Random, PolicyKind::LargestDistance}) {
        EXPECT_EQ(testing::apply(p, setParameter(p, "policy", std::string(policyName(k)))), "");
        EXPECT_EQ(p.policy, k);
    }
    for (auto k : {ExplorationKind::Boltzmann, ExplorationKind::EpsilonGreedy}) {
        EXPECT_EQ(
            testing::apply(p, setParameter(p, "exploration", std::string(explorationName(k)))), "");
        EXPECT_EQ(p.exploration, k);
    }
    for (auto e : {StateEncoding::Rank, StateEncoding::RankHealth, StateEncoding::Binned}) {
        EXPECT_EQ(testing::apply(p, setParameter(p, "encoding", std::string(encodingName(e)))), "");
        EXPECT_EQ(p.encoding, e);
    }
    const SimulationParams before = p;
    EXPECT_NE(testing::apply(p, setParameter(p, "policy", "greedy")), "");
    EXPECT_NE(testing::apply(p, setParameter(p, "exploration", "softmax")), "");
    EXPECT_NE(testing::apply(p, setParameter(p, "encoding", "ranks")), "");
    EXPECT_EQ(p, before);
}

TEST(ParamRegistry, BadValuesAreRefusedAndNameTheKey) {
    const struct {
        const char* key;
        const char* value;
    } bad[] = {
        {"eta", "0"},          {"eta", "1.5"},       {"eta", "-0.1"},   {"beta", "-0.1"},
        {"beta", "1.01"},      {"tau0", "0"},        {"tau0", "-1"},    {"tau_decay", "0"},
        {"tau_decay", "1.1"},  {"protect_mm", "-5"}, {"eta", "abc"},    {"eta", ""},
        {"eta", "nan"},        {"eta", "inf"},       {"eta", "0.5x"},   {"eta", " 0.5"},
        {"max_steps", "0"},    {"max_steps", "1.5"}, {"episodes", "0"}, {"sonar_rays", "16"},
        {"sonar_rays", "0"},   {"seed", "-1"},       {"seed", "1e3"},   {"learner", "td"},
        {"protection", "yes"}, {"physics_hz", "5"},  {"encoding", ""},  {"turn_deg", "0"},
    };
    const SimulationParams defaults;
    for (const auto& c : bad) {
        SimulationParams p;
        const auto problem = testing::apply(p, setParameter(p, c.key, c.value));
        ASSERT_FALSE(problem.empty()) << c.key << "=" << c.value;
        EXPECT_EQ(problem.rfind(std::string(c.key) + ": ", 0), 0u) << problem;
        EXPECT_EQ(p, defaults) << c.key << "=" << c.value;  // unchanged
    }
    SimulationParams p;
    const auto unknown = testing::apply(p, setParameter(p, "foo", "1"));
    ASSERT_FALSE(unknown.empty());
    EXPECT_NE(unknown.find("unknown parameter \"foo\""), std::string::npos);
}

TEST(ParamRegistry, BoundsAreInclusiveWhereTheyShouldBe) {
    SimulationParams p;
    EXPECT_EQ(testing::apply(p, setParameter(p, "eta", "1")), "");   // 0 < eta <= 1
    EXPECT_EQ(testing::apply(p, setParameter(p, "beta", "0")), "");  // 0 <= beta <= 1
    EXPECT_EQ(testing::apply(p, setParameter(p, "beta", "1")), "");
    EXPECT_EQ(testing::apply(p, setParameter(p, "protect_mm", "0")), "");
    EXPECT_EQ(findParameter("eta")->boundsText(), "(0, 1]");
    EXPECT_EQ(findParameter("beta")->boundsText(), "[0, 1]");
    EXPECT_EQ(findParameter("learner")->boundsText(),
              "{q_learning, sarsa, expected_sarsa, q_lambda, sarsa_lambda, linear_q, dqn}");
}

TEST(ParamRegistry, ParamsToJsonHasEveryKeyAndTheRewards) {
    const json j = paramsToJson(SimulationParams{});
    for (const auto& spec : parameterSpecs())
        EXPECT_TRUE(j.contains(spec.key)) << spec.key;
    EXPECT_EQ(j.at("eta"), 0.5);
    EXPECT_EQ(j.at("max_steps"), 1000);
    EXPECT_EQ(j.at("learner"), "q_learning");
    EXPECT_EQ(j.at("protection"), true);
    EXPECT_EQ(j.at("rewards").at("health").at("123"), json({0, 1, 5}));
    EXPECT_EQ(j.at("rewards").at("sub_health").at("231"), json({-1, 0, -3}));
    // And it reads back as a config.
    SimulationParams p;
    p.eta = 0.9;
    p.rewards.health[0][0] = 42.0;
    EXPECT_EQ(testing::apply(p, applyConfigJson(p, j)), "");
    EXPECT_EQ(p, SimulationParams{});
}

TEST(ParamRegistry, RewardsJsonRoundTrip) {
    RewardTables tables = RewardTables::paper();
    tables.subHealth[4][2] = -7.5;
    RewardTables back = RewardTables::paper();
    EXPECT_EQ(testing::apply(back, rewardsFromJson(rewardsToJson(tables), back)), "");
    EXPECT_EQ(back, tables);
    // Partial: absent rows keep their value.
    RewardTables partial = RewardTables::paper();
    EXPECT_EQ(
        testing::apply(partial, rewardsFromJson(json{{"health", {{"132", {9, 9, 9}}}}}, partial)),
        "");
    EXPECT_EQ(partial.health[1], (std::array<double, 3>{9, 9, 9}));
    EXPECT_EQ(partial.health[0], RewardTables::paper().health[0]);
    // Errors name the place, by JSON pointer within the rewards object.
    RewardTables t;
    EXPECT_EQ(testing::apply(t, rewardsFromJson(json{{"health", {{"111", {1, 2, 3}}}}}, t)),
              "/health/111: not a state (use 123, 132, 213, 231, 312, 321)");
    EXPECT_EQ(testing::apply(t, rewardsFromJson(json{{"health", {{"123", {1, 2}}}}}, t)),
              "/health/123: expected [L, R, F]");
    EXPECT_EQ(testing::apply(t, rewardsFromJson(json{{"sub_health", {{"123", {1, "x", 3}}}}}, t)),
              "/sub_health/123/1: expected a finite number");
    EXPECT_TRUE(!testing::apply(t, rewardsFromJson(json{{"healthy", json::object()}}, t)).empty());
}

TEST(ParamRegistry, ConfigJsonIsAppliedWholeOrNotAtAll) {
    SimulationParams p;
    const json good = {{"preset", "paper-literal"}, {"eta", 0.3}, {"max_steps", 50}};
    EXPECT_EQ(testing::apply(p, applyConfigJson(p, good)), "");
    EXPECT_EQ(p.eta, 0.3);
    EXPECT_EQ(p.maxSteps, 50);
    EXPECT_EQ(p.tauMin, 0.0);        // from the preset
    EXPECT_EQ(p.sonarNoiseMm, 0.0);  // from the preset

    const SimulationParams before = p;
    const json bad = {{"beta", 0.1}, {"eta", 1.5}};
    const auto problem = testing::apply(p, applyConfigJson(p, bad));
    ASSERT_FALSE(problem.empty());
    EXPECT_NE(problem.find("/eta"), std::string::npos) << problem;
    EXPECT_EQ(p, before);  // beta was not half-applied
    EXPECT_TRUE(!testing::apply(p, applyConfigJson(p, json::array())).empty());
    EXPECT_FALSE(testing::apply(p, applyConfigJson(p, json{{"preset", "nope"}})).empty());
    EXPECT_TRUE(!testing::apply(p, applyConfigJson(p, json{{"eta", json::array()}})).empty());
    EXPECT_FALSE(testing::apply(p, applyConfigJson(p, json{{"unknown_key", 1}})).empty());
    EXPECT_EQ(p, before);
}

TEST(ParamRegistry, ConfigFile) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("qnav-params-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "good.json") << R"({"eta": 0.4, "learner": "sarsa"})";
    std::ofstream(dir / "bad.json") << R"({"eta": 0.4,)";
    SimulationParams p;
    EXPECT_EQ(testing::apply(p, applyConfigFile(p, dir / "good.json")), "");
    EXPECT_EQ(p.eta, 0.4);
    EXPECT_EQ(p.learner, LearnerKind::Sarsa);
    const auto syntax = testing::apply(p, applyConfigFile(p, dir / "bad.json"));
    // Places are inside the file; the caller names the file (qnav-cli: "FILE: PLACE: ...").
    EXPECT_EQ(syntax.rfind("line 1, column 13: invalid JSON: ", 0), 0u) << syntax;
    EXPECT_EQ(p.eta, 0.4);  // unchanged
    EXPECT_EQ(testing::apply(p, applyConfigFile(p, dir / "missing.json")), "no such file");
    std::ofstream(dir / "huge.json") << R"({"eta": 1e400})";
    EXPECT_EQ(testing::apply(p, applyConfigFile(p, dir / "huge.json"))
                  .rfind("line 1, column 9: invalid JSON: number overflow", 0),
              0u);
    std::filesystem::remove_all(dir);
}

TEST(ParamRegistry, SetAssignments) {
    SimulationParams p;
    EXPECT_EQ(testing::apply(p, applySetting(p, "beta=0.75")), "");
    EXPECT_EQ(p.beta, 0.75);
    EXPECT_EQ(testing::apply(p, applySetting(p, "eta=0.5=1")).empty(),
              false);  // value "0.5=1" is no number
    for (const char* bad : {"eta", "=0.5", ""}) {
        const auto problem = testing::apply(p, applySetting(p, bad));
        ASSERT_FALSE(problem.empty()) << bad;
        EXPECT_NE(problem.find("key=value"), std::string::npos) << problem;
    }
    EXPECT_FALSE(testing::apply(p, applySetting(p, "foo=1")).empty());
    EXPECT_FALSE(testing::apply(p, applySetting(p, "eta=")).empty());
}

// Both programs layer their sources with layerParams: each over the last, in one order, and the
// first problem placed at the source that made it.
TEST(ParamSources, LayersEachSourceOverTheLastAndPlacesTheFirstProblem) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("qnav-layers-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "config.json") << R"({"tau_min": 0.2, "eta": 0.4, "beta": 0.3})";
    ParamLayers layers;
    layers.preset = "paper-literal";  // tau_min 0, noise 0
    layers.configFile = dir / "config.json";
    layers.settings = {"eta=0.6", "eta=0.7"};
    layers.maxSteps = 250;
    layers.episodes = 4;
    layers.seed = "9";
    const auto layered = layerParams(layers);
    ASSERT_TRUE(layered.ok()) << layered.errorText();
    EXPECT_EQ(layered->sonarNoiseMm, 0.0);  // the preset's, untouched since
    EXPECT_EQ(layered->tauMin, 0.2);        // the config over the preset
    EXPECT_EQ(layered->beta, 0.3);
    EXPECT_EQ(layered->eta, 0.7);  // each --set over the config and the last one last
    EXPECT_EQ(layered->maxSteps, 250);
    EXPECT_EQ(layered->episodes, 4);
    EXPECT_EQ(layered->seed, 9u);
    // Nothing given: the defaults.
    const auto plain = layerParams({});
    ASSERT_TRUE(plain.ok());
    EXPECT_EQ(*plain, SimulationParams{});
    // The first problem, placed at its source.
    const auto placed = [&](ParamLayers bad) { return layerParams(bad).errorText(); };
    ParamLayers bad = layers;
    bad.preset = "nope";
    EXPECT_EQ(placed(bad).rfind("--preset: ", 0), 0u) << placed(bad);
    bad = layers;
    bad.settings = {"eta=7"};
    EXPECT_EQ(placed(bad).rfind("--set: eta: ", 0), 0u) << placed(bad);
    bad = layers;
    bad.episodes = 0;
    EXPECT_EQ(placed(bad).rfind("--episodes: episodes: ", 0), 0u) << placed(bad);
    bad = layers;
    bad.seed = "-3";
    EXPECT_EQ(placed(bad).rfind("--seed: seed: ", 0), 0u) << placed(bad);
    bad = layers;
    bad.configFile = dir / "missing.json";
    EXPECT_EQ(placed(bad), (dir / "missing.json").string() + ": no such file");
    bad = layers;
    bad.settings = {"tau_min=1"};  // above tau0: each key fine, together not
    EXPECT_FALSE(placed(bad).empty());
    EXPECT_NE(placed(bad).find("tau"), std::string::npos) << placed(bad);
    std::filesystem::remove_all(dir);
}

TEST(ParamRegistry, ConsistencyChecks) {
    SimulationParams p;
    EXPECT_EQ(testing::apply(p, checkParamsConsistent(p)), "");
    p.tauMin = 1.0;  // above tau0 = 0.9
    EXPECT_FALSE(testing::apply(p, checkParamsConsistent(p)).empty());
    p = SimulationParams{};
    p.encoding = StateEncoding::Binned;
    p.farMm = 200.0;  // below subhealth_mm
    EXPECT_FALSE(testing::apply(p, checkParamsConsistent(p)).empty());
}

TEST(ParamRegistry, EveryPresetApplies) {
    EXPECT_NE(findPreset("default"), nullptr);
    EXPECT_NE(findPreset("paper"), nullptr);
    EXPECT_NE(findPreset("paper-literal"), nullptr);
    std::set<std::string> names;
    for (const auto& preset : presets()) {
        EXPECT_TRUE(names.insert(preset.name).second) << preset.name;
        SimulationParams p;
        EXPECT_EQ(testing::apply(p, applyPreset(p, preset.name)), "") << preset.name;
        EXPECT_EQ(testing::apply(p, checkParamsConsistent(p)), "") << preset.name;
    }
    SimulationParams p;
    EXPECT_EQ(testing::apply(p, applyPreset(p, "default")), "");
    EXPECT_EQ(p, SimulationParams{});
    EXPECT_EQ(testing::apply(p, applyPreset(p, "paper")), "");
    EXPECT_EQ(p.tau0, 0.9);
    EXPECT_EQ(p.protectMm, 170.0);
    EXPECT_EQ(p.subHealthMm, 300.0);
    EXPECT_EQ(p.forwardMm, 100.0);
    EXPECT_EQ(p.turnDeg, 15.0);
    EXPECT_EQ(testing::apply(p, applyPreset(p, "paper-literal")), "");
    EXPECT_EQ(p.tauMin, 0.0);
    EXPECT_EQ(p.sonarNoiseMm, 0.0);
    EXPECT_FALSE(testing::apply(p, applyPreset(p, "no-such-preset")).empty());
}

TEST(ParamRegistry, ChangedKeysListTheEditedKeysOfOneTiming) {
    const SimulationParams applied;
    SimulationParams edited;
    edited.eta = 0.3;  // now
    EXPECT_TRUE(changedKeys(applied, edited, ParamTiming::AfterReset).empty());
    edited.seed = 99;
    edited.physicsHz = 120;
    const auto afterReset = changedKeys(applied, edited, ParamTiming::AfterReset);
    ASSERT_EQ(afterReset.size(), 1u);
    EXPECT_EQ(afterReset[0]->key, "seed");
    const auto nextEpisode = changedKeys(applied, edited, ParamTiming::NextEpisode);
    ASSERT_EQ(nextEpisode.size(), 1u);
    EXPECT_EQ(nextEpisode[0]->key, "physics_hz");
    EXPECT_TRUE(changedKeys(edited, edited, ParamTiming::AfterReset).empty());
}

TEST(ParamRegistry, EveryKeyHasANameARangeInWordsAndADigitCount) {
    for (const ParamSpec& spec : parameterSpecs()) {
        EXPECT_FALSE(spec.displayName.empty()) << spec.key;
        EXPECT_NE(spec.displayName, spec.key) << spec.key;
        EXPECT_FALSE(spec.rangeText().empty()) << spec.key;
        EXPECT_EQ(spec.rangeText().find("e+"), std::string::npos) << spec.key;
        EXPECT_GE(spec.decimals, 0) << spec.key;
    }
    EXPECT_EQ(findParameter("eta")->rangeText(), "above 0, up to 1");
    EXPECT_EQ(findParameter("sonar_rays")->rangeText(), "a whole number from 1 to 15");
    EXPECT_EQ(timingText(findParameter("seed")->timing), "after Reset learning");
}

}  // namespace
}  // namespace qnav
