// The experiment file: maze, parameters and Q-table back as they were saved, and every bad file
// an error with its place (the fuzzers found a number too large and a "format" that is not a
// string making the reader throw).
#include "core/formats/ExperimentFile.h"

#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <string>

namespace qnav {
namespace {

Experiment sampleExperiment() {
    Experiment experiment{testing::bundledMaze(), SimulationParams{}, QTable(6), std::nullopt, {}};
    experiment.params.eta = 0.3;
    experiment.params.rewards.health[2][1] = 4.5;
    experiment.qTable->setValue(2, Action::Right, 0.1 + 0.2);
    return experiment;
}

TEST(ExperimentFile, RoundTripsMazeParametersAndQTable) {
    const Experiment saved = sampleExperiment();
    const auto loaded = experimentFromJson(experimentToJson(saved));
    ASSERT_TRUE(loaded.ok()) << loaded.errorText();
    EXPECT_EQ(loaded->maze, saved.maze);
    EXPECT_EQ(loaded->params, saved.params);
    ASSERT_TRUE(loaded->qTable.has_value());
    EXPECT_EQ(*loaded->qTable, *saved.qTable);
}

TEST(ExperimentFile, BadFilesArePlacedNeverThrown) {
    const std::string good = experimentToJson(sampleExperiment());
    auto replaced = [&good](const std::string& from, const std::string& to) {
        std::string text = good;
        text.replace(text.find(from), from.size(), to);
        return text;
    };
    const struct {
        std::string text;
        std::string errorStart;
    } cases[] = {
        {R"({"format": 1})", "/format: expected \"qnav-experiment\""},
        {"[]", "/format: expected \"qnav-experiment\""},
        {R"({"format": "qnav-experiment"})", "/maze: missing"},
        {replaced("\"eta\": 0.3", "\"eta\": 7"), "/params/eta: value 7 is outside (0, 1]"},
        {replaced("\"eta\": 0.3", "\"eta\": 1e400"), "line "},
        {replaced("\"eta\": 0.3", "\"eta\": \"fast\""), "/params/eta: expected a finite number"},
        {replaced("\"format\": \"qnav-qtable\"", "\"format\": 2"), "/q_table/format: expected"},
        {replaced("\"format\": \"qnav-maze\"", "\"format\": \"maze\""), "/maze/format: expected"},
        {good.substr(0, good.size() / 2), "line "},
    };
    for (const auto& c : cases) {
        const auto result = experimentFromJson(c.text);
        EXPECT_FALSE(result.ok()) << c.errorStart;
        EXPECT_EQ(result.errorText().rfind(c.errorStart, 0), 0u) << result.errorText();
    }
}

TEST(ExperimentFile, AMissingFileIsAnError) {
    EXPECT_EQ(loadExperimentFile("/nonexistent/qnav.json").errorText(), "no such file");
}

}  // namespace
}  // namespace qnav
