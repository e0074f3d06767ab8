// Output files appear whole or not at all.
#include "core/common/AtomicFileSet.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace qnav {
namespace {

namespace fs = std::filesystem;

class AtomicFileSetTest : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("qnav-atomic-" + std::to_string(::getpid()) + "-" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    static std::string read(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    static void write(const fs::path& path, const std::string& text) {
        std::ofstream(path, std::ios::binary) << text;
    }
    std::size_t entryCount() const {
        return static_cast<std::size_t>(
            std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
    }

    fs::path dir_;
};

TEST_F(AtomicFileSetTest, CommitWritesEveryFileWhole) {
    const std::string big(1 << 20, 'q');
    {
        AtomicFileSet files;
        files.stage(dir_ / "a.csv", "1,2,3\n");
        files.stage(dir_ / "b.json", big);
        files.stage(dir_ / "empty.txt", "");
        // Nothing is visible at the destinations before the commit.
        EXPECT_FALSE(fs::exists(dir_ / "a.csv"));
        EXPECT_FALSE(fs::exists(dir_ / "b.json"));
        files.commit();
    }
    EXPECT_EQ(read(dir_ / "a.csv"), "1,2,3\n");
    EXPECT_EQ(read(dir_ / "b.json"), big);
    EXPECT_TRUE(fs::exists(dir_ / "empty.txt"));
    EXPECT_EQ(fs::file_size(dir_ / "empty.txt"), 0u);
    EXPECT_EQ(entryCount(), 3u);  // no temporaries left behind
}

TEST_F(AtomicFileSetTest, WithoutCommitNothingChangesAndTemporariesAreRemoved) {
    write(dir_ / "old.csv", "previous contents");
    {
        AtomicFileSet files;
        files.stage(dir_ / "old.csv", "new contents");
        files.stage(dir_ / "fresh.csv", "never committed");
        EXPECT_EQ(entryCount(), 3u);  // the old file and two hidden temporaries
    }
    EXPECT_EQ(read(dir_ / "old.csv"), "previous contents");
    EXPECT_FALSE(fs::exists(dir_ / "fresh.csv"));
    EXPECT_EQ(entryCount(), 1u);
}

TEST_F(AtomicFileSetTest, CommitReplacesAnExistingFile) {
    write(dir_ / "summary.json", "old");
    AtomicFileSet files;
    files.stage(dir_ / "summary.json", "new");
    files.commit();
    EXPECT_EQ(read(dir_ / "summary.json"), "new");
    EXPECT_EQ(entryCount(), 1u);
}

TEST_F(AtomicFileSetTest, StagingIntoAMissingDirectoryThrowsNamingTheFile) {
    AtomicFileSet files;
    files.stage(dir_ / "ok.csv", "fine");
    const fs::path bad = dir_ / "no-such-dir" / "steps.csv";
    try {
        files.stage(bad, "x");
        FAIL() << "stage() should have thrown";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(bad));
}

TEST_F(AtomicFileSetTest, AFailedSetLeavesNoFileBehind) {
    // The caller abandons the set when one file fails: the files staged before it must vanish.
    try {
        AtomicFileSet files;
        files.stage(dir_ / "steps.csv", "rows");
        files.stage(dir_ / "missing" / "qtable.csv", "q");
        files.commit();
        FAIL() << "stage() should have thrown";
    } catch (const std::runtime_error&) {
    }
    EXPECT_EQ(entryCount(), 0u);
}

TEST_F(AtomicFileSetTest, WriteFileAtomically) {
    writeFileAtomically(dir_ / "maze.json", "{}\n");
    EXPECT_EQ(read(dir_ / "maze.json"), "{}\n");
    writeFileAtomically(dir_ / "maze.json", "{\"a\": 1}\n");
    EXPECT_EQ(read(dir_ / "maze.json"), "{\"a\": 1}\n");
    EXPECT_EQ(entryCount(), 1u);
    EXPECT_THROW(writeFileAtomically(dir_ / "nope" / "maze.json", "{}"), std::runtime_error);
}

}  // namespace
}  // namespace qnav
