// Output files appear whole or not at all.
#include "core/common/AtomicFileSet.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <sys/stat.h>
#include <sys/wait.h>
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

    /// The permission bits of `path` (of the file a link names).
    static unsigned modeOf(const fs::path& path) {
        struct stat info {};
        EXPECT_EQ(::stat(path.c_str(), &info), 0) << path;
        return info.st_mode & 07777;
    }
    /// The id of a process that has ended (a child reaped at once).
    static pid_t endedProcessId() {
        const pid_t child = ::fork();
        if (child == 0)
            ::_exit(0);
        int status = 0;
        ::waitpid(child, &status, 0);
        return child;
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

TEST_F(AtomicFileSetTest, AReplacedFileKeepsItsPermissions) {
    write(dir_ / "private.json", "old");
    fs::permissions(dir_ / "private.json", fs::perms::owner_read | fs::perms::owner_write);
    writeFileAtomically(dir_ / "private.json", "new");
    EXPECT_EQ(read(dir_ / "private.json"), "new");
    EXPECT_EQ(modeOf(dir_ / "private.json"), 0600u);
    fs::permissions(dir_ / "private.json", fs::perms::owner_all | fs::perms::group_read);
    writeFileAtomically(dir_ / "private.json", "newer");
    EXPECT_EQ(modeOf(dir_ / "private.json"), 0740u);
    EXPECT_EQ(entryCount(), 1u);
}

TEST_F(AtomicFileSetTest, ASymbolicLinkIsWrittenThroughToItsTarget) {
    fs::create_directories(dir_ / "real");
    write(dir_ / "real" / "maze.json", "old");
    fs::permissions(dir_ / "real" / "maze.json", fs::perms::owner_read | fs::perms::owner_write);
    fs::create_symlink("real/maze.json", dir_ / "link.json");            // relative
    fs::create_symlink(dir_ / "link.json", dir_ / "link-to-link.json");  // absolute, a chain
    writeFileAtomically(dir_ / "link-to-link.json", "new");
    EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
    EXPECT_TRUE(fs::is_symlink(dir_ / "link-to-link.json"));
    EXPECT_EQ(read(dir_ / "real" / "maze.json"), "new");
    EXPECT_EQ(modeOf(dir_ / "real" / "maze.json"), 0600u);
    EXPECT_EQ(entryCount(), 3u);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "real"), fs::directory_iterator()), 1);
    // A link to a file not there yet creates that file.
    fs::create_symlink("real/new.json", dir_ / "dangling.json");
    writeFileAtomically(dir_ / "dangling.json", "created");
    EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.json"));
    EXPECT_EQ(read(dir_ / "real" / "new.json"), "created");
}

TEST_F(AtomicFileSetTest, ALoopOfLinksThrowsNamingTheFile) {
    fs::create_symlink("b.json", dir_ / "a.json");
    fs::create_symlink("a.json", dir_ / "b.json");
    try {
        writeFileAtomically(dir_ / "a.json", "x");
        FAIL() << "a loop of links should have thrown";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("symbolic links"), std::string::npos) << e.what();
    }
}

TEST_F(AtomicFileSetTest, TemporariesOfAKilledSaveAreRemovedByTheNextSave) {
    const std::string ended = std::to_string(endedProcessId());
    const std::string running = std::to_string(::getppid());  // our parent: running
    write(dir_ / (".steps.csv.tmp-" + ended + "-0"), "half a file");
    write(dir_ / (".steps.csv.tmp-" + ended + "-12"), "half a file");
    write(dir_ / (".steps.csv.tmp-" + running + "-0"), "a save in progress");
    write(dir_ / (".steps.csv.tmp-" + ended + "-x"), "not a temporary's name");
    write(dir_ / (".other.csv.tmp-" + ended + "-0"), "another file's");
    writeFileAtomically(dir_ / "steps.csv", "rows");
    EXPECT_EQ(read(dir_ / "steps.csv"), "rows");
    EXPECT_FALSE(fs::exists(dir_ / (".steps.csv.tmp-" + ended + "-0")));
    EXPECT_FALSE(fs::exists(dir_ / (".steps.csv.tmp-" + ended + "-12")));
    EXPECT_TRUE(fs::exists(dir_ / (".steps.csv.tmp-" + running + "-0")));
    EXPECT_TRUE(fs::exists(dir_ / (".steps.csv.tmp-" + ended + "-x")));
    EXPECT_TRUE(fs::exists(dir_ / (".other.csv.tmp-" + ended + "-0")));
}

