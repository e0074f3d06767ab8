// GUI costs that must stay well under a 16 ms frame: one frame at "as fast as possible" (the
// simulation's share, the views' update and the maze view's repaint), and one chart refresh with
// 10^6 steps recorded (new steps folded in, series replaced, the chart repainted).
//
// Run with QT_QPA_PLATFORM=offscreen build/bin/qnav-gui-bench (scripts/bench.sh does).

#include "core/maze/MazeJson.h"
#include "core/runner/History.h"
#include "core/runner/Simulation.h"
#include "widgets/charts/HistoryCharts.h"
#include "widgets/charts/HistorySeries.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/MazeView.h"
#include "widgets/scene/TrailItem.h"
#include "widgets/session/RunPresenter.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"

#include <benchmark/benchmark.h>
#include <QApplication>
#include <QChartView>
#include <QImage>
#include <QPainter>

#include <QElapsedTimer>
#include <algorithm>
#include <memory>
#include <random>

namespace {

using namespace qnav;

void BM_FrameAtFastestSpeed(benchmark::State& state) {
    MainWindow window;
    const int width = static_cast<int>(state.range(1));
    window.resize(width, width * 5 / 8);
    window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr, OnFailure::Quiet);
    window.show();
    QCoreApplication::processEvents();
    auto* controller = window.controller();
    controller->setSpeedIndex(static_cast<int>(SimulationController::speeds().size()) - 1);
    controller->setPauseAtEpisodeEnd(false);
    controller->run();  // running: charts refresh on their own timer, not in the frame
    const bool withTrail = state.range(0) != 0;
    if (!withTrail)
        window.findChild<MazeScene*>()->trail()->setVisible(false);
    QWidget* viewport = window.mazeView()->viewport();
    double simulatingMs = 0, advanceMs = 0, renderMs = 0, slowestMs = 0;
    std::size_t decisions = 0;
    for (auto _ : state) {
        const std::size_t before = controller->simulation().history().size();
        QElapsedTimer t;
        t.start();
        controller->advanceFrame(0.016);  // simulate within the budget; views update on its signals
        const auto a = t.nsecsElapsed();
        // The frame's paint event, into the window's backing store; the view reports its cost
        // to the controller, whose simulating budget follows it (SimulationController).
        viewport->repaint();
        advanceMs += static_cast<double>(a) / 1e6;
        renderMs += static_cast<double>(t.nsecsElapsed() - a) / 1e6;
        slowestMs = std::max(slowestMs, static_cast<double>(t.nsecsElapsed()) / 1e6);
        simulatingMs += controller->lastFrameWorkMs();
        decisions += controller->simulation().history().size() - before;
    }
    state.counters["simulating_ms_per_frame"] =
        simulatingMs / static_cast<double>(state.iterations());
    state.counters["sim_and_views_ms"] = advanceMs / static_cast<double>(state.iterations());
    state.counters["maze_repaint_ms"] = renderMs / static_cast<double>(state.iterations());
    state.counters["decisions_per_frame"] =
        static_cast<double>(decisions) / static_cast<double>(state.iterations());
    state.counters["slowest_frame_ms"] = slowestMs;
    state.counters["budget_ms"] = controller->frameBudgetMs();
}
// Arguments: the trail shown (1, as the GUI starts) or hidden (0), to see what the trail costs;
// the window's width (1600 x 1000 as the GUI starts; 2560 x 1600 as on a large monitor, where the
// repaint costs more and the simulating budget shrinks).
BENCHMARK(BM_FrameAtFastestSpeed)
    ->ArgNames({"trail", "width"})
    ->Args({1, 1600})
    ->Args({0, 1600})
    ->Args({1, 2560})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

/// A history of `count` steps with the Q-table changing as a learner's would.
History syntheticHistory(std::size_t count) {
    History history;
    history.beginEpisode(1, std::vector<double>(18, 0.0));
    std::mt19937_64 rng(5);
    std::vector<double> q(18, 0.0);
    for (std::size_t i = 0; i < count; ++i) {
        StepRecord r;
        r.state = static_cast<std::uint8_t>(rng() % 6);
        r.action = static_cast<Action>(rng() % 4);
        r.tau = 0.6;
        r.reward = static_cast<double>(static_cast<int>(rng() % 9) - 3);
        if (r.action != Action::Backward) {
            double& cell = q[r.state * 3u + static_cast<unsigned>(r.action)];
            cell = 0.5 * cell + 0.5 * r.reward;
            r.update = cell;
            r.flags = StepRecord::kLearned;
        }
        history.append(r);
    }
    return history;
}

/// A real run of `count` decisions on the spiral with the default parameters (episodes restart,
/// the Q-table carries over), as the GUI would have recorded it.
const History& realHistory(std::size_t count) {
    static std::unique_ptr<Simulation> simulation;
    if (!simulation) {
        auto loaded = loadMazeFile(std::string(QNAV_MAZE_DIR) + "/spiral.json");
        SimulationParams params;
        params.episodes = 1'000'000;
        simulation = std::make_unique<Simulation>(*loaded.value, params);
        while (simulation->history().size() < count)
            simulation->step();
    }
    return simulation->history();
}

