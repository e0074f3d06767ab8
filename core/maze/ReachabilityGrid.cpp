#include "core/maze/ReachabilityGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

namespace qnav {

namespace {

constexpr double kMarginM = 1.0;
/// The spans worked out on a row are widened by this, in metres, before the cells at their ends
/// are checked one by one with the exact distance test: rounding in the span cannot drop a cell.
constexpr double kSpanSlackM = 1e-6;

bool insidePolygon(const Vec2& p, const std::array<Vec2, 4>& polygon) {
    bool inside = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2& a = polygon[i];
        const Vec2& b = polygon[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            inside = !inside;
    }
    return inside;
}

/// An x range on one row; empty when lo > hi.
struct Span {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    bool empty() const { return !(lo <= hi); }
    void add(const Span& other) {
        lo = std::min(lo, other.lo);
        hi = std::max(hi, other.hi);
    }
};

/// The x range of the disc of radius `radiusM` about `centreM` on the line at `y`.
Span discSpan(const Vec2& centreM, double radiusM, double y) {
    const double dy = y - centreM.y();
    if (!(std::abs(dy) <= radiusM))
        return {};
    const double half = std::sqrt(radiusM * radiusM - dy * dy);
    return {centreM.x() - half, centreM.x() + half};
}

/// The x range of the points within `radiusM` of the segment [a, b] on the line at `y`: the two
/// end discs and the band along the segment (a convex set, so the hull of the three is exact).
Span stadiumSpan(const Vec2& a, const Vec2& b, double radiusM, double y) {
    Span span = discSpan(a, radiusM, y);
    span.add(discSpan(b, radiusM, y));
    const Vec2 d = b - a;
    const double length = d.norm();
    if (!(length > 0.0))
        return span;
    const Vec2 u = d / length;
    const double dy = y - a.y();
    // Across the segment: |u.x dy - u.y (x - a.x)| <= r; along it: 0 <= (x - a.x) u.x + dy u.y
    // <= length. Each is a range of x (or every x, or none, when its coefficient of x is 0).
    Span band{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    auto within = [&band](double coefficient, double offset, double low, double high) {
        // low <= offset + coefficient * t <= high, for t = x - a.x
        if (coefficient == 0.0) {
            if (!(offset >= low && offset <= high))
                band = {};
            return;
        }
        double t0 = (low - offset) / coefficient, t1 = (high - offset) / coefficient;
        if (t0 > t1)
            std::swap(t0, t1);
        band.lo = std::max(band.lo, t0);
        band.hi = std::min(band.hi, t1);
    };
    within(-u.y(), u.x() * dy, -radiusM, radiusM);
    within(u.x(), dy * u.y(), 0.0, length);
    if (!band.empty())
        span.add({a.x() + band.lo, a.x() + band.hi});
    return span;
}

/// The x range of the convex polygon on the line at `y`.
Span polygonSpan(const std::array<Vec2, 4>& polygon, double y) {
    Span span;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2& p = polygon[i];
        const Vec2& q = polygon[(i + 1) % polygon.size()];
        if ((p.y() - y) * (q.y() - y) > 0.0 || p.y() == q.y())
            continue;
        const double x = p.x() + (y - p.y()) * (q.x() - p.x()) / (q.y() - p.y());
        span.add({x, x});
    }
    return span;
}

/// One obstacle inflated by the clearance: the exact test of a cell centre (the dense grid's),
/// the rows it may block and its span on a row.
struct InflatedObstacle {
    enum class Kind { Wall, Box, Cone } kind = Kind::Wall;
    Vec2 a = Vec2::Zero(), b = Vec2::Zero();  ///< a wall's ends; a cone's centre in a
    std::array<Vec2, 4> corners{};            ///< a box's corners
    double radiusM = 0.0;                     ///< a cone's radius
    double clearanceM = 0.0;
    int firstRow = 0, lastRow = -1;  ///< rows to look at (a row more on each side)

    bool blocks(const Vec2& c) const {
        switch (kind) {
            case Kind::Wall:
                return pointSegmentDistance(c, a, b) < clearanceM;
            case Kind::Box:
                if (insidePolygon(c, corners))
                    return true;
                for (std::size_t i = 0; i < 4; ++i)
                    if (pointSegmentDistance(c, corners[i], corners[(i + 1) % 4]) < clearanceM)
                        return true;
                return false;
            case Kind::Cone:
                return (c - a).norm() < radiusM + clearanceM;
        }
        return false;
    }

