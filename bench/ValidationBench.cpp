// How long validation takes on large mazes, generated here (not stored): a grid
// maze of 0.5 m corridors with 38,809 walls (the 38,563-wall file was of this kind) and a
// 256 x 256 micromouse maze imported at 500 mm cells. Each should validate in well under 2 s:
// validation is about n log n (NarrowPassages' sparse cell index, ReachabilityGrid's row runs).
//
// Run: build/bin/qnav-bench --benchmark_filter=Validate  (part of qnav-bench; not a test).

#include "core/maze/MazeImporters.h"
#include "core/maze/MazeValidator.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace qnav;

/// The walls of a perfect maze of rows x columns cells carved by a recursive backtracker:
/// eastWall[r][c] and northWall[r][c] are true where the cell keeps that side's wall (the west
/// and south borders are always walls).
struct CarvedGrid {
    int rows = 0, columns = 0;
    std::vector<std::vector<bool>> eastWall, northWall;
};

CarvedGrid carve(int rows, int columns, std::uint64_t seed) {
    CarvedGrid grid{rows, columns,
                    std::vector<std::vector<bool>>(static_cast<std::size_t>(rows),
                                                   std::vector<bool>(columns, true)),
                    std::vector<std::vector<bool>>(static_cast<std::size_t>(rows),
                                                   std::vector<bool>(columns, true))};
    std::mt19937_64 random(seed);
    std::vector<std::vector<bool>> visited(static_cast<std::size_t>(rows),
                                           std::vector<bool>(columns, false));
    std::vector<std::pair<int, int>> stack{{0, 0}};
    visited[0][0] = true;
    while (!stack.empty()) {
        const auto [r, c] = stack.back();
        std::vector<std::pair<int, int>> next;
        for (const auto& [dr, dc] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            const int nr = r + dr, nc = c + dc;
            if (nr >= 0 && nc >= 0 && nr < rows && nc < columns && !visited[nr][nc])
                next.emplace_back(nr, nc);
        }
        if (next.empty()) {
            stack.pop_back();
            continue;
        }
        const auto [nr, nc] = next[random() % next.size()];
        if (nr != r)
            grid.northWall[std::min(r, nr)][c] = false;
        else
            grid.eastWall[r][std::min(c, nc)] = false;
        visited[nr][nc] = true;
        stack.emplace_back(nr, nc);
    }
    return grid;
}

/// The grid as a QNav maze of unmerged wall pieces, one per cell side, as an editor or a
/// converter of another format writes them; the exit beyond the upper-right cell's east side.
Maze gridMaze(const CarvedGrid& grid, double cellM) {
    Maze maze;
    maze.name = "grid";
    auto wall = [&](double x0, double y0, double x1, double y1) {
        maze.walls.push_back({{x0 * cellM, y0 * cellM}, {x1 * cellM, y1 * cellM}});
    };
    for (int r = 0; r < grid.rows; ++r) {
        wall(0, r, 0, r + 1);
        for (int c = 0; c < grid.columns; ++c) {
            if (r == 0)
                wall(c, 0, c + 1, 0);
            const bool exitSide = r == grid.rows - 1 && c == grid.columns - 1;
            if (grid.eastWall[r][c] && !exitSide)
                wall(c + 1, r, c + 1, r + 1);
            if (grid.northWall[r][c])
                wall(c, r + 1, c + 1, r + 1);
        }
    }
    maze.start = {{cellM / 2, cellM / 2}, 0.0};
    maze.exit = {{grid.columns * cellM, (grid.rows - 1) * cellM},
                 {(grid.columns + 1) * cellM, grid.rows * cellM}};
    return maze;
}

/// The grid as micromouse text ('o' posts, "---" and '|' walls), start bottom-left, goal at the
/// upper-right cell.
std::string micromouseText(const CarvedGrid& grid) {
    std::string text;
    auto postRow = [&](int r) {  // the posts above row r - 1 (r == 0: the bottom border)
        text += 'o';
        for (int c = 0; c < grid.columns; ++c)
            text += (r == 0 || r == grid.rows || grid.northWall[r - 1][c]) ? "---o" : "   o";
        text += '\n';
    };
    for (int r = grid.rows - 1; r >= 0; --r) {
        postRow(r + 1);
        text += '|';
        for (int c = 0; c < grid.columns; ++c) {
            text += r == 0 && c == 0
                        ? " S "
                        : (r == grid.rows - 1 && c == grid.columns - 1 ? " G " : "   ");
            text += (c == grid.columns - 1 || grid.eastWall[r][c]) ? '|' : ' ';
        }
        text += '\n';
    }
    postRow(0);
    return text;
}

void validateEach(benchmark::State& state, const Maze& maze) {
    std::size_t issues = 0;
    for (auto _ : state) {
        const Issues found = validateMaze(maze);
        if (hasErrors(found))
            throw std::runtime_error("the generated maze has an error: " + found[0].message);
        issues = found.size();
        benchmark::DoNotOptimize(issues);
    }
    state.counters["walls"] = static_cast<double>(maze.walls.size());
    state.counters["warnings"] = static_cast<double>(issues);
}

void BM_ValidateGridMaze196x196At500mm(benchmark::State& state) {
    static const Maze maze = gridMaze(carve(196, 196, 14), 0.5);
    validateEach(state, maze);
}
BENCHMARK(BM_ValidateGridMaze196x196At500mm)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ValidateMicromouse256x256At500mm(benchmark::State& state) {
    static const Maze maze = [] {
        Result<Maze> imported = importMicromouseText(micromouseText(carve(256, 256, 14)), 500.0);
        if (!imported.ok())
            throw std::runtime_error("the generated micromouse text does not import: " +
                                     imported.issues.at(0).message);
        return *imported;
    }();
    validateEach(state, maze);
}
BENCHMARK(BM_ValidateMicromouse256x256At500mm)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
