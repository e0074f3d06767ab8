#include "core/common/ParallelWork.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace qnav {
namespace {

TEST(ParallelWork, EveryIndexIsWorkedOnceOnAnyThreadCount) {
    for (unsigned threads : {0u, 1u, 2u, 3u, 8u}) {
        std::vector<std::atomic<int>> calls(97);
        forEachInParallel(calls.size(), threads, [&](std::size_t i) { ++calls[i]; });
        for (std::size_t i = 0; i < calls.size(); ++i)
            EXPECT_EQ(calls[i], 1) << "index " << i << " on " << threads << " threads";
    }
    forEachInParallel(0, 4, [](std::size_t) { FAIL() << "no index to work on"; });
}

TEST(ParallelWork, AFailureIsRethrownAfterTheThreadsStop) {
    std::atomic<int> calls{0};
    EXPECT_THROW(forEachInParallel(1000, 3,
                                   [&](std::size_t i) {
                                       ++calls;
                                       if (i == 5)
                                           throw std::runtime_error("index 5 failed");
                                       std::this_thread::yield();
                                   }),
                 std::runtime_error);
    EXPECT_LT(calls, 1000);  // no index is begun once one has failed
}

TEST(ParallelWork, ConsumedInOrderEachAfterItIsProduced) {
    constexpr std::size_t kCount = 200;
    std::vector<int> produced(kCount, 0);
    std::vector<std::size_t> order;
    std::mutex mutex;
    const bool finished = forEachInParallelInOrder(
        kCount, 3, 2,
        [&](std::size_t i) {
            // Later indices finish sooner, so that a consumer in completion order would be out
            // of order.
            if (i % 7 == 0)
                std::this_thread::sleep_for(std::chrono::microseconds(200));
            std::lock_guard lock(mutex);
            produced[i] = static_cast<int>(i) * 2;
        },
        [&](std::size_t i) {
            std::lock_guard lock(mutex);
            EXPECT_EQ(produced[i], static_cast<int>(i) * 2) << "consumed before it was produced";
            order.push_back(i);
            return true;
        });
    EXPECT_TRUE(finished);
    ASSERT_EQ(order.size(), kCount);
    EXPECT_TRUE(std::is_sorted(order.begin(), order.end()));
}

TEST(ParallelWork, NoMoreThanTheAheadLimitWaitsToBeConsumed) {
    constexpr unsigned kThreads = 3;
    constexpr std::size_t kAheadPerThread = 2;
    std::mutex mutex;
    std::size_t begun = 0;
    std::size_t consumed = 0;
    std::size_t mostAhead = 0;
    forEachInParallelInOrder(
        300, kThreads, kAheadPerThread,
        [&](std::size_t) {
            std::lock_guard lock(mutex);
            ++begun;
            mostAhead = std::max(mostAhead, begun - consumed);
        },
        [&](std::size_t) {
            std::this_thread::sleep_for(std::chrono::microseconds(50));  // a slow consumer
            std::lock_guard lock(mutex);
            ++consumed;
            return true;
        });
    EXPECT_EQ(begun, 300u);
    EXPECT_LE(mostAhead, kThreads * kAheadPerThread);
    EXPECT_GE(mostAhead, 2u);  // the helpers did work ahead
}

TEST(ParallelWork, AConsumerThatSaysStopEndsTheWork) {
    std::atomic<std::size_t> produced{0};
    std::vector<std::size_t> consumed;
    const bool finished = forEachInParallelInOrder(
        1000, 2, 1, [&](std::size_t) { ++produced; },
        [&](std::size_t i) {
            consumed.push_back(i);
            return i < 9;
        });
    EXPECT_FALSE(finished);
    EXPECT_EQ(consumed.size(), 10u);
    EXPECT_LE(produced, 10u + 2u);  // at most the ahead limit past the last consumed
}

TEST(ParallelWork, AProducerFailureReachesTheCaller) {
    std::vector<std::size_t> consumed;
    EXPECT_THROW(forEachInParallelInOrder(
                     50, 2, 2,
                     [&](std::size_t i) {
                         if (i == 20)
                             throw std::invalid_argument("index 20");
                     },
                     [&](std::size_t i) {
                         consumed.push_back(i);
                         return true;
                     }),
                 std::invalid_argument);
    EXPECT_LE(consumed.size(), 20u);  // never past the one that failed
}

}  // namespace
}  // namespace qnav