    Span spanOnRow(double y) const {
        const double r = clearanceM + kSpanSlackM;
        Span span;
        switch (kind) {
            case Kind::Wall:
                span = stadiumSpan(a, b, r, y);
                break;
            case Kind::Box:
                span = polygonSpan(corners, y);
                for (std::size_t i = 0; i < 4; ++i)
                    span.add(stadiumSpan(corners[i], corners[(i + 1) % 4], r, y));
                break;
            case Kind::Cone:
                span = discSpan(a, radiusM + r, y);
                break;
        }
        if (!span.empty()) {
            span.lo -= kSpanSlackM;
            span.hi += kSpanSlackM;
        }
        return span;
    }

    /// The lowest and highest y the inflated obstacle reaches.
    std::pair<double, double> yRange() const {
        double lo = a.y(), hi = a.y();
        auto include = [&](const Vec2& p) {
            lo = std::min(lo, p.y());
            hi = std::max(hi, p.y());
        };
        double reach = clearanceM;
        switch (kind) {
            case Kind::Wall:
                include(b);
                break;
            case Kind::Box:
                lo = hi = corners[0].y();
                for (const Vec2& c : corners)
                    include(c);
                break;
            case Kind::Cone:
                reach += radiusM;
                break;
        }
        return {lo - reach - kSpanSlackM, hi + reach + kSpanSlackM};
    }
};

std::vector<InflatedObstacle> inflatedObstacles(const Maze& maze, double clearanceM) {
    std::vector<InflatedObstacle> obstacles;
    obstacles.reserve(maze.walls.size() + maze.boxes.size() + maze.cones.size());
    for (const Wall& wall : maze.walls) {
        InflatedObstacle o;
        o.kind = InflatedObstacle::Kind::Wall;
        o.a = wall.fromM;
        o.b = wall.toM;
        o.clearanceM = clearanceM;
        obstacles.push_back(o);
    }
    for (const Box& box : maze.boxes) {
        InflatedObstacle o;
        o.kind = InflatedObstacle::Kind::Box;
        o.corners = box.corners();
        o.clearanceM = clearanceM;
        obstacles.push_back(o);
    }
    for (const Cone& cone : maze.cones) {
        InflatedObstacle o;
        o.kind = InflatedObstacle::Kind::Cone;
        o.a = cone.centerM;
        o.radiusM = cone.radiusM;
        o.clearanceM = clearanceM;
        obstacles.push_back(o);
    }
    return obstacles;
}

/// Union-find over the runs, with path halving.
std::int32_t findRoot(std::vector<std::int32_t>& parent, std::int32_t i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
        auto& up = parent[static_cast<std::size_t>(i)];
        up = parent[static_cast<std::size_t>(up)];
        i = up;
    }
    return i;
}

}  // namespace

ReachabilityGrid::ReachabilityGrid(const Maze& maze, double clearanceM, double cellM)
    : cellM_(cellM) {
    Vec2 lo, hi;
    maze.bounds(lo, hi);
    lo -= Vec2{kMarginM, kMarginM};
    hi += Vec2{kMarginM, kMarginM};
    const Vec2 extent = hi - lo;
    originM_ = lo;
    const double columns = std::ceil(extent.x() / cellM_), rows = std::ceil(extent.y() / cellM_);
    if (!(columns <= kMaxCellsPerSide && rows <= kMaxCellsPerSide)) {
        checked_ = false;  // also for a NaN or infinite extent
        return;
    }
    columns_ = std::max(1, static_cast<int>(columns));
    rows_ = std::max(1, static_cast<int>(rows));
    buildRuns(maze, clearanceM);
    if (!checked_)
        return;
    joinRows();
    findStart(maze.start.positionM);
    exitReachable_ = exitHasReachedCell(maze.exit);
}

Vec2 ReachabilityGrid::cellCentre(int column, int row) const {
    return originM_ + Vec2{(column + 0.5) * cellM_, (row + 0.5) * cellM_};
}

