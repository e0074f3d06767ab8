// qnav-cli params and presets as a user runs them: the listings name every entry of the core's
// own lists (the parameter registry, the presets) with what it holds, the Markdown form says the
// same as the text, and every listed preset is one that run accepts.
#include "tests/app/cli/CliProcess.h"

#include "core/config/ParamRegistry.h"
#include "core/config/Presets.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace qnav {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using testing::readFile;
using testing::shellQuoted;

constexpr char kSuiteTag[] = "listingscli";

class ListingsCliTest : public testing::CliProcessTest<kSuiteTag> {};

std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

/// One parameter as a listing shows it.
struct Listed {
    std::string key, value, unit, bounds, description;
};

/// `qnav-cli params`: "key = value[ unit]  bounds", then "    description".
std::vector<Listed> parseTextListing(const std::string& text) {
    std::vector<Listed> listed;
    for (const std::string& line : linesOf(text)) {
        if (startsWith(line, "    ")) {
            EXPECT_FALSE(listed.empty()) << line;
            if (!listed.empty())
                listed.back().description = line.substr(4);
            continue;
        }
        Listed entry;
        const auto equals = line.find(" = ");
        const auto gap = line.find("  ");
        EXPECT_NE(equals, std::string::npos) << line;
        EXPECT_NE(gap, std::string::npos) << line;
        if (equals == std::string::npos || gap == std::string::npos || gap < equals)
            continue;
        entry.key = line.substr(0, equals);
        const std::string valueAndUnit = line.substr(equals + 3, gap - equals - 3);
        const auto space = valueAndUnit.find(' ');
        entry.value = valueAndUnit.substr(0, space);
        entry.unit = space == std::string::npos ? "" : valueAndUnit.substr(space + 1);
        entry.bounds = line.substr(gap + 2);
        listed.push_back(entry);
    }
    return listed;
}

/// The cells of a Markdown table row "| a | b |", trimmed; a cell holding "|" would split.
std::vector<std::string> cellsOf(const std::string& row) {
    std::vector<std::string> cells;
    if (row.size() < 2 || row.front() != '|' || row.back() != '|')
        return cells;
    std::istringstream in(row.substr(1, row.size() - 2));
    for (std::string cell; std::getline(in, cell, '|');) {
        const auto first = cell.find_first_not_of(' ');
        const auto last = cell.find_last_not_of(' ');
        cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    }
    return cells;
}

/// `qnav-cli params --markdown`: a header, a rule, then one row per key.
std::vector<Listed> parseMarkdownListing(const std::string& text) {
    const auto lines = linesOf(text);
    EXPECT_GE(lines.size(), 2u);
    if (lines.size() < 2)
        return {};
    EXPECT_EQ(lines[0], "| key | default | unit | range | meaning |");
    EXPECT_EQ(lines[1], "|---|---|---|---|---|");
    std::vector<Listed> listed;
    for (std::size_t i = 2; i < lines.size(); ++i) {
        const auto cells = cellsOf(lines[i]);
        EXPECT_EQ(cells.size(), 5u) << lines[i];
        if (cells.size() != 5)
            continue;
        EXPECT_TRUE(cells[0].size() > 2 && cells[0].front() == '`' && cells[0].back() == '`')
            << lines[i];
        listed.push_back(
            {cells[0].substr(1, cells[0].size() - 2), cells[1], cells[2], cells[3], cells[4]});
    }
    return listed;
}

TEST_F(ListingsCliTest, ParamsListsEveryRegistryKeyWithItsDefaultUnitAndRange) {
    const auto r = cli("params");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto listed = parseTextListing(r.out);
    const auto& specs = parameterSpecs();
    ASSERT_EQ(listed.size(), specs.size()) << r.out;
    const SimulationParams defaults;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        SCOPED_TRACE(specs[i].key);
        EXPECT_EQ(listed[i].key, specs[i].key);  // in the registry's order
        EXPECT_EQ(listed[i].value, specs[i].get(defaults));
        EXPECT_EQ(listed[i].unit, specs[i].unit);
        EXPECT_EQ(listed[i].bounds, specs[i].boundsText());
        EXPECT_EQ(listed[i].description, specs[i].description);
    }
}

TEST_F(ListingsCliTest, TheListedDefaultsAreWhatARunUses) {
    const auto listing = cli("params");
    ASSERT_EQ(listing.status, 0);
    const fs::path dir = fresh("defaults");
    // The step limit is the one key given: a default-length run is not needed to read the rest.
    const auto run = cli("run --maze spiral --steps 20 --out " + shellQuoted(dir.string()));
    ASSERT_EQ(run.status, 0) << run.err;
    const json params = json::parse(readFile(dir / "summary.json")).at("params");
    for (const auto& entry : parseTextListing(listing.out)) {
        SCOPED_TRACE(entry.key);
        ASSERT_TRUE(params.contains(entry.key));
        if (entry.key == "max_steps")
            continue;
        // The run's value read back through the key, as --set would read the listed text.
        const ParamSpec* spec = findParameter(entry.key);
        ASSERT_NE(spec, nullptr);
        const auto fromListing = setParameter(SimulationParams{}, entry.key, entry.value);
        ASSERT_TRUE(fromListing.ok()) << fromListing.errorText();
        EXPECT_EQ(spec->toJson(*fromListing), params.at(entry.key));
    }
    EXPECT_EQ(params.at("max_steps"), 20);
}

