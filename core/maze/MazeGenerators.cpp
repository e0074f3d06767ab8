#include "core/maze/MazeGenerators.h"

#include "core/common/Rng.h"
#include "core/maze/MazeValidator.h"

#include <cmath>
#include <stdexcept>

namespace qnav {

namespace {

/// A rigid transform with an optional mirror, applied about the origin.
struct Placement {
    bool mirrorY = false;
    double rotationRad = 0.0;
    Vec2 apply(const Vec2& p) const {
        const Vec2 q{p.x(), mirrorY ? -p.y() : p.y()};
        return toWorld({{0.0, 0.0}, rotationRad}, q);
    }
    double applyHeadingDeg(double headingDeg) const {
        return (mirrorY ? -headingDeg : headingDeg) + radToDeg(rotationRad);
    }
};

void addConeLine(Maze& maze, const Vec2& a, const Vec2& b, const SpiralSpec& spec) {
    const double length = (b - a).norm();
    const int count = std::max(1, static_cast<int>(std::round(length / spec.coneSpacingM)));
    // Cones from a to b inclusive of a, exclusive of b: the next segment starts at b.
    for (int i = 0; i < count; ++i)
        maze.cones.push_back({a + (b - a) * (static_cast<double>(i) / count), spec.coneRadiusM});
}

void addBoxLine(Maze& maze, const Vec2& a, const Vec2& b, const Vec2& outward,
                const SpiralSpec& spec) {
    const double length = (b - a).norm();
    const int count = std::max(1, static_cast<int>(std::ceil(length / spec.boxLengthM)));
    const double boxLength = length / count;
    const Vec2 along = (b - a) / length;
    const double angleDeg = radToDeg(std::atan2(along.y(), along.x()));
    for (int i = 0; i < count; ++i) {
        const Vec2 centre =
            a + along * ((i + 0.5) * boxLength) + outward * (spec.boxThicknessM / 2);
        maze.boxes.push_back({centre, {boxLength, spec.boxThicknessM}, angleDeg});
    }
}

}  // namespace

Maze makeSpiral(const SpiralSpec& spec) {
    if (spec.segments < kSpiralFewestSegments || spec.segments > kSpiralMostSegments)
        throw std::invalid_argument("a spiral has " + std::to_string(kSpiralFewestSegments) +
                                    " to " + std::to_string(kSpiralMostSegments) + " segments");
    const double widthMm = spec.corridorWidthM * 1000.0;
    if (!(widthMm >= kSpiralNarrowestCorridorMm && widthMm <= kSpiralWidestCorridorMm))
        throw std::invalid_argument("a spiral's corridor is " +
                                    std::to_string(int(kSpiralNarrowestCorridorMm)) + " to " +
                                    std::to_string(int(kSpiralWidestCorridorMm)) + " mm wide");
    const double w = spec.corridorWidthM;
    // Canonical spiral (counter-clockwise, unrotated): vertices start at (0, 0) and head east,
    // north, west, south with lengths 1, 1, 2, 2, ... w; shifted by (-w/2, -w/2) so that the
    // innermost cell is centred on the origin, where the robot starts.
    std::vector<Vec2> vertices{{-w / 2, -w / 2}};
    const Vec2 directions[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for (int k = 0; k < spec.segments; ++k)
        vertices.push_back(vertices.back() + directions[k % 4] * (w * (k / 2 + 1)));

    const Placement placement{spec.clockwise, degToRad(spec.rotationDeg)};
    Maze maze;
    maze.name = "Spiral " + std::to_string(spec.segments) + " segments, " +
                std::to_string(static_cast<int>(std::lround(w * 1000))) + " mm corridors" +
                (spec.clockwise ? ", clockwise" : "") +
                (spec.style == SpiralSpec::Style::ConesAndBoxes ? ", cones and boxes" : "");
    const int firstOuter = spec.segments - 4;  // the last loop, in boxes for the field test
    for (int k = 0; k < spec.segments; ++k) {
        const Vec2 a = placement.apply(vertices[static_cast<std::size_t>(k)]);
        const Vec2 b = placement.apply(vertices[static_cast<std::size_t>(k) + 1]);
        if (spec.style == SpiralSpec::Style::Walls) {
            maze.walls.push_back({a, b});
        } else if (k < firstOuter) {
            addConeLine(maze, a, b, spec);
        } else {
            // Outward is to the right of a counter-clockwise segment; the mirror flips it.
            const Vec2 along = (b - a).normalized();
            const Vec2 right{along.y(), -along.x()};
            addBoxLine(maze, a, b, spec.clockwise ? -right : right, spec);
        }
    }
    maze.start.positionM = {0.0, 0.0};
    maze.start.headingDeg = placement.applyHeadingDeg(90.0);
    // The mouth: between the end of the inner wall that runs beside the last segment (segment
    // N-5, parallel and one corridor inwards) and the end of the last segment.
    const Vec2 innerEnd = vertices[static_cast<std::size_t>(spec.segments - 4)];
    const Vec2 outerEnd = vertices.back();
    const Vec2 corners[4] = {
        innerEnd, outerEnd, {innerEnd.x(), outerEnd.y()}, {outerEnd.x(), innerEnd.y()}};
    Vec2 lo = placement.apply(corners[0]), hi = lo;
    for (const auto& c : corners) {
        lo = lo.cwiseMin(placement.apply(c));
        hi = hi.cwiseMax(placement.apply(c));
    }
    maze.exit = {lo, hi};
    maze.extraKeys["description"] =
        "Square spiral: the robot starts at the centre and must follow the corridor out to the "
        "exit region at the mouth.";
    return maze;
}

Maze makeCorridor(const std::vector<Vec2>& pathM, double widthM, const std::string& name) {
    if (pathM.size() < 2)
        throw std::invalid_argument("a corridor needs at least two points");
    const double h = widthM / 2.0;
    auto leftNormal = [](const Vec2& d) { return Vec2{-d.y(), d.x()}; };
    std::vector<Vec2> left, right;
    for (std::size_t i = 0; i < pathM.size(); ++i) {
        Vec2 offset;
        if (i == 0 || i + 1 == pathM.size()) {
            const Vec2 d = (i == 0 ? pathM[1] - pathM[0] : pathM[i] - pathM[i - 1]).normalized();
            offset = leftNormal(d) * h;
        } else {
            // Mitre joint: the offset lines of both legs meet on the bisector.
            const Vec2 d0 = (pathM[i] - pathM[i - 1]).normalized();
            const Vec2 d1 = (pathM[i + 1] - pathM[i]).normalized();
            const Vec2 n = (leftNormal(d0) + leftNormal(d1)).normalized();
            offset = n * (h / n.dot(leftNormal(d0)));
        }
        left.push_back(pathM[i] + offset);
        right.push_back(pathM[i] - offset);
    }
    Maze maze;
    maze.name = name;
    for (std::size_t i = 0; i + 1 < pathM.size(); ++i) {
        maze.walls.push_back({left[i], left[i + 1]});
        maze.walls.push_back({right[i], right[i + 1]});
    }
    // Close the corridor half a width behind the start.
    const Vec2 d0 = (pathM[1] - pathM[0]).normalized();
    const Vec2 back = -d0 * h;
    maze.walls.push_back({left[0], left[0] + back});
    maze.walls.push_back({right[0], right[0] + back});
    maze.walls.push_back({left[0] + back, right[0] + back});
    maze.start.positionM = pathM[0];
    maze.start.headingDeg = radToDeg(std::atan2(d0.y(), d0.x()));
    // Exit: the last corridor-width of the final leg and a corridor-width beyond its end.
    const Vec2 dn = (pathM.back() - pathM[pathM.size() - 2]).normalized();
    const Vec2 corners[4] = {left.back(), right.back(), left.back() + dn * widthM,
                             right.back() + dn * widthM};
    Vec2 lo = corners[0], hi = corners[0];
    for (const auto& c : corners) {
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
    }
    maze.exit = {lo, hi};
    return maze;
}

Maze makeOpenRoom(const Vec2& sizeM, double doorWidthM, std::uint64_t seed) {
    Maze maze;
    maze.name = "Open room with obstacles";
    const double W = sizeM.x(), H = sizeM.y();
    const double doorLo = H / 2 - doorWidthM / 2, doorHi = H / 2 + doorWidthM / 2;
    maze.walls = {{{0, 0}, {W, 0}},
                  {{W, 0}, {W, doorLo}},
                  {{W, doorHi}, {W, H}},
                  {{W, H}, {0, H}},
                  {{0, H}, {0, 0}}};
    maze.start = {{0.6, H / 2}, 0.0};
    maze.exit = {{W, doorLo}, {W + 0.6, doorHi}};
    Rng rng(seed);
    // Scatter obstacles in the middle band, keeping clear of the start and the doorway.
    for (int attempt = 0; attempt < 200 && maze.boxes.size() + maze.cones.size() < 9; ++attempt) {
        const Vec2 c{1.5 + rng.uniform01() * (W - 3.0), 0.6 + rng.uniform01() * (H - 1.2)};
        bool clear = true;
        for (const auto& b : maze.boxes)
            clear = clear && (b.centerM - c).norm() > 1.1;
        for (const auto& k : maze.cones)
            clear = clear && (k.centerM - c).norm() > 1.1;
        if (!clear)
            continue;
        if (rng.uniform01() < 0.5)
            maze.boxes.push_back({c, {0.4, 0.3}, std::round(rng.uniform01() * 8) * 22.5});
        else
            maze.cones.push_back({c, 0.12});
    }
    maze.extraKeys["description"] =
        "An open room: the robot must find the doorway in the right wall among boxes and cones.";
    return maze;
}

Maze makeGridMaze(const GridMazeSpec& spec) {
    if (spec.rows < 1 || spec.columns < 1)
        throw std::invalid_argument("a grid maze needs cells");
    if (!(spec.cellSizeM >= 0.6))
        throw std::invalid_argument("cells must be at least 0.6 m");
    const int rows = spec.rows, columns = spec.columns;
    const double c = spec.cellSizeM;
    // eastOpen[r][k]: no wall between (r, k) and (r, k + 1); northOpen likewise upwards.
    std::vector<std::vector<bool>> eastOpen(rows, std::vector<bool>(columns, false));
    std::vector<std::vector<bool>> northOpen(rows, std::vector<bool>(columns, false));
    std::vector<std::vector<bool>> visited(rows, std::vector<bool>(columns, false));
    Rng rng(spec.seed);
    // An explicit stack instead of recursion, so that large grids cannot overflow the call stack.
    std::vector<std::pair<int, int>> stack{{0, 0}};
    visited[0][0] = true;
    while (!stack.empty()) {
        const auto [r, k] = stack.back();
        std::vector<std::pair<int, int>> unvisited;
        const std::pair<int, int> steps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (const auto& [dr, dk] : steps) {
            const int nr = r + dr, nk = k + dk;
            if (nr >= 0 && nr < rows && nk >= 0 && nk < columns && !visited[nr][nk])
                unvisited.push_back({nr, nk});
        }
        if (unvisited.empty()) {
            stack.pop_back();
            continue;
        }
        const auto [nr, nk] = unvisited[rng.uniformIndex(unvisited.size())];
        if (nr != r)
            northOpen[std::min(r, nr)][k] = true;
        else
            eastOpen[r][std::min(k, nk)] = true;
        visited[nr][nk] = true;
        stack.push_back({nr, nk});
    }
    eastOpen[rows - 1][columns - 1] = true;  // the way out

    Maze maze;
    maze.name = "Grid maze " + std::to_string(rows) + " x " + std::to_string(columns) + ", seed " +
                std::to_string(spec.seed);
    // Horizontal lines y = j c (j = 0..rows): a wall piece above cell (j - 1, k) unless open.
    for (int j = 0; j <= rows; ++j) {
        int runStart = -1;
        for (int k = 0; k <= columns; ++k) {
            const bool wall = k < columns && (j == 0 || j == rows || !northOpen[j - 1][k]);
            if (wall && runStart < 0)
                runStart = k;
            if (!wall && runStart >= 0) {
                maze.walls.push_back({{runStart * c, j * c}, {k * c, j * c}});
                runStart = -1;
            }
        }
    }
    // Vertical lines x = i c (i = 0..columns): a wall piece right of cell (r, i - 1) unless open.
    for (int i = 0; i <= columns; ++i) {
        int runStart = -1;
        for (int r = 0; r <= rows; ++r) {
            const bool wall = r < rows && (i == 0 || !eastOpen[r][i - 1]);
            if (wall && runStart < 0)
                runStart = r;
            if (!wall && runStart >= 0) {
                maze.walls.push_back({{i * c, runStart * c}, {i * c, r * c}});
                runStart = -1;
            }
        }
    }
    maze.start.positionM = {c / 2, c / 2};
    maze.start.headingDeg = eastOpen[0][0] || rows == 1 ? 0.0 : 90.0;
    maze.exit = {{columns * c, (rows - 1) * c}, {columns * c + 0.8 * c, rows * c}};
    maze.extraKeys["description"] =
        "A perfect grid maze (recursive backtracker): start in the lower-left cell, exit beyond "
        "the upper-right one.";
    return maze;
}

}  // namespace qnav