void ReachabilityGrid::buildRuns(const Maze& maze, double clearanceM) {
    std::vector<InflatedObstacle> obstacles = inflatedObstacles(maze, clearanceM);
    // The rows whose centre may lie in each obstacle, one more on each side for rounding.
    std::size_t crossings = 0;
    auto rowOf = [this](double y) {
        const double row = (y - originM_.y()) / cellM_ - 0.5;
        return static_cast<int>(std::clamp(row, -2.0, static_cast<double>(rows_) + 1.0));
    };
    for (InflatedObstacle& o : obstacles) {
        const auto [yLo, yHi] = o.yRange();
        o.firstRow = std::max(0, rowOf(yLo) - 1);
        o.lastRow = std::min(rows_ - 1, rowOf(yHi) + 1);
        if (o.lastRow >= o.firstRow)
            crossings += static_cast<std::size_t>(o.lastRow - o.firstRow + 1);
    }
    if (crossings > kMaxRowCrossings) {
        checked_ = false;
        return;
    }
    std::sort(obstacles.begin(), obstacles.end(),
              [](const InflatedObstacle& x, const InflatedObstacle& y) {
                  return x.firstRow < y.firstRow;
              });

    // Sweep the rows with the obstacles that cross each: their blocked columns, merged, leave
    // the free runs.
    rowStart_.assign(static_cast<std::size_t>(rows_) + 1, 0);
    std::vector<const InflatedObstacle*> active;
    std::vector<Run> blockedColumns;
    std::size_t next = 0;
    for (int row = 0; row < rows_; ++row) {
        while (next < obstacles.size() && obstacles[next].firstRow <= row) {
            if (obstacles[next].lastRow >= row)
                active.push_back(&obstacles[next]);
            ++next;
        }
        std::erase_if(active, [row](const InflatedObstacle* o) { return o->lastRow < row; });
        blockedColumns.clear();
        const double y = cellCentre(0, row).y();
        for (const InflatedObstacle* o : active) {
            const Span span = o->spanOnRow(y);
            if (span.empty())
                continue;
            auto columnOf = [this](double x) {
                const double column = (x - originM_.x()) / cellM_ - 0.5;
                return static_cast<int>(std::clamp(column, -1.0, static_cast<double>(columns_)));
            };
            // The columns whose centres the span holds, then its ends checked cell by cell.
            int first = std::max(0, columnOf(span.lo));
            int last = std::min(columns_ - 1, columnOf(span.hi) + 1);
            auto blocks = [&](int column) { return o->blocks(cellCentre(column, row)); };
            while (first <= last && !blocks(first))
                ++first;
            if (first > last)
                continue;
            while (!blocks(last))
                --last;
            while (first > 0 && blocks(first - 1))
                --first;
            while (last < columns_ - 1 && blocks(last + 1))
                ++last;
            blockedColumns.push_back({first, last});
        }
        std::sort(blockedColumns.begin(), blockedColumns.end(),
                  [](const Run& left, const Run& right) { return left.first < right.first; });
        std::int32_t freeFrom = 0;
        for (const Run& blocked : blockedColumns) {
            if (blocked.first > freeFrom)
                runs_.push_back({freeFrom, blocked.first - 1});
            freeFrom = std::max(freeFrom, blocked.last + 1);
        }
        if (freeFrom < columns_)
            runs_.push_back({freeFrom, columns_ - 1});
        rowStart_[static_cast<std::size_t>(row) + 1] = runs_.size();
    }
}