/// Copies the steps [0, count) of `source` into a fresh history with the same episodes.
void copyPrefix(const History& source, std::size_t count, History& target) {
    target.clear();
    QTableCursor before(source);  // the table each episode began with
    for (const auto& e : source.episodes()) {
        if (e.firstStep >= count)
            break;
        if (e.firstStep > 0)
            before.seek(e.firstStep - 1);
        target.beginEpisode(e.episode, before.table().values());
        for (std::size_t i = e.firstStep; i < std::min(count, e.firstStep + e.stepCount); ++i)
            target.append(source.steps()[i]);
    }
}

/// One chart refresh with ~10^6 steps recorded: fold in the steps a run at the fastest speed adds
/// between two refreshes (RunPresenter::kChartRefreshMs = 250 ms of ~250 decisions per 16 ms frame,
/// about 4000), replace the visible chart's series, repaint the chart view as the GUI does
/// (antialiased). Reports the mean and the slowest refresh.
/// Refreshes per benchmark: each adds new steps, and the source histories hold 1.4 10^6.
constexpr int kRefreshes = 90;

void chartRefresh(benchmark::State& state, const History& source, HistoryCharts::Figure figure) {
    constexpr std::size_t kSteps = 1'000'000;
    History growing;
    copyPrefix(source, kSteps, growing);
    HistorySeries series;
    const StateEncoder encoder(StateEncoding::Rank, 300, 1000);
    series.consume(growing, 6);
    HistoryCharts charts;
    QChartView view(charts.chart(figure));
    view.setRenderHint(QPainter::Antialiasing);  // as ChartsPanel's chart views
    view.resize(1100, 300);  // wider than the charts dock of a 1600 x 1000 window
    view.show();
    QCoreApplication::processEvents();
    constexpr int kStepsPerRefresh = 4000;
    std::size_t next = kSteps;
    double updateMs = 0, renderMs = 0;
    std::vector<double> refreshMs;
    QTableCursor before(source);
    for (auto _ : state) {
        QElapsedTimer t;
        t.start();
        for (int k = 0; k < kStepsPerRefresh && next < source.size(); ++k) {
            if (growing.episodes().size() < source.episodes().size() &&
                next == source.episodes()[growing.episodes().size()].firstStep) {
                const auto& e = source.episodes()[growing.episodes().size()];
                before.seek(e.firstStep - 1);
                growing.beginEpisode(e.episode, before.table().values());
            }
            growing.append(source.steps()[next++]);
        }
        series.consume(growing, 6);
        charts.update(series, encoder, HistoryCharts::figureBit(figure));
        const auto updated = t.nsecsElapsed();
        view.viewport()->repaint();  // a real paint event, into the window's backing store
        updateMs += static_cast<double>(updated) / 1e6;
        renderMs += static_cast<double>(t.nsecsElapsed() - updated) / 1e6;
        refreshMs.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["update_ms"] = updateMs / n;
    state.counters["render_ms"] = renderMs / n;
    // The first refresh lays the chart out and draws everything once; the rest are the steady
    // state. The slowest one includes the full redraws after an axis range change.
    refreshMs.erase(refreshMs.begin());
    std::sort(refreshMs.begin(), refreshMs.end());
    state.counters["median_refresh_ms"] = refreshMs[refreshMs.size() / 2];
    state.counters["slowest_refresh_ms"] = refreshMs.back();
    state.counters["steps_recorded"] = static_cast<double>(growing.size());
    state.counters["full_redraws"] = charts.fullRedrawCount(figure);
    std::size_t points = 0;
    for (int s = 0; s < 6; ++s)
        for (int a = 0; a < 3; ++a)
            points += static_cast<std::size_t>(series.q(s, a).points().size());
    state.counters["q_points_drawn"] = static_cast<double>(points);
}

void BM_ChartRefresh_RealRun_1e6Steps_AllQValues(benchmark::State& state) {
    chartRefresh(state, realHistory(1'400'000), HistoryCharts::Figure::AllQValues);
}
BENCHMARK(BM_ChartRefresh_RealRun_1e6Steps_AllQValues)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(kRefreshes);

void BM_ChartRefresh_RealRun_1e6Steps_Actions(benchmark::State& state) {
    chartRefresh(state, realHistory(1'400'000), HistoryCharts::Figure::Actions);
}
BENCHMARK(BM_ChartRefresh_RealRun_1e6Steps_Actions)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(kRefreshes);

/// Worst case: every Q-value jumps across its whole range in every bucket (random rewards).
void BM_ChartRefresh_WorstCase_1e6Steps_AllQValues(benchmark::State& state) {
    static const History synthetic = syntheticHistory(1'400'000);
    chartRefresh(state, synthetic, HistoryCharts::Figure::AllQValues);
}
BENCHMARK(BM_ChartRefresh_WorstCase_1e6Steps_AllQValues)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(kRefreshes);

}  // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM",
            qgetenv("QT_QPA_PLATFORM").isEmpty() ? "offscreen" : qgetenv("QT_QPA_PLATFORM"));
    QApplication app(argc, argv);
    QApplication::setOrganizationName("QNav-bench");  // keep the user's settings out of it
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
