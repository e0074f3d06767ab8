// qnav-cli run --config FILE as a user runs it: the file's values reach the run's summary.json,
// the sources layer as documented (defaults, --preset, --config, each --set, then --steps,
// --episodes and --seed), and a bad file exits 2 naming the file and the place before any output.
#include "tests/app/cli/CliProcess.h"

#include "core/config/Presets.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace qnav {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using testing::lineColumnOf;
using testing::readFile;
using testing::shellQuoted;
using testing::writeFile;

constexpr char kSuiteTag[] = "configcli";

class ConfigCliTest : public testing::CliProcessTest<kSuiteTag> {
  protected:
    /// A fresh config file holding `text`.
    static fs::path configFile(const std::string& text) {
        const fs::path file = fresh("config").replace_extension(".json");
        writeFile(file, text);
        return file;
    }
    /// summary.json's "params" of `run --maze spiral OPTIONS`, which must succeed (OPTIONS keep
    /// it short: --steps, or max_steps in a layer).
    static json runParams(const std::string& options) {
        const fs::path dir = fresh("run");
        const auto r = cli("run --maze spiral " + options + " --out " + shellQuoted(dir.string()));
        EXPECT_EQ(r.status, 0) << options << "\n" << r.err;
        return r.status == 0 ? json::parse(readFile(dir / "summary.json")).at("params") : json();
    }
    /// The value `preset` sets `key` to, as text.
    static std::string presetValue(const std::string& preset, const std::string& key) {
        for (const auto& [k, v] : findPreset(preset)->settings)
            if (k == key)
                return v;
        ADD_FAILURE() << preset << " does not set " << key;
        return "";
    }
};

TEST_F(ConfigCliTest, AConfigFileChangesTheRun) {
    const fs::path config = configFile(R"({
  "eta": 0.3,
  "beta": 0.4,
  "learner": "sarsa",
  "protection": false,
  "rewards": { "health": { "123": [1, 2, 3] } }
})");
    const json params = runParams("--steps 15 --config " + shellQuoted(config.string()));
    EXPECT_EQ(params.at("eta"), 0.3);
    EXPECT_EQ(params.at("beta"), 0.4);
    EXPECT_EQ(params.at("learner"), "sarsa");
    EXPECT_EQ(params.at("protection"), false);
    EXPECT_EQ(params.at("rewards").at("health").at("123"), json({1.0, 2.0, 3.0}));
    // The rows the file leaves out keep their values.
    const json defaults = runParams("--steps 15");
    EXPECT_EQ(params.at("rewards").at("health").at("132"),
              defaults.at("rewards").at("health").at("132"));
    EXPECT_EQ(params.at("rewards").at("sub_health"), defaults.at("rewards").at("sub_health"));
    EXPECT_NE(params.at("eta"), defaults.at("eta"));
}

TEST_F(ConfigCliTest, SetAfterTheConfigOverridesIt) {
    const fs::path config = configFile(R"({"eta": 0.3, "beta": 0.4})");
    const json params =
        runParams("--steps 15 --config " + shellQuoted(config.string()) + " --set eta=0.7");
    EXPECT_EQ(params.at("eta"), 0.7);
    EXPECT_EQ(params.at("beta"), 0.4);  // the config's, where --set says nothing
    // The order is the layers', not the command line's: --set before --config still wins.
    EXPECT_EQ(
        runParams("--steps 15 --set eta=0.7 --config " + shellQuoted(config.string())).at("eta"),
        0.7);
}

TEST_F(ConfigCliTest, SourcesLayerAsDocumented) {
    // Each key is given by the layers up to its own: the defaults, then --preset paper-literal,
    // then the config, then --set, then --steps, --episodes and --seed over all of them.
    const json defaults = runParams("--steps 15");
    const double literalNoise = std::stod(presetValue("paper-literal", "sonar_noise_mm"));
    const double literalTauMin = std::stod(presetValue("paper-literal", "tau_min"));
    // Else the preset would show nothing over the defaults, or the config nothing over it.
    ASSERT_NE(defaults.at("sonar_noise_mm"), literalNoise);
    ASSERT_NE(literalTauMin, 0.3);
    const fs::path config = configFile(R"({
  "tau_min": 0.3, "subhealth_mm": 280, "protect_mm": 150,
  "max_steps": 40, "episodes": 3, "seed": 5
})");
    const std::string layers = "--preset paper-literal --config " + shellQuoted(config.string()) +
                               " --set protect_mm=160 --set max_steps=30 --set episodes=4"
                               " --set seed=6";
    const json all = runParams(layers + " --steps 20 --episodes 2 --seed 9");
    EXPECT_EQ(all.at("eta"), defaults.at("eta"));       // the defaults only
    EXPECT_EQ(all.at("sonar_noise_mm"), literalNoise);  // the preset over the defaults
    EXPECT_EQ(all.at("tau_min"), 0.3);                  // the config over the preset
    EXPECT_EQ(all.at("subhealth_mm"), 280);             // the config over the defaults
    EXPECT_EQ(all.at("protect_mm"), 160);               // --set over the config
    EXPECT_EQ(all.at("max_steps"), 20);                 // --steps over --set
    EXPECT_EQ(all.at("episodes"), 2);                   // --episodes over --set
    EXPECT_EQ(all.at("seed"), 9);                       // --seed over --set
    // Without the options over them, --set's values stand; without --set, the config's.
    const json set = runParams(layers);
    EXPECT_EQ(set.at("protect_mm"), 160);
    EXPECT_EQ(set.at("max_steps"), 30);
    EXPECT_EQ(set.at("episodes"), 4);
    EXPECT_EQ(set.at("seed"), 6);
    const fs::path dir = fresh("config-only");
    ASSERT_EQ(cli("run --maze spiral --preset paper-literal --config " +
                  shellQuoted(config.string()) + " --out " + shellQuoted(dir.string()))
                  .status,
              0);
    const json configured = json::parse(readFile(dir / "summary.json")).at("params");
    EXPECT_EQ(configured.at("protect_mm"), 150);
    EXPECT_EQ(configured.at("max_steps"), 40);
    EXPECT_EQ(configured.at("episodes"), 3);
    EXPECT_EQ(configured.at("seed"), 5);
    EXPECT_EQ(configured.at("tau_min"), 0.3);
    EXPECT_EQ(configured.at("sonar_noise_mm"), literalNoise);
}