void ReachabilityGrid::joinRows() {
    std::vector<std::int32_t> parent(runs_.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (int row = 1; row < rows_; ++row) {
        std::size_t below = rowStart_[static_cast<std::size_t>(row) - 1];
        std::size_t here = rowStart_[static_cast<std::size_t>(row)];
        const std::size_t belowEnd = here, hereEnd = rowStart_[static_cast<std::size_t>(row) + 1];
        while (below < belowEnd && here < hereEnd) {
            const Run& b = runs_[below];
            const Run& h = runs_[here];
            if (b.first <= h.last && h.first <= b.last) {
                const auto rootB = findRoot(parent, static_cast<std::int32_t>(below));
                const auto rootH = findRoot(parent, static_cast<std::int32_t>(here));
                parent[static_cast<std::size_t>(std::max(rootB, rootH))] = std::min(rootB, rootH);
            }
            if (b.last < h.last)
                ++below;
            else
                ++here;
        }
    }
    component_.resize(runs_.size());
    for (std::size_t i = 0; i < runs_.size(); ++i)
        component_[i] = findRoot(parent, static_cast<std::int32_t>(i));
}

void ReachabilityGrid::findStart(const Vec2& startM) {
    const double c = std::floor((startM.x() - originM_.x()) / cellM_);
    const double r = std::floor((startM.y() - originM_.y()) / cellM_);
    if (!(c >= 0 && r >= 0 && c < columns_ && r < rows_))
        return;
    startColumn_ = static_cast<int>(c);
    startRow_ = static_cast<int>(r);
    auto addComponentAt = [this](int column, int row) {
        if (column < 0 || row < 0 || column >= columns_ || row >= rows_)
            return;
        const std::int64_t run = runAt(column, row);
        if (run >= 0)
            startComponents_.push_back(component_[static_cast<std::size_t>(run)]);
    };
    // The start cell may be blocked by rounding when the robot starts close to a wall; the
    // flood fill then starts from its free neighbours.
    addComponentAt(startColumn_, startRow_);
    if (startComponents_.empty()) {
        addComponentAt(startColumn_ + 1, startRow_);
        addComponentAt(startColumn_ - 1, startRow_);
        addComponentAt(startColumn_, startRow_ + 1);
        addComponentAt(startColumn_, startRow_ - 1);
    }
}

bool ReachabilityGrid::exitHasReachedCell(const ExitRegion& exit) const {
    for (int row = 0; row < rows_; ++row) {
        const double y = cellCentre(0, row).y();
        if (y < exit.minM.y())
            continue;
        if (y > exit.maxM.y())
            break;
        if (row == startRow_ && exit.contains(cellCentre(startColumn_, row)))
            return true;
        for (std::size_t i = rowStart_[static_cast<std::size_t>(row)];
             i < rowStart_[static_cast<std::size_t>(row) + 1]; ++i) {
            if (!runReached(static_cast<std::int64_t>(i)))
                continue;
            // The run's cells inside the exit: its first and last centres against the exit's x
            // range (the centres between lie between).
            const Run& run = runs_[i];
            const double firstX = cellCentre(run.first, row).x();
            const double lastX = cellCentre(run.last, row).x();
            if (lastX < exit.minM.x() || firstX > exit.maxM.x())
                continue;
            const double column = std::ceil((exit.minM.x() - originM_.x()) / cellM_ - 0.5);
            int c = static_cast<int>(
                std::clamp(column, static_cast<double>(run.first), static_cast<double>(run.last)));
            while (c > run.first && cellCentre(c - 1, row).x() >= exit.minM.x())
                --c;
            while (c < run.last && cellCentre(c, row).x() < exit.minM.x())
                ++c;
            if (exit.contains(cellCentre(c, row)))
                return true;
        }
    }
    return false;
}

std::int64_t ReachabilityGrid::runAt(int column, int row) const {
    const auto begin =
        runs_.begin() + static_cast<std::ptrdiff_t>(rowStart_[static_cast<std::size_t>(row)]);
    const auto end =
        runs_.begin() + static_cast<std::ptrdiff_t>(rowStart_[static_cast<std::size_t>(row) + 1]);
    // The first run ending at or after the column; it holds the column if it starts by it.
    const auto it =
        std::lower_bound(begin, end, column, [](const Run& run, int c) { return run.last < c; });
    if (it == end || it->first > column)
        return -1;
    return it - runs_.begin();
}

bool ReachabilityGrid::runReached(std::int64_t run) const {
    if (run < 0)
        return false;
    const std::int32_t component = component_[static_cast<std::size_t>(run)];
    return std::find(startComponents_.begin(), startComponents_.end(), component) !=
           startComponents_.end();
}

bool ReachabilityGrid::blocked(int column, int row) const {
    return checked_ && runAt(column, row) < 0;
}

bool ReachabilityGrid::reached(int column, int row) const {
    if (!checked_)
        return false;
    if (column == startColumn_ && row == startRow_)
        return true;
    return runReached(runAt(column, row));
}

bool ReachabilityGrid::reachedNear(const Vec2& pointM) const {
    const double c = std::floor((pointM.x() - originM_.x()) / cellM_);
    const double r = std::floor((pointM.y() - originM_.y()) / cellM_);
    if (!(c >= -1 && r >= -1 && c <= columns_ && r <= rows_))
        return false;
    for (int row = static_cast<int>(r) - 1; row <= static_cast<int>(r) + 1; ++row)
        for (int column = static_cast<int>(c) - 1; column <= static_cast<int>(c) + 1; ++column)
            if (column >= 0 && row >= 0 && column < columns_ && row < rows_ && reached(column, row))
                return true;
    return false;
}

}  // namespace qnav
