// Input files are read up to their reader's limit and one byte more, never whole.
#include "core/common/FileBytes.h"

#include "tests/support/Files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

namespace qnav {
namespace {

namespace fs = std::filesystem;

class FileBytesTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("qnav-filebytes-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(FileBytesTest, AFileWithinTheLimitIsReadWhole) {
    const std::string text(200'000, 'x');  // several read pieces
    testing::writeFile(dir_ / "a.json", text);
    EXPECT_EQ(readFileBytes(dir_ / "a.json", 200'000), text);
    testing::writeFile(dir_ / "empty.json", "");
    EXPECT_EQ(readFileBytes(dir_ / "empty.json", 10), "");
}

TEST_F(FileBytesTest, ALargerFileGivesOneByteMoreThanTheLimit) {
    testing::writeFile(dir_ / "big.json", std::string(5000, 'y'));
    const auto bytes = readFileBytes(dir_ / "big.json", 1000);
    ASSERT_TRUE(bytes.has_value());
    EXPECT_EQ(bytes->size(), 1001u);
}

TEST_F(FileBytesTest, AnEndlessFileIsCutAtTheLimit) {
    if (!fs::exists("/dev/zero"))
        GTEST_SKIP() << "no /dev/zero";
    const auto bytes = readFileBytes("/dev/zero", 1u << 20);
    ASSERT_TRUE(bytes.has_value());
    EXPECT_EQ(bytes->size(), (1u << 20) + 1);
}

TEST_F(FileBytesTest, AMissingFileOrADirectoryGivesNothing) {
    EXPECT_FALSE(readFileBytes(dir_ / "missing.json", 100).has_value());
    EXPECT_FALSE(readFileBytes(dir_, 100).has_value());
}

}  // namespace
}  // namespace qnav