TEST_F(ConfigCliTest, TheConfigsOwnPresetLiesOverThePresetOptionAndUnderTheConfigsKeys) {
    ASSERT_EQ(runParams("--steps 15 --preset epsilon-greedy").at("exploration"), "epsilon_greedy");
    // "preset" is read first wherever it stands in the file; the file's keys lie over it.
    const fs::path config = configFile(R"({"tau_min": 0.3, "preset": "paper-literal"})");
    const json params =
        runParams("--steps 15 --preset epsilon-greedy --config " + shellQuoted(config.string()));
    // paper-literal's exploration over epsilon-greedy's
    EXPECT_EQ(params.at("exploration"), presetValue("paper-literal", "exploration"));
    EXPECT_EQ(params.at("sonar_noise_mm"),
              std::stod(presetValue("paper-literal", "sonar_noise_mm")));
    EXPECT_EQ(params.at("tau_min"), 0.3);  // the file's key over its preset's 0
}

TEST_F(ConfigCliTest, ABadConfigExitsTwoNamingTheFileAndThePlaceAndWritesNothing) {
    const std::string missingComma = "{\n  \"eta\": 0.4\n  \"beta\": 0.2\n}\n";
    const struct {
        std::string text;
        std::string placeAndMessage;  ///< after "FILE: "
    } cases[] = {
        {R"({"etta": 0.5})", "/etta: unknown parameter \"etta\""},
        {R"({"eta": 0.3, "Beta": 0.4})", "/Beta: unknown parameter \"Beta\""},
        {R"({"eta": "fast"})", "/eta: expected a finite number, got \"fast\""},
        {R"({"eta": [0.5]})", "/eta: expected a number or a string, found [0.5]"},
        {R"({"episodes": 2.5})", "/episodes: expected a whole number, got \"2.5\""},
        {R"({"protection": "maybe"})", "/protection: expected 0 or 1 (or true/false)"},
        {R"({"learner": "deep"})", "/learner: "},
        {R"({"preset": "papr"})", "/preset: unknown preset \"papr\""},
        {R"({"rewards": [1, 2, 3]})", "/rewards: expected an object"},
        {R"({"rewards": {"health": {"123": [1, "x", 3]}}})", "/rewards/health/123/1: "},
        {"[0.3, 0.4]", "the top level must be a JSON object"},
        // A syntax error is placed at the last character of the token that could not come there.
        {missingComma, lineColumnOf(missingComma, missingComma.find("\"beta\"") + 5) + ": "},
        {"", "line 1, column 1: "},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.text);
        const fs::path config = configFile(c.text);
        const std::string expected =
            "qnav-cli: error: " + config.string() + ": " + c.placeAndMessage;
        for (const std::string command : {"run --seed 1", "batch --seeds 1..2"}) {
            SCOPED_TRACE(command);
            const fs::path out = fresh("out");
            const auto r =
                cli(command + " --maze spiral --steps 15 --config " + shellQuoted(config.string()) +
                    " --out " + shellQuoted(out.string()));
            EXPECT_EQ(r.status, 2);
            EXPECT_EQ(r.err.rfind(expected, 0), 0u) << "expected: " << expected << "\n" << r.err;
            EXPECT_EQ(r.out, "");
            EXPECT_FALSE(fs::exists(out));  // not even an empty folder
        }
    }
}

TEST_F(ConfigCliTest, AnUnknownKeyPointsAtTheListOfKeys) {
    const fs::path config = configFile(R"({"etta": 0.5})");
    for (const std::string& source :
         {"--config " + shellQuoted(config.string()), std::string("--set etta=1")}) {
        SCOPED_TRACE(source);
        const auto r =
            cli("run --maze spiral " + source + " --out " + shellQuoted(fresh("out").string()));
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("unknown parameter \"etta\" (see qnav-cli params for the list)"),
                  std::string::npos)
            << r.err;
    }
    // That is where the keys are: every command's --help only points there.
    const auto help = cli("run --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("see qnav-cli params"), std::string::npos) << help.out;
    EXPECT_EQ(help.out.find("tau_decay"), std::string::npos) << help.out;
}

}  // namespace
}  // namespace qnav
