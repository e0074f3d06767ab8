// The step log keeps every record where it was stored, across chunk boundaries.
#include "core/common/ChunkedLog.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <algorithm>
#include <iterator>
#include <numeric>
#include <span>
#include <vector>

namespace qnav {
namespace {

TEST(ChunkedLogTest, IndexesAcrossChunksAndNeverMovesStoredRecords) {
    ChunkedLog<long, 4> log;  // 16 records a chunk, so the test crosses many chunks
    std::vector<const long*> addresses;
    for (long i = 0; i < 1000; ++i) {
        log.push_back(i * 3);
        addresses.push_back(&log.back());
    }
    ASSERT_EQ(log.size(), 1000u);
    for (std::size_t i = 0; i < log.size(); ++i) {
        EXPECT_EQ(log[i], static_cast<long>(i) * 3);
        EXPECT_EQ(&log[i], addresses[i]) << "record " << i << " moved";
    }
    EXPECT_EQ(log.back(), 2997);
}

TEST(ChunkedLogTest, IteratesInOrderAndWorksWithAlgorithms) {
    ChunkedLog<int, 3> log;
    for (int i = 1; i <= 100; ++i)
        log.push_back(i);
    EXPECT_EQ(std::accumulate(log.begin(), log.end(), 0), 5050);
    EXPECT_EQ(std::count_if(log.begin(), log.end(), [](int v) { return v % 10 == 0; }), 10);
    int expected = 1;
    for (int v : log)
        EXPECT_EQ(v, expected++);
    // Random access: the history's binary searches (History::episodeOfStep) use it.
    static_assert(std::random_access_iterator<ChunkedLog<int, 3>::const_iterator>);
    EXPECT_EQ(*std::upper_bound(log.begin(), log.end(), 41), 42);
    EXPECT_EQ(std::lower_bound(log.begin(), log.end(), 1000) - log.begin(), 100);
    auto it = log.begin() + 50;
    EXPECT_EQ(it[3], 54);
    EXPECT_EQ(*(it - 10), 41);
    EXPECT_EQ(*--it, 50);
    EXPECT_LT(log.begin(), it);
    EXPECT_EQ(log.end() - log.begin(), 100);
}

TEST(ChunkedLogTest, TheLastRecordCanBeCompletedAndTakenBack) {
    ChunkedLog<int, 3> log;  // 8 records a chunk
    for (int i = 1; i <= 9; ++i)
        log.push_back(i);
    log.back() = 90;
    EXPECT_EQ(log[8], 90);
    EXPECT_EQ(log.front(), 1);
    log.pop_back();  // the only record of its chunk
    EXPECT_EQ(log.size(), 8u);
    EXPECT_EQ(log.back(), 8);
    log.push_back(10);  // into the slot taken back
    log.push_back(11);
    EXPECT_EQ(log.size(), 10u);
    EXPECT_EQ(log[8], 10);
    EXPECT_EQ(log[9], 11);
}

TEST(ChunkedLogTest, MemoryIsWholeChunksAndClearFreesThem) {
    ChunkedLog<double, 10> log;
    EXPECT_TRUE(log.empty());
    for (int i = 0; i < 1025; ++i)
        log.push_back(i);
    EXPECT_GE(log.memoryBytes(), 2 * 1024 * sizeof(double));
    EXPECT_LT(log.memoryBytes(), 2 * 1024 * sizeof(double) + 256);
    log.clear();
    EXPECT_TRUE(log.empty());
    EXPECT_EQ(log.begin(), log.end());
    log.push_back(7.5);
    EXPECT_EQ(log[0], 7.5);
}

TEST(ChunkedLogTest, ReleasingTheOldChunksKeepsIndicesAndFreesTheirMemory) {
    ChunkedLog<double, 4> log;  // 16 records a chunk
    for (int i = 0; i < 100; ++i)
        log.push_back(i);
    const std::size_t whole = log.memoryBytes();
    log.releaseBefore(37);  // chunks 0 and 1 hold only records below 37
    EXPECT_EQ(log.firstHeld(), 32u);
    EXPECT_EQ(log.size(), 100u);
    EXPECT_EQ(log[32], 32.0);
    EXPECT_EQ(log[99], 99.0);
    EXPECT_EQ(whole - log.memoryBytes(), 2 * 16 * sizeof(double));
    log.releaseBefore(10);  // already released: nothing changes
    EXPECT_EQ(log.firstHeld(), 32u);
    log.releaseBefore(1000);  // never the last chunk, which the next record goes into
    EXPECT_EQ(log.firstHeld(), 96u);
    EXPECT_EQ(log.back(), 99.0);
    log.push_back(100);
    EXPECT_EQ(log[100], 100.0);
    log.clear();
    EXPECT_EQ(log.firstHeld(), 0u);
    log.push_back(1);
    EXPECT_EQ(log[0], 1.0);
}

/// This process's resident memory in bytes (VmRSS of /proc/self/status): pages evicted from a
/// shared file mapping leave it (they may stay in the kernel's page cache, which mincore would
/// report, but they are no longer this process's).
std::size_t residentBytes() {
    std::ifstream status("/proc/self/status");
    std::string key;
    std::size_t kb = 0;
    while (status >> key) {
        if (key == "VmRSS:") {
            status >> kb;
            return kb * 1024;
        }
        status.ignore(1 << 12, '\n');
    }
    return 0;
}

// The GUI's bounded memory: with a store, the old chunks leave resident memory as the log grows
// and come back unchanged when read; records never move.
TEST(ChunkedLogTest, AStoredLogKeepsOnlyItsLastChunksResidentAndReadsTheOthersBack) {
    struct Record {
        double value;
        long index;
        char pad[48];  // 64 bytes: 4096 records a chunk are 64 pages
    };
    ChunkedLog<Record> log;
    log.useStore(std::make_unique<MappedChunkStore>(std::filesystem::temp_directory_path()), 3);
    constexpr std::size_t kChunk = ChunkedLog<Record>::kChunkSize;
    constexpr std::size_t kChunkBytes = kChunk * sizeof(Record);
    constexpr std::size_t kChunks = 40;  // 10 MB in all
    std::vector<const Record*> addresses;
    addresses.reserve(kChunks + 1);
    const std::size_t before = residentBytes();
    for (std::size_t i = 0; i < kChunks * kChunk + 5; ++i) {
        log.push_back({static_cast<double>(i) * 0.5, static_cast<long>(i), {}});
        if (i % kChunk == 0)
            addresses.push_back(&log[i]);
    }
    // Only the window of 3 chunks (and the one just begun) stays resident, not the 40 written.
    EXPECT_LT(residentBytes(), before + 12 * kChunkBytes);  // room for a sanitizer's shadow
    EXPECT_EQ(log.memoryBytes() / kChunkBytes, 3u);
    // Every record reads back exactly, from where it was written...
    for (std::size_t i = 0; i < log.size(); ++i) {
        ASSERT_EQ(log[i].index, static_cast<long>(i));
        ASSERT_EQ(log[i].value, static_cast<double>(i) * 0.5);
    }
    for (std::size_t c = 0; c < addresses.size(); ++c)
        EXPECT_EQ(&log[c * kChunk], addresses[c]) << "chunk " << c << " moved";
    EXPECT_GT(residentBytes(), before + 30 * kChunkBytes);  // ... brought back in by reading
    log.evictOldChunks();                                   // and out again
    EXPECT_LT(residentBytes(), before + 12 * kChunkBytes);  // room for a sanitizer's shadow
    EXPECT_EQ(log[0].index, 0);
    log.clear();
    EXPECT_TRUE(log.empty());
    log.push_back({1.0, 1, {}});
    EXPECT_EQ(log[0].index, 1);
}

// Runs of hours: a log that can make its records again lets the oldest stored chunks go when
// its store is full, reuses their room, and reads a chunk let go by making it again, exactly.
TEST(ChunkedLogTest, AFullStoreLetsItsOldestChunksGoAndReadsThemByMakingThemAgain) {
    struct Record {
        long index;
        double value;
        char pad[48];  // 64 bytes: a chunk is 64 pages
    };
    const auto recordOf = [](std::size_t i) {
        return Record{static_cast<long>(i), static_cast<double>(i) * 0.25, {}};
    };
    constexpr std::size_t kChunk = ChunkedLog<Record>::kChunkSize;
    constexpr std::size_t kChunkBytes = kChunk * sizeof(Record);
    ChunkedLog<Record> log;
    // Room for 5 chunks in the store; 2 of them stay resident.
    log.useStore(
        std::make_unique<MappedChunkStore>(std::filesystem::temp_directory_path(), 5 * kChunkBytes),
        2);
    std::vector<std::size_t> refills;
    log.setRefill([&](std::size_t first, std::span<Record> records) {
        refills.push_back(first);
        for (std::size_t i = 0; i < records.size(); ++i)
            records[i] = recordOf(first + i);
    });
    constexpr std::size_t kChunks = 30;
    for (std::size_t i = 0; i < kChunks * kChunk + 7; ++i)
        log.push_back(recordOf(i));
    // 31 chunks in a store of 5: the oldest 26 were let go, none went to the heap.
    EXPECT_FALSE(log.storeFull());
    EXPECT_EQ(log.chunksLetGo(), 26u);
    EXPECT_EQ(log.firstStored(), 26 * kChunk);
    EXPECT_TRUE(refills.empty());  // letting go makes nothing
    // The stored chunks read as they were written (their room was reused in no order)...
    for (std::size_t i = log.firstStored(); i < log.size(); ++i)
        ASSERT_EQ(log[i].index, static_cast<long>(i));
    EXPECT_TRUE(refills.empty());
    // ... and those let go are made again, a chunk at a time, and kept for a while.
    EXPECT_EQ(log[3 * kChunk + 17].value, static_cast<double>(3 * kChunk + 17) * 0.25);
    EXPECT_EQ(log[3 * kChunk].index, static_cast<long>(3 * kChunk));
    ASSERT_EQ(refills, std::vector<std::size_t>{3 * kChunk});
    for (std::size_t i = 0; i < log.firstStored(); ++i)
        ASSERT_EQ(log[i].index, static_cast<long>(i));
    EXPECT_EQ(refills.size(), 26u);  // one refill a chunk, walking forwards
    // The refilled chunks are counted, within the few kept.
    EXPECT_LE(log.memoryBytes() / kChunkBytes,
              ChunkedLog<Record>::kRefilledChunks + 2 + 1);  // resident window + the last one
    log.evictOldChunks();  // stored chunks in no order: evicted one by one
    EXPECT_EQ(log[log.size() - 1].index, static_cast<long>(log.size() - 1));
    log.clear();
    EXPECT_EQ(log.chunksLetGo(), 0u);
    log.push_back(recordOf(5));
    EXPECT_EQ(log[0].index, 5);
}

// Without a way to make its records again, a full store puts the next chunks on the heap and
// says so: nothing is let go.
TEST(ChunkedLogTest, AFullStoreWithoutARefillKeepsEveryRecordOnTheHeap) {
    constexpr std::size_t kChunk = ChunkedLog<std::uint64_t, 9>::kChunkSize;  // a page a chunk
    ChunkedLog<std::uint64_t, 9> log;
    log.useStore(std::make_unique<MappedChunkStore>(std::filesystem::temp_directory_path(),
                                                    3 * kChunk * sizeof(std::uint64_t)),
                 1);
    for (std::uint64_t i = 0; i < 10 * kChunk; ++i)
        log.push_back(i);
    EXPECT_TRUE(log.storeFull());
    EXPECT_EQ(log.chunksLetGo(), 0u);
    for (std::uint64_t i = 0; i < log.size(); ++i)
        ASSERT_EQ(log[i], i);
}

}  // namespace
}  // namespace qnav
