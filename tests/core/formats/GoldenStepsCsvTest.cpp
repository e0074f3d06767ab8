// A golden determinism check: the bytes of steps.csv for one maze and seed are pinned by a hash,
// so that any change of behaviour, however small (a reordered random draw, a float computed in
// another order), fails here and is changed only on purpose. When a change is meant, run
// `qnav-cli run --maze mazes/spiral.json --seed 7 --steps 300 --out DIR`, check the new steps.csv
// (tests/core/formats/StepsCsvReplayTest.cpp replays every row), and pin the hash the failure
// prints, saying why in the commit.
#include "core/formats/StepsCsv.h"
#include "core/maze/MazeJson.h"
#include "core/runner/Simulation.h"

#include "tests/support/StepsCsvText.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>

namespace qnav {
namespace {

/// 64-bit FNV-1a: a stable, dependency-free fingerprint (std::hash is not the same across
/// standard libraries, and no hashing library is among our dependencies).
std::uint64_t fnv1a64(std::string_view bytes) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (unsigned char c : bytes) {
        hash ^= c;
        hash *= 0x100000001b3ULL;
    }
    return hash;
}

std::string hex(std::uint64_t value) {
    char text[19];
    std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(value));
    return text;
}

/// The pinned fingerprint for this build configuration. Every configuration built here (Release,
/// RelWithDebInfo, Debug, the sanitizer builds) gives the same bytes on x86-64, where GCC uses
/// SSE2 doubles and contracts no multiply-adds by default; a configuration that does not gets its
/// own entry.
constexpr std::uint64_t kSpiralSeed7Steps300 = 0x86a66cc5afb18524ULL;

TEST(GoldenStepsCsv, TheSpiralWithSeed7Gives300PinnedRows) {
    const auto loaded = loadMazeFile(QNAV_MAZE_DIR "/spiral.json");
    ASSERT_TRUE(loaded.ok());
    SimulationParams params;
    params.seed = 7;
    params.maxSteps = 300;
    Simulation simulation(*loaded.value, params);
    simulation.runAll();
    const std::string csv = testing::stepsCsvOf(simulation);
    EXPECT_EQ(csv.size(), 95705u);
    EXPECT_EQ(hex(fnv1a64(csv)), hex(kSpiralSeed7Steps300))
        << "steps.csv changed: if on purpose, pin the new hash (see the top of this file)";
}

// qnav-cli run writes steps.csv as the run goes and lets the steps written go: the same bytes as
// the whole run written at its end, with the history never holding more than a stretch of steps.
TEST(GoldenStepsCsv, WritingWhileRunningGivesTheSameBytesInBoundedMemory) {
    const auto loaded = loadMazeFile(QNAV_MAZE_DIR "/spiral.json");
    ASSERT_TRUE(loaded.ok());
    SimulationParams params;
    params.seed = 3;
    params.episodes = 600;  // about 160,000 steps: several streamed stretches
    Simulation whole(*loaded.value, params);
    whole.runAll();
    const std::string expected = testing::stepsCsvOf(whole);
    ASSERT_GT(whole.history().size(), 2 * kStreamedStepsAtOnce);

    Simulation streamed(*loaded.value, params);
    std::ostringstream out;
    const std::size_t mostBytes = runWritingStepsCsv(streamed, out);
    EXPECT_TRUE(out.str() == expected) << "the streamed steps.csv differs";
    EXPECT_EQ(streamed.history().size(), whole.history().size());
    EXPECT_GT(streamed.history().firstHeldStep(), 0u);  // steps were let go
    // A stretch of steps (plus one chunk) and the episodes' records, not the whole run's steps.
    const std::size_t episodesBytes =
        whole.history().memoryBytes() - whole.history().steps().memoryBytes();
    EXPECT_LT(mostBytes,
              (kStreamedStepsAtOnce + 2 * ChunkedLog<StepRecord>::kChunkSize) * sizeof(StepRecord) +
                  episodesBytes + 64 * 1024);
    EXPECT_LT(mostBytes, whole.history().memoryBytes() / 2);
    // summary.json reads only the episodes' records: they are all still there.
    EXPECT_EQ(streamed.history().episodes().size(), whole.history().episodes().size());
    EXPECT_EQ(streamed.qTable().values(), whole.qTable().values());
}

}  // namespace
}  // namespace qnav