TEST_F(ListingsCliTest, ParamsMarkdownSaysWhatTheTextSays) {
    const auto text = cli("params");
    const auto markdown = cli("params --markdown");
    ASSERT_EQ(text.status, 0);
    ASSERT_EQ(markdown.status, 0) << markdown.err;
    const auto fromText = parseTextListing(text.out);
    const auto fromMarkdown = parseMarkdownListing(markdown.out);
    ASSERT_EQ(fromMarkdown.size(), parameterSpecs().size()) << markdown.out;
    ASSERT_EQ(fromMarkdown.size(), fromText.size());
    for (std::size_t i = 0; i < fromText.size(); ++i) {
        SCOPED_TRACE(fromText[i].key);
        EXPECT_EQ(fromMarkdown[i].key, fromText[i].key);
        EXPECT_EQ(fromMarkdown[i].value, fromText[i].value);
        EXPECT_EQ(fromMarkdown[i].unit, fromText[i].unit);
        EXPECT_EQ(fromMarkdown[i].bounds, fromText[i].bounds);
        EXPECT_EQ(fromMarkdown[i].description, fromText[i].description);
    }
}

/// `qnav-cli presets`: "name: title", "    description", and "    sets: k=v ..." when it sets any.
struct ListedPreset {
    std::string name, title, description, sets;
};

std::vector<ListedPreset> parsePresetListing(const std::string& text) {
    std::vector<ListedPreset> listed;
    for (const std::string& line : linesOf(text)) {
        if (startsWith(line, "    sets:")) {
            EXPECT_FALSE(listed.empty());
            if (!listed.empty())
                listed.back().sets = line.substr(9);
        } else if (startsWith(line, "    ")) {
            EXPECT_FALSE(listed.empty());
            if (!listed.empty())
                listed.back().description = line.substr(4);
        } else {
            const auto colon = line.find(": ");
            EXPECT_NE(colon, std::string::npos) << line;
            if (colon != std::string::npos)
                listed.push_back({line.substr(0, colon), line.substr(colon + 2), "", ""});
        }
    }
    return listed;
}

// docs/parameters.md holds the table `params --markdown` prints, line for line: a key added to
// the registry and not to the page fails here.
TEST_F(ListingsCliTest, TheParametersPageHoldsTheListedTable) {
    const auto markdown = cli("params --markdown");
    ASSERT_EQ(markdown.status, 0) << markdown.err;
    const std::string page =
        readFile(fs::path(QNAV_MAZE_DIR).parent_path() / "docs" / "parameters.md");
    std::vector<std::string> pageTable;
    for (const std::string& line : linesOf(page))
        if (startsWith(line, "|"))
            pageTable.push_back(line);
    EXPECT_EQ(pageTable, linesOf(markdown.out));
}

TEST_F(ListingsCliTest, PresetsListsEveryPresetWithWhatItSets) {
    const auto r = cli("presets");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto listed = parsePresetListing(r.out);
    ASSERT_EQ(listed.size(), presets().size()) << r.out;
    for (std::size_t i = 0; i < listed.size(); ++i) {
        const Preset& preset = presets()[i];
        SCOPED_TRACE(preset.name);
        EXPECT_EQ(listed[i].name, preset.name);
        EXPECT_EQ(listed[i].title, preset.title);
        EXPECT_EQ(listed[i].description, preset.description);
        std::string sets;
        for (const auto& [key, value] : preset.settings)
            sets += " " + key + "=" + value;
        EXPECT_EQ(listed[i].sets, sets);
    }
}

TEST_F(ListingsCliTest, EveryListedPresetIsAcceptedByRunAndSetsItsParameters) {
    const auto r = cli("presets");
    ASSERT_EQ(r.status, 0);
    const auto listed = parsePresetListing(r.out);
    ASSERT_FALSE(listed.empty());
    SimulationParams shortRun;
    shortRun.maxSteps = 15;
    for (const auto& preset : listed) {
        SCOPED_TRACE(preset.name);
        const fs::path dir = fresh("preset-" + preset.name);
        const auto run = cli("run --maze spiral --preset " + shellQuoted(preset.name) +
                             " --steps 15 --out " + shellQuoted(dir.string()));
        ASSERT_EQ(run.status, 0) << run.err;
        // The run's parameters are the defaults with the listed settings, read as --set reads
        // them, and nothing else changed.
        SimulationParams expected = shortRun;
        std::istringstream settings(preset.sets);
        for (std::string setting; settings >> setting;) {
            const auto equals = setting.find('=');
            ASSERT_NE(equals, std::string::npos) << setting;
            auto set =
                setParameter(expected, setting.substr(0, equals), setting.substr(equals + 1));
            ASSERT_TRUE(set.ok()) << set.errorText();
            expected = *set;
        }
        EXPECT_EQ(json::parse(readFile(dir / "summary.json")).at("params"), paramsToJson(expected));
    }
}

TEST_F(ListingsCliTest, AnUnknownPresetExitsTwoNamingItAndTheKnownOnes) {
    const fs::path dir = fresh("unknown");
    const auto r =
        cli("run --maze spiral --preset papr --steps 15 --out " + shellQuoted(dir.string()));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind("qnav-cli: error: --preset: unknown preset or scenario \"papr\" ", 0), 0u)
        << r.err;
    for (const auto& preset : presets())
        EXPECT_NE(r.err.find(preset.name), std::string::npos) << preset.name;
    EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace qnav