TEST_F(AtomicFileSetTest, TwoSetsStagingTheSameFileDoNotShareATemporary) {
    AtomicFileSet first, second;
    first.stage(dir_ / "out.csv", "first");
    second.stage(dir_ / "out.csv", "second");
    EXPECT_EQ(entryCount(), 2u);
    first.commit();
    second.commit();
    EXPECT_EQ(read(dir_ / "out.csv"), "second");
    EXPECT_EQ(entryCount(), 1u);
}

/// What stage() threw, or "" when it did not.
std::string stagingProblem(const fs::path& destination, const std::string& contents) {
    try {
        AtomicFileSet files;
        files.stage(destination, contents);
        files.commit();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TEST_F(AtomicFileSetTest, AReadOnlyFileIsNotReplaced) {
    // A rename asks only the folder: without the check a chmod 444 file would be replaced.
    write(dir_ / "maze.json", "kept");
    fs::permissions(dir_ / "maze.json",
                    fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    EXPECT_EQ(stagingProblem(dir_ / "maze.json", "new"),
              (dir_ / "maze.json").string() +
                  ": is read-only, so it was not replaced (save under another name, or make it "
                  "writable first)");
    EXPECT_EQ(read(dir_ / "maze.json"), "kept");
    EXPECT_EQ(entryCount(), 1u);
}

TEST_F(AtomicFileSetTest, ADeviceOrAFolderIsNoDestination) {
    EXPECT_EQ(stagingProblem("/dev/null", "x"),
              "/dev/null: is a device, a pipe or a socket, not a file; not written");
    fs::create_directory(dir_ / "folder.json");
    EXPECT_EQ(stagingProblem(dir_ / "folder.json", "x"),
              (dir_ / "folder.json").string() + ": is a folder; choose a file name");
}

TEST_F(AtomicFileSetTest, AWriterThatThrowsLeavesNoHalfFile) {
    AtomicFileSet files;
    EXPECT_THROW(files.stage(dir_ / "steps.csv",
                             [](std::ostream& out) {
                                 out << "half";
                                 throw std::runtime_error("the run failed");
                             }),
                 std::runtime_error);
    EXPECT_EQ(entryCount(), 0u);
}

/// A small file system of its own (a tmpfs), mounted for the test: root only, skipped otherwise.
class MountedFolder {
  public:
    MountedFolder(const fs::path& at, const std::string& options) : at_(at) {
        fs::create_directories(at_);
        const std::string command =
            "mount -t tmpfs -o " + options + " qnav-test " + at_.string() + " 2>/dev/null";
        mounted_ = ::geteuid() == 0 && std::system(command.c_str()) == 0;
    }
    ~MountedFolder() {
        if (mounted_)
            std::system(("umount " + at_.string()).c_str());
    }
    bool mounted() const { return mounted_; }

  private:
    fs::path at_;
    bool mounted_ = false;
};

TEST_F(AtomicFileSetTest, AFullDiskAndAReadOnlyDiskSaySo) {
    {
        MountedFolder small(dir_ / "small", "size=64k");
        if (!small.mounted())
            GTEST_SKIP() << "needs root and tmpfs to make a full disk";
        write(dir_ / "small" / "steps.csv", "the old file");
        EXPECT_EQ(stagingProblem(dir_ / "small" / "steps.csv", std::string(1 << 20, 'x')),
                  (dir_ / "small" / "steps.csv").string() +
                      ": the disk is full; nothing was written (free some space, or save "
                      "elsewhere)");
        EXPECT_EQ(read(dir_ / "small" / "steps.csv"), "the old file");
        EXPECT_EQ(static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_ / "small"),
                                                         fs::directory_iterator())),
                  1u);  // no temporary left
    }
    MountedFolder readOnly(dir_ / "read-only", "ro,size=64k");
    ASSERT_TRUE(readOnly.mounted());
    EXPECT_EQ(stagingProblem(dir_ / "read-only" / "out.csv", "x"),
              (dir_ / "read-only" / "out.csv").string() +
                  ": the folder is on a read-only disk; nothing was written (save elsewhere)");
}

}  // namespace
}  // namespace qnav
