// The step log keeps every record where it was stored, across chunk boundaries.
#include "core/common/ChunkedLog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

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

}  // namespace
}  // namespace qnav
