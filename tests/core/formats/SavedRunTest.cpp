// A run saved as its inputs plus checkpoints and opened again is the same run: the history up to
// the save comes back step for step, and going on from there gives the same steps.csv bytes as
// never having saved, through parameter changes, episode restarts, a Q-table and a temperature
// put in, several checkpoints and a save in mid-episode. A file that does not replay, or that is
// malformed, is refused with its place.
#include "core/formats/ExperimentFile.h"
#include "core/formats/SavedRun.h"
#include "core/runner/Simulation.h"

#include "tests/support/StepsCsvText.h"
#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

namespace qnav {
namespace {

SimulationParams lessonParams() {
    SimulationParams params;
    params.seed = 11;
    params.maxSteps = 700;
    params.episodes = 1000;
    return params;
}

/// What a lesson does to the run as it goes: the same inputs at the same steps, whoever runs it.
void feedLessonInputs(Simulation& sim) {
    const std::size_t step = sim.stepIndex();
    if (step == 300) {
        SimulationParams p = sim.params();
        p.eta = 0.3;                 // acts now
        p.driveSpeedMmPerS = 700.0;  // from the next episode
        sim.updateParams(p);
    }
    if (step == 1500)
        sim.restartEpisode();
    if (step == 2600) {
        QTable q = sim.qTable();
        q.setValue(1, Action::Right, q.value(1, Action::Right) - 2.0);
        sim.setQTable(q);
    }
    if (step == 3100)
        sim.setTau(0.4);
}

/// Runs `sim` on to step `until` (of its run), feeding the lesson's inputs on the way.
void runTo(Simulation& sim, std::size_t until) {
    while (sim.stepIndex() < until) {
        feedLessonInputs(sim);
        if (!sim.episodeRunning() && sim.allEpisodesDone())
            return;
        sim.step();
    }
    feedLessonInputs(sim);
}

}  // namespace

TEST(SavedRun, OpeningAndGoingOnGivesTheStepsOfNeverHavingSaved) {
    const Maze maze = testing::bundledMaze();
    Simulation straight(maze, lessonParams());
    runTo(straight, 9000);
    ASSERT_GE(straight.journal().checkpoints.size(), 2u) << "a run past one checkpoint";

    // Saved in mid-episode at step 4321, written to the file's text and read back.
    Simulation saving(maze, lessonParams());
    runTo(saving, 4321);
    ASSERT_TRUE(saving.episodeRunning() && saving.stepInEpisode() > 0);
    const Experiment experiment{maze, saving.params(), saving.qTable(), savedRunOf(saving), {}};
    const auto read = experimentFromJson(experimentToJson(experiment));
    ASSERT_TRUE(read.ok()) << read.errorText();
    ASSERT_TRUE(read->run.has_value());
    EXPECT_EQ(savedRunToJson(*read->run), savedRunToJson(savedRunOf(saving)));

    auto opened = recreateRun(read->maze, *read->run);
    ASSERT_TRUE(opened.ok()) << opened.errorText();
    Simulation& sim = **opened;
    EXPECT_EQ(sim.stepIndex(), 4321u);
    EXPECT_EQ(testing::stepsCsvOf(sim), testing::stepsCsvOf(saving))
        << "the history up to the save comes back";
    EXPECT_EQ(sim.history().episodes().size(), saving.history().episodes().size());
    EXPECT_EQ(sim.robotPose().positionM, saving.robotPose().positionM);
    EXPECT_EQ(sim.params(), saving.params());
    EXPECT_EQ(sim.journal().checkpoints.size(), saving.journal().checkpoints.size());

    runTo(sim, 9000);
    EXPECT_TRUE(testing::stepsCsvOf(sim) == testing::stepsCsvOf(straight))
        << "going on after opening is the straight run";
    EXPECT_EQ(sim.qTable().values(), straight.qTable().values());
    EXPECT_EQ(sim.tau(), straight.tau());
}

TEST(SavedRun, EpisodesBegunOneAfterAnotherAddNoInputAndReplayTheSame) {
    // The GUI begins each episode before its first step (beginNextEpisode): nothing goes into
    // the journal for that, unless an input comes before the step, which then needs the restart
    // recorded before it (and a checkpoint taken there counts it) to replay the same.
    const Maze maze = testing::bundledMaze();
    SimulationParams params = lessonParams();
    params.maxSteps = 60;
    Simulation run(maze, params);
    Simulation restarting(maze, params);  // the same, with restartEpisode() as before
    int inputsBetweenEpisodes = 0;
    for (int i = 0; i < 2 * static_cast<int>(RunJournal::kCheckpointSteps) + 500; ++i) {
        const bool between = !run.episodeRunning();
        run.beginNextEpisode();
        if (!restarting.episodeRunning())
            restarting.restartEpisode();
        // The second where the episode just begun took a checkpoint.
        const bool atCheckpoint = run.stepIndex() > RunJournal::kCheckpointSteps &&
                                  run.journal().checkpoints.back().step == run.stepIndex();
        if (between && (run.episodeNumber() == 7 || (inputsBetweenEpisodes == 1 && atCheckpoint))) {
            // Physics from the next episode, learning at once: both must follow the restart.
            SimulationParams p = run.params();
            p.eta = inputsBetweenEpisodes == 0 ? 0.2 : 0.35;
            p.driveSpeedMmPerS = inputsBetweenEpisodes == 0 ? 600.0 : 500.0;
            run.updateParams(p);
            restarting.updateParams(p);
            ++inputsBetweenEpisodes;
        }
        run.step();
        restarting.step();
    }
    ASSERT_EQ(inputsBetweenEpisodes, 2);
    ASSERT_GT(run.history().episodes().size(), 100u);
    // Two parameter changes, each after the restart it needs; not one input an episode.
    ASSERT_EQ(run.journal().inputs.size(), 4u);
    EXPECT_EQ(run.journal().inputs[0].kind, RunInput::Kind::RestartEpisode);
    EXPECT_EQ(run.journal().inputs[1].kind, RunInput::Kind::Params);
    EXPECT_EQ(testing::stepsCsvOf(run), testing::stepsCsvOf(restarting));
    ASSERT_EQ(run.journal().checkpoints.size(), restarting.journal().checkpoints.size());
    auto opened = recreateRun(maze, savedRunOf(run));
    ASSERT_TRUE(opened.ok()) << opened.errorText();
    EXPECT_EQ(testing::stepsCsvOf(**opened), testing::stepsCsvOf(run));
    EXPECT_EQ((*opened)->journal().inputs, run.journal().inputs);
    for (std::size_t k = 0; k < run.journal().checkpoints.size(); ++k)
        EXPECT_EQ((*opened)->journal().checkpoints[k].inputs, run.journal().checkpoints[k].inputs)
            << k;
}

TEST(SavedRun, AProgressCallbackSeesTheRecreationAdvance) {
    const Maze maze = testing::bundledMaze();
    Simulation saving(maze, lessonParams());
    runTo(saving, 50'000);
    std::vector<std::size_t> seen;
    RecreateOptions options;
    options.progress = [&seen](std::size_t done, std::size_t total) {
        EXPECT_EQ(total, 50'000u);
        seen.push_back(done);
    };
    auto opened = recreateRun(maze, savedRunOf(saving), options);
    ASSERT_TRUE(opened.ok()) << opened.errorText();
    ASSERT_GE(seen.size(), 2u);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_EQ(seen.back(), 50'000u);
}

TEST(SavedRun, ACancelledRecreationStopsAndSaysSo) {
    const Maze maze = testing::bundledMaze();
    Simulation saving(maze, lessonParams());
    runTo(saving, 60'000);  // 14 stretches between checkpoints
    std::size_t asked = 0;
    RecreateOptions options;
    options.cancelRequested = [&asked] { return ++asked > 3; };
    const auto cancelled = recreateRun(maze, savedRunOf(saving), options);
    ASSERT_FALSE(cancelled.ok());
    EXPECT_EQ(cancelled.firstError()->message, kRecreateCancelled);
    EXPECT_EQ(asked, 4u);  // it stopped at once when told
    // Told at the very end (in the last stretch's slices, after every stretch was asked once)
    // it stops there too.
    const std::size_t stretches = saving.journal().checkpoints.size() - 1;
    ASSERT_GE(stretches, 10u);
    asked = 0;
    options.cancelRequested = [&] { return ++asked > stretches; };
    const auto late = recreateRun(maze, savedRunOf(saving), options);
    ASSERT_FALSE(late.ok());
    EXPECT_EQ(late.firstError()->message, kRecreateCancelled);
    EXPECT_EQ(asked, stretches + 1);
}

TEST(SavedRun, TheRecreatedHistoryIsPreparedBeforeItsFirstStep) {
    // The GUI keeps a reopened run within its memory budget: the history it gets is the one it
    // prepared, with every step of the run in order.
    const Maze maze = testing::bundledMaze();
    Simulation saving(maze, lessonParams());
    runTo(saving, 40'000);
    std::size_t stepsWhenPrepared = 99;
    constexpr std::size_t kResidentBytes = 1 << 20;
    RecreateOptions options;
    options.prepareHistory = [&](History& history) {
        stepsWhenPrepared = history.size();
        history.keepResidentWithin(
            std::make_unique<MappedChunkStore>(std::filesystem::temp_directory_path(), 1 << 28),
            std::make_unique<MappedChunkStore>(std::filesystem::temp_directory_path(), 1 << 28),
            kResidentBytes);
    };
    const auto opened = recreateRun(maze, savedRunOf(saving), options);
    ASSERT_TRUE(opened.ok()) << opened.errorText();
    EXPECT_EQ(stepsWhenPrepared, 0u);
    // The straight run holds every step on the heap; the re-created one at most the budget
    // (plus the episodes' records and the starting tables).
    EXPECT_GT(saving.history().memoryBytes(), 2 * kResidentBytes);
    EXPECT_LT((*opened)->history().memoryBytes(), kResidentBytes + (kResidentBytes / 2));
    EXPECT_EQ(testing::stepsCsvOf(**opened), testing::stepsCsvOf(saving));
}

TEST(SavedRun, ARunLongerThanItsPreparedStoreLetsItsOldestStepsGoAndReadsThemExactly) {
    // A run of hours reopened: its store fills as it is put together, its oldest steps are let
    // go (not put on the heap, which would pause the run), and reading them makes them again.
    const Maze maze = testing::bundledMaze();
    Simulation saving(maze, lessonParams());
    runTo(saving, 40'000);
    constexpr std::size_t kChunkBytes = ChunkedLog<StepRecord>::kChunkSize * sizeof(StepRecord);
    RecreateOptions options;
    options.prepareHistory = [&](History& history) {
        history.keepResidentWithin(
            std::make_unique<MappedChunkStore>(std::filesystem::temp_directory_path(),
                                               3 * kChunkBytes),
            std::make_unique<MappedChunkStore>(std::filesystem::temp_directory_path(), 1 << 28),
            kChunkBytes);
    };
    const auto opened = recreateRun(maze, savedRunOf(saving), options);
    ASSERT_TRUE(opened.ok()) << opened.errorText();
    const History& history = (*opened)->history();
    EXPECT_FALSE(history.storeFull());
    EXPECT_GT(history.stepsLetGo(), 20'000u);
    EXPECT_EQ(testing::stepsCsvOf(**opened), testing::stepsCsvOf(saving));
    // And it runs on as the saved run does.
    for (int i = 0; i < 300; ++i)
        ASSERT_EQ((*opened)->step().xM, saving.step().xM) << "step " << i;
}

TEST(SavedRun, StepsNoJournalOfItsShapeCanReachAreRefused) {
    // "steps": 10^11 with the checkpoints of a short run would replay for days: refused as read.
    const Maze maze = testing::bundledMaze();
    Simulation saving(maze, lessonParams());
    runTo(saving, 9'000);
    nlohmann::json file = savedRunToJson(savedRunOf(saving));
    ASSERT_TRUE(savedRunFromJson(file).ok());
    const std::size_t lastCheckpoint = file["checkpoints"].back()["step"];
    // A checkpoint is due where an episode begins 4096 steps after the last; an episode has at
    // most max_steps (700) steps.
    file["steps"] = lastCheckpoint + 4096 + 700;
    EXPECT_TRUE(savedRunFromJson(file).ok());
    file["steps"] = lastCheckpoint + 4096 + 701;
    auto refused = savedRunFromJson(file);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.firstError()->place, "/steps");
    file["steps"] = 100'000'000'000ULL;
    refused = savedRunFromJson(file);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.firstError()->place, "/steps");
    // A gap between two checkpoints likewise.
    file = savedRunToJson(savedRunOf(saving));
    ASSERT_GE(file["checkpoints"].size(), 2u);
    file["checkpoints"].erase(file["checkpoints"].begin() + 2, file["checkpoints"].end());
    file["checkpoints"][1]["step"] = 4096 + 700 + 1;
    file["steps"] = 4096 + 700 + 1;
    refused = savedRunFromJson(file);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.firstError()->place, "/checkpoints/1/step");
    // More checkpoints than a journal keeps.
    file = savedRunToJson(savedRunOf(saving));
    nlohmann::json many = nlohmann::json::array();
    for (std::size_t i = 0; i <= RunJournal::kMaxCheckpoints; ++i) {
        nlohmann::json c = file["checkpoints"][0];
        c["step"] = i * 4096;
        many.push_back(c);
    }
    file["checkpoints"] = many;
    file["steps"] = RunJournal::kMaxCheckpoints * 4096;
    refused = savedRunFromJson(file);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.firstError()->place, "/checkpoints");
}

TEST(SavedRun, ARunThatDoesNotReplayIsRefused) {
    const Maze maze = testing::bundledMaze();
    Simulation saving(maze, lessonParams());
    runTo(saving, 800);
    SavedRun changed = savedRunOf(saving);
    changed.qTable[0] += 1e-9;  // as if the simulation had gone otherwise
    const auto opened = recreateRun(maze, changed);
    ASSERT_FALSE(opened.ok());
    EXPECT_EQ(opened.firstError()->place, "/run");
    EXPECT_NE(opened.errorText().find("does not replay"), std::string::npos);

    // Another maze: the same inputs lead elsewhere.
    EXPECT_FALSE(recreateRun(testing::corridorToExit(3.0), savedRunOf(saving)).ok());
}

TEST(SavedRun, AThinnedJournalKeepsItsSpacingInTheFile) {
    // A journal past RunJournal::kMaxCheckpoints keeps every other checkpoint and doubles the
    // spacing; a file of it says so, so that the run goes on checkpointing as it would have.
    RunJournal journal;
    for (std::size_t i = 0; i <= RunJournal::kMaxCheckpoints; ++i)
        journal.addCheckpoint(
            {.step = i * RunJournal::kCheckpointSteps,
             .episode = 1,
             .inputs = 0,
             .params = {},
             .pose = {},
             .qTable = {double(i), 1.0},
             .tau = 0.0,
             .rng = {.engineWords = {i + 1, 7}, .hasSpareNormal = false, .spareNormal = 0.0}});
    ASSERT_EQ(journal.checkpoints.size(), RunJournal::kMaxCheckpoints / 2 + 1);
    EXPECT_EQ(journal.checkpoints.front().step, 0u);
    // Every checkpoint kept keeps its contents, the first too (it is never moved onto itself).
    for (std::size_t k = 0; k < journal.checkpoints.size(); ++k) {
        const RunCheckpoint& kept = journal.checkpoints[k];
        ASSERT_EQ(kept.qTable, (std::vector<double>{double(2 * k), 1.0})) << k;
        ASSERT_EQ(kept.rng.engineWords, (std::vector<std::uint64_t>{2 * k + 1, 7})) << k;
    }
    EXPECT_EQ(journal.checkpoints[1].step, 2 * RunJournal::kCheckpointSteps);
    EXPECT_EQ(journal.checkpoints.back().step,
              RunJournal::kMaxCheckpoints * RunJournal::kCheckpointSteps);  // the newest stays
    EXPECT_EQ(journal.checkpointSpacingSteps, 2 * RunJournal::kCheckpointSteps);

    const Maze maze = testing::bundledMaze();
    Simulation saving(maze, lessonParams());
    runTo(saving, 400);
    SavedRun run = savedRunOf(saving);
    // A file of a journal never thinned has no spacing (its bytes are those of before).
    EXPECT_FALSE(savedRunToJson(run).contains("checkpoint_spacing_steps"));
    run.journal.checkpointSpacingSteps = 4 * RunJournal::kCheckpointSteps;
    nlohmann::json file = savedRunToJson(run);
    EXPECT_EQ(file["checkpoint_spacing_steps"], 4 * RunJournal::kCheckpointSteps);
    const auto read = savedRunFromJson(file);
    ASSERT_TRUE(read.ok());
    EXPECT_EQ(read.value->journal.checkpointSpacingSteps, 4 * RunJournal::kCheckpointSteps);
    for (const auto& bad : {nlohmann::json(4097), nlohmann::json(3 * 4096), nlohmann::json(0),
                            nlohmann::json("wide")}) {
        file["checkpoint_spacing_steps"] = bad;
        const auto refused = savedRunFromJson(file);
        ASSERT_FALSE(refused.ok()) << bad;
        EXPECT_EQ(refused.firstError()->place, "/checkpoint_spacing_steps") << bad;
    }
}

TEST(SavedRun, AMalformedRunNamesItsPlace) {
    const Maze maze = testing::bundledMaze();
    Simulation saving(maze, lessonParams());
    runTo(saving, 400);
    const nlohmann::json good = savedRunToJson(savedRunOf(saving));
    ASSERT_TRUE(savedRunFromJson(good).ok());
    const auto problemOf = [](nlohmann::json run) {
        const auto read = savedRunFromJson(run);
        return read.ok() ? std::string("accepted") : read.firstError()->text();
    };
    nlohmann::json run = good;
    run.erase("checkpoints");
    EXPECT_EQ(problemOf(run), "/checkpoints: missing");
    run = good;
    run["checkpoints"][0]["step"] = 5;
    EXPECT_EQ(problemOf(run), "/checkpoints/0/step: the first checkpoint must be at step 0");
    run = good;
    run["checkpoints"][0]["rng"]["engine"] = 7;
    EXPECT_EQ(problemOf(run),
              "/checkpoints/0/rng/engine: expected the generator's state as text of whole numbers");
    run["checkpoints"][0]["rng"]["engine"] = "12 not a state";
    EXPECT_EQ(problemOf(run),
              "/checkpoints/0/rng/engine: expected the generator's state as text of whole numbers");
    run = good;
    run["inputs"][0]["kind"] = "jump";
    EXPECT_EQ(problemOf(run), "/inputs/0/kind: expected params, restart_episode, q_table or tau");
    run = good;
    run["inputs"][0]["params"]["eta"] = 7;
    EXPECT_EQ(problemOf(run), "/inputs/0/params/eta: value 7 is outside (0, 1]");
    run = good;
    run["steps"] = -1;
    EXPECT_EQ(problemOf(run), "/steps: expected a whole number of 0 or more");

    // A broken generator state reads but does not replay: refused, never a crash.
    SavedRun broken = *savedRunFromJson(good);
    broken.journal.checkpoints[0].rng.engineWords = {12};
    EXPECT_FALSE(recreateRun(maze, broken).ok());

    // In an experiment file the place is the file's.
    Experiment experiment{maze, saving.params(), saving.qTable(), savedRunOf(saving), {}};
    nlohmann::json file = nlohmann::json::parse(experimentToJson(experiment));
    file["run"]["tau"] = "hot";
    const auto read = experimentFromJson(file.dump());
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.firstError()->text(), "/run/tau: expected a number");
}

}  // namespace qnav
