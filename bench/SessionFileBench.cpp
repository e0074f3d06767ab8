// An experiment file of a long run (the aim: 10^6 recorded steps save in under 64 MB and open
// in under 2 s): its size, the time to write its text, and the time to open it, which reads
// the text and re-creates every step from the run's journal (core/formats/SavedRun.h).
//
// Run: build/bin/qnav-bench --benchmark_filter=BM_ExperimentFile  (scripts/bench.sh runs all).

#include "core/formats/ExperimentFile.h"
#include "core/maze/MazeJson.h"
#include "core/runner/Simulation.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <stdexcept>

namespace {

using namespace qnav;

/// The spiral run on for 10^6 decisions over many episodes, as a long lesson left running does.
const Experiment& longRun() {
    static const Experiment experiment = [] {
        auto loaded = loadMazeFile(std::string(QNAV_MAZE_DIR) + "/spiral.json");
        if (!loaded.ok())
            throw std::runtime_error("cannot load spiral.json");
        SimulationParams params;
        params.episodes = 1'000'000;
        Simulation sim(*loaded, params);
        while (sim.stepIndex() < 1'000'000)
            sim.step();
        return Experiment{*loaded, sim.params(), sim.qTable(), savedRunOf(sim), {}};
    }();
    return experiment;
}

void BM_ExperimentFile_1e6Steps_Save(benchmark::State& state) {
    const Experiment& experiment = longRun();
    std::size_t bytes = 0;
    for (auto _ : state) {
        const std::string text = experimentToJson(experiment);
        bytes = text.size();
        benchmark::DoNotOptimize(text.data());
    }
    state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_ExperimentFile_1e6Steps_Save)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ExperimentFile_1e6Steps_Open(benchmark::State& state) {
    const std::string text = experimentToJson(longRun());
    for (auto _ : state) {
        auto read = experimentFromJson(text);
        if (!read.ok() || !read->run)
            throw std::runtime_error("the file does not read: " + read.errorText());
        auto opened = recreateRun(read->maze, *read->run);
        if (!opened.ok())
            throw std::runtime_error("the run does not replay: " + opened.errorText());
        benchmark::DoNotOptimize((*opened)->history().size());
    }
}
BENCHMARK(BM_ExperimentFile_1e6Steps_Open)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

}  // namespace
