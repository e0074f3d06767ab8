// Opt-in: a real collection of micromouse text mazes (for example a clone of a public maze-file
// collection), named by the environment variable QNAV_MAZEFILES_DIR. Every .txt file in it
// converts with `qnav-cli convert` to a maze that `qnav-cli validate` accepts, with exactly the
// source's walls (read independently of the importer) and the importer's maze in this process.
// Without the variable the test reports itself skipped (CTest shows it as "Not Run", never
// failed). Run it with:
//   QNAV_MAZEFILES_DIR=/path/to/mazes ctest -L real-mazes --output-on-failure
#include "tests/app/cli/CliProcess.h"
#include "tests/core/maze/GridEdges.h"
#include "tests/core/maze/ImportSamples.h"
#include "tests/core/maze/TextGrid.h"

#include "core/maze/MazeImporters.h"
#include "core/maze/MazeJson.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace qnav {
namespace {

namespace fs = std::filesystem;

constexpr char kSuiteTag[] = "realmazes";
using RealMazes = testing::CliProcessTest<kSuiteTag>;

TEST_F(RealMazes, EveryFileConvertsAndValidatesWithItsWalls) {
    const char* dirName = std::getenv("QNAV_MAZEFILES_DIR");
    if (dirName == nullptr || *dirName == '\0')
        GTEST_SKIP() << "QNAV_MAZEFILES_DIR is not set: no real maze collection to check";
    const fs::path dir = dirName;
    ASSERT_TRUE(fs::is_directory(dir)) << "QNAV_MAZEFILES_DIR=" << dir << " is not a folder";
    const auto files = micromouseSamples(dir);
    ASSERT_FALSE(files.empty()) << "no .txt file in " << dir;
    int converted = 0;
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        const fs::path out = fresh(file.stem().string()).replace_extension(".json");
        const auto c = cli("convert " + testing::shellQuoted(file.string()) + " " +
                           testing::shellQuoted(out.string()));
        ASSERT_EQ(c.status, 0) << c.err;
        const auto v = cli("validate " + testing::shellQuoted(out.string()));
        EXPECT_EQ(v.status, 0) << v.err;
        EXPECT_NE(v.out.find(": ok ("), std::string::npos) << v.out;
        const auto saved = loadMazeFile(out);
        const auto direct = importMazeFile(file, {});
        ASSERT_TRUE(saved.ok());
        ASSERT_TRUE(direct.ok());
        EXPECT_EQ(*saved.value, *direct.value);
        EXPECT_EQ(unitEdgesOf(*saved.value, kDefaultImportCellMm / 1000.0),
                  readTextGrid(readFile(file)).edges);
        ++converted;
    }
    std::cout << "converted and validated " << converted << " mazes from " << dir << "\n";
}

}  // namespace
}  // namespace qnav
