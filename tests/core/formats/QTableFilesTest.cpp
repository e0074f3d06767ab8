// The Q-table's files, CSV and JSON, read and written in one place: round trips to the bit, and
// every bad file an error with its place, never an exception.
#include "core/formats/QTableFiles.h"

#include "tests/support/Files.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <string>

#include <unistd.h>

namespace qnav {
namespace {

const StateEncoder kRank(StateEncoding::Rank, 300.0, 1000.0);

QTable sampleTable() {
    QTable table(6);
    table.setValue(0, Action::Left, 0.1 + 0.2);  // not a short decimal: written in full
    table.setValue(3, Action::Forward, -7.25);
    table.setValue(5, Action::Right, 1e-300);
    return table;
}

TEST(QTableFiles, CsvAndJsonRoundTripToTheBit) {
    const QTable table = sampleTable();
    const auto fromCsv = qTableFromCsv(qTableCsv(table, kRank), kRank);
    ASSERT_TRUE(fromCsv.ok()) << fromCsv.errorText();
    EXPECT_EQ(*fromCsv, table);
    const auto fromJson = qTableFromJsonText(qTableToJson(table, kRank).dump(2), kRank);
    ASSERT_TRUE(fromJson.ok()) << fromJson.errorText();
    EXPECT_EQ(*fromJson, table);
}

TEST(QTableFiles, ATableOfTheOld27StateBinnedEncodingIsRefusedWithItsPlace) {
    // Before binned kept the rank order of tied levels, its rows were labelled by levels alone.
    std::string old = "state,L,R,F\n";
    for (const char* levels : {"nnn", "nnm", "nnf"})
        old += std::string(levels) + ",0,0,0\n";
    const StateEncoder binned(StateEncoding::Binned, 300.0, 1000.0);
    const auto loaded = qTableFromCsv(old, binned);
    ASSERT_FALSE(loaded.ok());
    EXPECT_NE(loaded.errorText().find("nnn"), std::string::npos) << loaded.errorText();
    EXPECT_NE(loaded.errorText().find("line 2"), std::string::npos) << loaded.errorText();
}

TEST(QTableFiles, ColumnNamesAndStatesJsonFollowTheEncoder) {
    EXPECT_EQ(qColumnName(kRank, 1, Action::Forward), "Q_132_F");
    const auto states = qTableStatesJson(sampleTable(), kRank);
    EXPECT_EQ(states.size(), 6u);
    EXPECT_EQ(states.at("231").at(2), -7.25);
}

TEST(QTableFiles, BadJsonIsPlacedNeverThrown) {
    const struct {
        const char* text;
        const char* error;
    } cases[] = {
        {R"({"format": 1})", "/format: expected \"qnav-qtable\""},
        {R"([1, 2])", "expected a JSON object"},
        {R"({"format": "qnav-qtable", "encoding": 7})",
         "/encoding: expected the name of an encoding"},
        {R"({"format": "qnav-qtable", "encoding": "binned", "states": {}})",
         "/encoding: the table is for \"binned\", the run uses \"rank\""},
        {R"({"format": "qnav-qtable", "states": []})", "/states: expected an object"},
        {R"({"format": "qnav-qtable", "states": {"999": [1, 2, 3]}})",
         "/states/999: not a state of the rank encoding"},
        {R"({"format": "qnav-qtable", "states": {"123": [1, "x", 3]}})",
         "/states/123/1: expected a finite number"},
        {R"({"format": "qnav-qtable", "states": {"123": [1, 2, 3]}})",
         "/states: state 132 is missing"},
        {R"({"format": "qnav-qtable", "version": 99, "states": {}})",
         "/version: expected 1 (a newer QNav wrote this table?)"},
        {R"({"format": "qnav-qtable", "states": {"123": [1, 2, 3], "123": [4, 5, 6]}})",
         "/states/123: this key comes twice in its object; a file names each key once"},
        {"{\"format\": \"qnav-qtable\",\n \"states\": {\"123\": [1e400, 0, 0]}}",
         "line 2, column 21: invalid JSON: number overflow parsing '1e400'"},
    };
    for (const auto& c : cases) {
        const auto result = qTableFromJsonText(c.text, kRank);
        EXPECT_FALSE(result.ok()) << c.text;
        EXPECT_EQ(result.errorText(), c.error) << c.text;
    }
}

TEST(QTableFiles, BadCsvIsPlacedByLineAndColumn) {
    EXPECT_EQ(qTableFromCsv("", kRank).errorText(), "line 1: the file is empty");
    EXPECT_EQ(qTableFromCsv("s,a,b\n", kRank).errorText(),
              "line 1: expected the header state,L,R,F");
    EXPECT_EQ(qTableFromCsv("state,L,R,F\n123,1,2\n", kRank).errorText(),
              "line 2: expected 4 fields (state,L,R,F)");
    EXPECT_EQ(qTableFromCsv("state,L,R,F\n123,1,nan,2\n", kRank).errorText(),
              "line 2, column 3: expected a finite number");
    EXPECT_EQ(qTableFromCsv("state,L,R,F\n123,1,2,3\n", kRank).errorText(), "state 132 is missing");
    EXPECT_EQ(qTableFromCsv("state,L,R,F\n123,1,2,3\n132,0,0,0\n\n123,4,5,6\n", kRank).errorText(),
              "line 5: state 123 again (it was on line 2); a table has one row a state");
}

TEST(QTableFiles, AFileIsReadByItsSuffixUpToItsLimit) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("qnav-qtable-files-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const QTable table = sampleTable();
    testing::writeFile(dir / "q.csv", qTableCsv(table, kRank));
    testing::writeFile(dir / "q.JSON", qTableToJson(table, kRank).dump(2));
    for (const char* name : {"q.csv", "q.JSON"}) {
        const auto read = loadQTableFile(dir / name, kRank);
        ASSERT_TRUE(read.ok()) << name << ": " << read.errorText();
        EXPECT_EQ(*read, table) << name;
    }
    // CSV text in a .json file is read as JSON, and says so at its place.
    testing::writeFile(dir / "csv.json", qTableCsv(table, kRank));
    const auto misnamed = loadQTableFile(dir / "csv.json", kRank);
    ASSERT_FALSE(misnamed.ok());
    EXPECT_EQ(misnamed.firstError()->place, "line 1, column 1");
    // One byte past the limit is no Q-table, and is not read further.
    testing::writeFile(dir / "big.csv", std::string(kMaxQTableFileBytes + 1, 'x'));
    const auto big = loadQTableFile(dir / "big.csv", kRank);
    ASSERT_FALSE(big.ok());
    EXPECT_NE(big.errorText().find("larger than 1 MiB"), std::string::npos) << big.errorText();
    const auto missing = loadQTableFile(dir / "none.csv", kRank);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.errorText(), "no such file");
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace qnav
