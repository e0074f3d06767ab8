// Input files are read up to their reader's limit and one byte more, never whole.
#include "core/common/FileBytes.h"

#include "tests/support/Files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <sys/stat.h>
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
    EXPECT_EQ(*readFileBytes(dir_ / "a.json", 200'000), text);
    testing::writeFile(dir_ / "empty.json", "");
    EXPECT_EQ(*readFileBytes(dir_ / "empty.json", 10), "");
}

TEST_F(FileBytesTest, ALargerFileGivesOneByteMoreThanTheLimit) {
    testing::writeFile(dir_ / "big.json", std::string(5000, 'y'));
    const auto bytes = readFileBytes(dir_ / "big.json", 1000);
    ASSERT_TRUE(bytes.ok());
    EXPECT_EQ(bytes->size(), 1001u);
}

TEST_F(FileBytesTest, DevicesPipesAndFoldersAreRefusedBeforeAnyRead) {
    // /dev/zero would give bytes without end, a pipe with no writer would wait for ever.
    const auto zero = readFileBytes("/dev/zero", 1u << 20);
    ASSERT_FALSE(zero.ok());
    EXPECT_EQ(zero.errorText(), "is a device, a pipe or a socket, not a file; only files are read");
    const fs::path fifo = dir_ / "pipe.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto piped = readFileBytes(fifo, 100);  // returns at once: the test would hang else
    ASSERT_FALSE(piped.ok());
    EXPECT_EQ(piped.errorText(), zero.errorText());
    EXPECT_EQ(readFileBytes(dir_, 100).errorText(), "is a folder, not a file");
}

TEST_F(FileBytesTest, AMissingOrUnreadableFileSaysWhy) {
    EXPECT_EQ(readFileBytes(dir_ / "missing.json", 100).errorText(), "no such file");
    testing::writeFile(dir_ / "secret.json", "{}");
    fs::permissions(dir_ / "secret.json", fs::perms::none);
    const auto unreadable = readFileBytes(dir_ / "secret.json", 100);
    if (::geteuid() == 0)  // root reads any file
        EXPECT_TRUE(unreadable.ok());
    else
        EXPECT_EQ(unreadable.errorText(), "permission denied: the file may not be read by you");
    EXPECT_EQ(readFileBytes(dir_ / "secret.json" / "x", 100).errorText(),
              "a folder on the way to it is no folder");
}

}  // namespace
}  // namespace qnav
