#include "core/maze/NarrowPassages.h"

#include "core/maze/SparseCellIndex.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <optional>

namespace qnav {

namespace {

/// A third obstacle closer than this to a passage blocks it (it lies on or crosses the gap).
constexpr double kBlockingDistanceM = 1e-3;
/// The ends of a passage sit on its two obstacles; an obstacle joined to one of them there (a
/// wall meeting it at a corner) touches the gap's end without blocking the gap.
constexpr double kPassageEndMarginM = 5e-3;
/// The shapes are filed a little farther out than any query looks, against rounding.
constexpr double kFilingSlackM = 1e-3;

struct Segment {
    Vec2 a;
    Vec2 b;
};

/// An obstacle as segments with a radius around them (a cone is one point with its radius), plus
/// a box's outline: something inside a box leaves no passage to it.
struct Shape {
    std::string place;
    std::vector<Segment> segments;
    double radiusM = 0.0;
    bool hasOutline = false;
    std::array<Vec2, 4> outline{};
    Vec2 lowM;  ///< bounding box, radius included
    Vec2 highM;
};

struct Gap {
    Vec2 onFirstM = Vec2::Zero();
    Vec2 onSecondM = Vec2::Zero();
    double widthM = std::numeric_limits<double>::infinity();
};

std::string pointer(const char* array, std::size_t i) {
    return std::string("/") + array + "/" + std::to_string(i);
}

Shape makeShape(std::string place, std::vector<Segment> segments, double radiusM) {
    Shape shape{std::move(place), std::move(segments), radiusM, false, {}, {}, {}};
    shape.lowM = shape.highM = shape.segments.front().a;
    for (const Segment& s : shape.segments)
        for (const Vec2& p : {s.a, s.b}) {
            shape.lowM = shape.lowM.cwiseMin(p);
            shape.highM = shape.highM.cwiseMax(p);
        }
    shape.lowM -= Vec2::Constant(radiusM);
    shape.highM += Vec2::Constant(radiusM);
    return shape;
}

/// The obstacles, leaving out degenerate ones (the validator reports those as errors).
std::vector<Shape> shapesOf(const Maze& maze) {
    std::vector<Shape> shapes;
    for (std::size_t i = 0; i < maze.walls.size(); ++i) {
        const Wall& wall = maze.walls[i];
        if (wall.fromM != wall.toM)
            shapes.push_back(makeShape(pointer("walls", i), {{wall.fromM, wall.toM}}, 0.0));
    }
    for (std::size_t i = 0; i < maze.boxes.size(); ++i) {
        const Box& box = maze.boxes[i];
        if (!(box.sizeM.x() > 0.0) || !(box.sizeM.y() > 0.0))
            continue;
        const auto c = box.corners();
        Shape shape = makeShape(pointer("boxes", i),
                                {{c[0], c[1]}, {c[1], c[2]}, {c[2], c[3]}, {c[3], c[0]}}, 0.0);
        shape.hasOutline = true;
        shape.outline = c;
        shapes.push_back(std::move(shape));
    }
    for (std::size_t i = 0; i < maze.cones.size(); ++i) {
        const Cone& cone = maze.cones[i];
        if (cone.radiusM > 0.0)
            shapes.push_back(
                makeShape(pointer("cones", i), {{cone.centerM, cone.centerM}}, cone.radiusM));
    }
    return shapes;
}

Vec2 closestOnSegment(const Vec2& p, const Segment& s) {
    const Vec2 ab = s.b - s.a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - s.a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return s.a + t * ab;
}

/// The closest points of two segments (width 0 when they cross).
Gap closestBetween(const Segment& s, const Segment& t) {
    if (segmentsIntersect(s.a, s.b, t.a, t.b))
        return {s.a, s.a, 0.0};
    Gap best;
    auto consider = [&best](const Vec2& onFirst, const Vec2& onSecond) {
        const double d = (onSecond - onFirst).norm();
        if (d < best.widthM)
            best = {onFirst, onSecond, d};
    };
    consider(s.a, closestOnSegment(s.a, t));
    consider(s.b, closestOnSegment(s.b, t));
    consider(closestOnSegment(t.a, s), t.a);
    consider(closestOnSegment(t.b, s), t.b);
    // Parallel segments side by side are closest all along their overlap: take its middle, the
    // middle of the corridor they make, rather than one end of it.
    const Vec2 along = s.b - s.a;
    const double length = along.norm();
    if (length > 0.0 && std::abs(cross2(along / length, t.b - t.a)) < 1e-9) {
        const Vec2 u = along / length;
        const double t0 = std::min((t.a - s.a).dot(u), (t.b - s.a).dot(u));
        const double t1 = std::max((t.a - s.a).dot(u), (t.b - s.a).dot(u));
        const double from = std::max(0.0, t0), to = std::min(length, t1);
        if (to > from) {
            const Vec2 onFirst = s.a + u * ((from + to) / 2);
            best = {onFirst, closestOnSegment(onFirst, t), best.widthM};
        }
    }
    return best;
}

bool insideOutline(const Shape& box, const Shape& other) {
    return box.hasOutline && pointInConvex(other.segments.front().a, box.outline);
}

/// The shortest segment between the two obstacles' surfaces; width 0 when they touch.
Gap surfaceGap(const Shape& first, const Shape& second) {
    if (insideOutline(first, second) || insideOutline(second, first))
        return {first.lowM, first.lowM, 0.0};
    Gap best;
    for (const Segment& s : first.segments)
        for (const Segment& t : second.segments) {
            const Gap gap = closestBetween(s, t);
            if (gap.widthM < best.widthM)
                best = gap;
        }
    const double radii = first.radiusM + second.radiusM;
    if (best.widthM <= radii)
        return {best.onFirstM, best.onFirstM, 0.0};
    const Vec2 direction = (best.onSecondM - best.onFirstM) / best.widthM;
    return {best.onFirstM + first.radiusM * direction, best.onSecondM - second.radiusM * direction,
            best.widthM - radii};
}

bool boxesApart(const Vec2& lowA, const Vec2& highA, const Vec2& lowB, const Vec2& highB,
                double marginM) {
    return lowB.x() > highA.x() + marginM || lowA.x() > highB.x() + marginM ||
           lowB.y() > highA.y() + marginM || lowA.y() > highB.y() + marginM;
}

/// The distance from `pointM` to the nearest obstacle surface (0 inside a box), or something
/// above `enoughM` when every obstacle is farther than that. `enoughM` must not exceed the reach
/// the shapes were filed with.
double clearanceAt(const Vec2& pointM, const std::vector<Shape>& shapes,
                   const SparseCellIndex& near, double enoughM) {
    double nearest = std::numeric_limits<double>::infinity();
    bool inside = false;
    near.forEachItemNear(pointM, pointM, [&](std::int32_t k) {
        const Shape& shape = shapes[static_cast<std::size_t>(k)];
        if (inside || boxesApart(pointM, pointM, shape.lowM, shape.highM, enoughM))
            return;
        if (shape.hasOutline && pointInConvex(pointM, shape.outline)) {
            inside = true;
            return;
        }
        for (const Segment& s : shape.segments)
            nearest = std::min(nearest, pointSegmentDistance(pointM, s.a, s.b) - shape.radiusM);
    });
    return inside ? 0.0 : nearest;
}

/// The two points `roomM` off the middle of the gap, across it; empty when one has no room.
std::optional<std::array<Vec2, 2>> sidesWithRoom(const Gap& gap, const std::vector<Shape>& shapes,
                                                 const SparseCellIndex& near, double roomM) {
    const Vec2 along = (gap.onSecondM - gap.onFirstM) / gap.widthM;
    const Vec2 across{-along.y(), along.x()};
    const Vec2 middle = (gap.onFirstM + gap.onSecondM) / 2.0;
    const std::array<Vec2, 2> sides{middle + roomM * across, middle - roomM * across};
    for (const Vec2& side : sides)
        if (clearanceAt(side, shapes, near, roomM) < roomM)
            return std::nullopt;
    return sides;
}

/// True when an obstacle other than the two the gap joins lies on or across it.
bool gapBlocked(const Gap& gap, std::size_t first, std::size_t second,
                const std::vector<Shape>& shapes, const SparseCellIndex& near) {
    const Vec2 along = (gap.onSecondM - gap.onFirstM) / gap.widthM;
    const double margin = std::min(kPassageEndMarginM, gap.widthM / 4.0);
    const Segment inner{gap.onFirstM + margin * along, gap.onSecondM - margin * along};
    const Vec2 low = inner.a.cwiseMin(inner.b), high = inner.a.cwiseMax(inner.b);
    bool blocked = false;
    near.forEachItemNear(low, high, [&](std::int32_t item) {
        const auto k = static_cast<std::size_t>(item);
        const Shape& shape = shapes[k];
        if (blocked || k == first || k == second ||
            boxesApart(low, high, shape.lowM, shape.highM, kBlockingDistanceM))
            return;
        if (shape.hasOutline && pointInConvex(inner.a, shape.outline)) {
            blocked = true;
            return;
        }
        for (const Segment& s : shape.segments)
            if (segmentSegmentDistance(inner.a, inner.b, s.a, s.b) - shape.radiusM <
                kBlockingDistanceM)
                blocked = true;
    });
    return blocked;
}

/// The shapes filed by where they reach: every point within `reachM` of a shape's surface (and
/// inside a box) is in a cell that lists it.
SparseCellIndex shapeIndex(const std::vector<Shape>& shapes, double reachM) {
    SparseCellIndex index(2.0 * reachM);
    for (std::size_t k = 0; k < shapes.size(); ++k) {
        const auto item = static_cast<std::int32_t>(k);
        const Shape& shape = shapes[k];
        for (const Segment& s : shape.segments)
            index.addSegment(item, s.a, s.b, reachM + shape.radiusM);
        if (shape.hasOutline)
            index.addArea(item, shape.lowM, shape.highM);
    }
    index.finish();
    return index;
}

}  // namespace

std::vector<Passage> findNarrowPassages(const Maze& maze, double minWidthM, double maxWidthM,
                                        double roomM) {
    const std::vector<Shape> shapes = shapesOf(maze);
    // Two shapes less than maxWidthM apart are both within maxWidthM / 2 of a point between
    // them, so both are filed under its cell; the queries below look no farther than roomM or
    // kBlockingDistanceM.
    const double reachM = std::max({maxWidthM / 2.0, roomM, kBlockingDistanceM}) + kFilingSlackM;
    const SparseCellIndex near = shapeIndex(shapes, reachM);
    // The passages are listed narrowest first, and those of one width in the order of a sweep
    // over the shapes by their left edge (the order of the first version, kept so that the
    // warnings do not change).
    std::vector<std::size_t> byLeft(shapes.size());
    std::iota(byLeft.begin(), byLeft.end(), std::size_t{0});
    std::sort(byLeft.begin(), byLeft.end(), [&shapes](std::size_t a, std::size_t b) {
        return shapes[a].lowM.x() < shapes[b].lowM.x();
    });
    std::vector<std::size_t> sweepRank(shapes.size());
    for (std::size_t k = 0; k < byLeft.size(); ++k)
        sweepRank[byLeft[k]] = k;
    struct Found {
        Passage passage;
        std::pair<std::size_t, std::size_t> sweepOrder;
    };
    std::vector<Found> found;
    for (const auto& [i, j] : near.pairsSharingACell()) {
        // The first obstacle of a passage is the one earlier in the shape (file) order.
        const auto first = static_cast<std::size_t>(i), second = static_cast<std::size_t>(j);
        const Shape& a = shapes[first];
        const Shape& b = shapes[second];
        if (boxesApart(a.lowM, a.highM, b.lowM, b.highM, maxWidthM))
            continue;
        const Gap gap = surfaceGap(a, b);
        if (gap.widthM < minWidthM || gap.widthM >= maxWidthM ||
            gapBlocked(gap, first, second, shapes, near))
            continue;
        const auto sides = sidesWithRoom(gap, shapes, near, roomM);
        if (!sides)
            continue;
        found.push_back({{a.place, b.place, gap.onFirstM, gap.onSecondM, *sides},
                         std::minmax(sweepRank[first], sweepRank[second])});
    }
    std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) {
        const double wx = x.passage.widthM(), wy = y.passage.widthM();
        return wx != wy ? wx < wy : x.sweepOrder < y.sweepOrder;
    });
    std::vector<Passage> passages;
    passages.reserve(found.size());
    for (Found& f : found)
        passages.push_back(std::move(f.passage));
    return passages;
}

}  // namespace qnav
