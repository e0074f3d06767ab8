#include "core/physics/StaticShapeIndex.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qnav {

namespace {

/// Shapes are filed under every cell their bounding box overlaps, widened by this much, so that
/// a point found on a shape in single precision is always in a cell that lists it.
constexpr float kFilingMarginM = 1e-3f;
/// The grid's cells: about this side, larger for very large mazes (at most kMaxCellsPerSide).
constexpr float kCellM = 0.7f;
constexpr int kMaxCellsPerSide = 1024;

b2AABB shapeBox(const b2Shape& shape, const b2Transform& transform) {
    b2AABB box;
    shape.ComputeAABB(&box, transform, 0);
    return box;
}

}  // namespace

StaticShapeIndex::StaticShapeIndex(std::vector<const b2Shape*> shapes, const b2Transform& transform)
    : shapes_(std::move(shapes)), transform_(transform), testedStamp_(shapes_.size(), 0) {
    if (shapes_.empty()) {
        cellStart_.assign(2, 0);
        return;
    }
    edges_.resize(shapes_.size());
    isEdge_.assign(shapes_.size(), 0);
    for (std::size_t i = 0; i < shapes_.size(); ++i) {
        if (shapes_[i]->GetType() != b2Shape::e_edge)
            continue;
        const auto* edgeShape = static_cast<const b2EdgeShape*>(shapes_[i]);
        EdgeForRays& edge = edges_[i];
        edge.v1 = edgeShape->m_vertex1;
        edge.v2 = edgeShape->m_vertex2;
        edge.along = edge.v2 - edge.v1;
        edge.normal.Set(edge.along.y, -edge.along.x);
        edge.normal.Normalize();
        edge.alongSquared = b2Dot(edge.along, edge.along);
        edge.oneSided = edgeShape->m_oneSided;
        isEdge_[i] = 1;
    }
    std::vector<b2AABB>& boxes = boxes_;
    b2AABB bounds = shapeBox(*shapes_.front(), transform_);
    for (const b2Shape* shape : shapes_) {
        b2AABB box = shapeBox(*shape, transform_);
        box.lowerBound -= b2Vec2(kFilingMarginM, kFilingMarginM);
        box.upperBound += b2Vec2(kFilingMarginM, kFilingMarginM);
        boxes.push_back(box);
        bounds.Combine(box);
    }
    const b2Vec2 extent = bounds.upperBound - bounds.lowerBound;
    cellM_ = std::max(kCellM, std::max(extent.x, extent.y) / static_cast<float>(kMaxCellsPerSide));
    inverseCellM_ = 1.0f / cellM_;
    origin_ = bounds.lowerBound;
    columns_ = std::max(1, static_cast<int>(std::ceil(extent.x / cellM_)));
    rows_ = std::max(1, static_cast<int>(std::ceil(extent.y / cellM_)));
    // Two passes (count, then fill) into one flat array: no per-cell allocation.
    std::vector<std::int32_t> counts(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
    auto forCells = [this](const b2AABB& box, auto&& each) {
        for (int y = cellY(box.lowerBound.y); y <= cellY(box.upperBound.y); ++y)
            for (int x = cellX(box.lowerBound.x); x <= cellX(box.upperBound.x); ++x)
                each(static_cast<std::size_t>(y) * columns_ + x);
    };
    for (const b2AABB& box : boxes)
        forCells(box, [&](std::size_t cell) { ++counts[cell + 1]; });
    cellStart_.assign(counts.size(), 0);
    for (std::size_t c = 1; c < counts.size(); ++c)
        cellStart_[c] = cellStart_[c - 1] + counts[c];
    entries_.resize(static_cast<std::size_t>(cellStart_.back()));
    std::vector<std::int32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < boxes.size(); ++i)
        forCells(boxes[i], [&](std::size_t cell) {
            entries_[static_cast<std::size_t>(fill[cell]++)] = static_cast<std::int32_t>(i);
        });
}

int StaticShapeIndex::cellX(float x) const {
    // Clamped before the conversion, so that points far outside cannot overflow an int.
    const float cell =
        std::clamp((x - origin_.x) * inverseCellM_, 0.0f, static_cast<float>(columns_ - 1));
    return static_cast<int>(cell);
}

int StaticShapeIndex::cellY(float y) const {
    const float cell =
        std::clamp((y - origin_.y) * inverseCellM_, 0.0f, static_cast<float>(rows_ - 1));
    return static_cast<int>(cell);
}

const std::int32_t* StaticShapeIndex::cellBegin(int x, int y) const {
    return entries_.data() + cellStart_[static_cast<std::size_t>(y) * columns_ + x];
}

const std::int32_t* StaticShapeIndex::cellEnd(int x, int y) const {
    return entries_.data() + cellStart_[static_cast<std::size_t>(y) * columns_ + x + 1];
}

bool StaticShapeIndex::edgeRayFraction(const EdgeForRays& edge, const b2Vec2& p1, const b2Vec2& d,
                                       float* fraction) {
    // The line through the edge: dot(normal, p1 + t d - v1) = 0.
    const float numerator = b2Dot(edge.normal, edge.v1 - p1);
    if (edge.oneSided && numerator > 0.0f)
        return false;
    const float denominator = b2Dot(edge.normal, d);
    if (denominator == 0.0f)
        return false;
    const float t = numerator / denominator;
    if (t < 0.0f || 1.0f < t)
        return false;
    // Where along the edge the ray meets that line: q = v1 + s (v2 - v1), s in [0, 1].
    const b2Vec2 q = p1 + t * d;
    if (edge.alongSquared == 0.0f)
        return false;
    const float s = b2Dot(q - edge.v1, edge.along) / edge.alongSquared;
    if (s < 0.0f || 1.0f < s)
        return false;
    *fraction = t;
    return true;
}

float StaticShapeIndex::rayCastFraction(const b2Vec2& p1, const b2Vec2& p2) const {
    if (shapes_.empty())
        return 1.0f;
    ++stamp_;
    b2RayCastInput input;
    input.p1 = p1;
    input.p2 = p2;
    input.maxFraction = 1.0f;
    float best = 1.0f;
    // The ray in the shapes' frame, as b2EdgeShape::RayCast puts it there (the same for every
    // edge).
    const b2Vec2 localP1 = b2MulT(transform_.q, p1 - transform_.p);
    const b2Vec2 localD = b2MulT(transform_.q, p2 - transform_.p) - localP1;
    // Amanatides and Woo's grid walk, in double precision over the segment's parameter t in
    // [0, 1]: the cells the segment passes through, in order, from where it enters the grid
    // (every shape lies inside the grid).
    const double dx = static_cast<double>(p2.x) - p1.x, dy = static_cast<double>(p2.y) - p1.y;
    const double inf = std::numeric_limits<double>::infinity();
    const double invDx = dx != 0.0 ? 1.0 / dx : inf, invDy = dy != 0.0 ? 1.0 / dy : inf;
    double tEnter = 0.0, tLeave = 1.0;
    auto clip = [&](double start, double delta, double inverse, double low, double high) {
        if (delta == 0.0)
            return start >= low && start <= high;
        const double t1 = (low - start) * inverse, t2 = (high - start) * inverse;
        tEnter = std::max(tEnter, std::min(t1, t2));
        tLeave = std::min(tLeave, std::max(t1, t2));
        return tEnter <= tLeave;
    };
    const double width = columns_ * static_cast<double>(cellM_);
    const double height = rows_ * static_cast<double>(cellM_);
    const bool startsInside = p1.x >= origin_.x && p1.x < origin_.x + width && p1.y >= origin_.y &&
                              p1.y < origin_.y + height;
    if (!startsInside && (!clip(p1.x, dx, invDx, origin_.x, origin_.x + width) ||
                          !clip(p1.y, dy, invDy, origin_.y, origin_.y + height)))
        return 1.0f;
    int x = cellX(static_cast<float>(p1.x + tEnter * dx));
    int y = cellY(static_cast<float>(p1.y + tEnter * dy));
    const int stepX = dx > 0 ? 1 : -1, stepY = dy > 0 ? 1 : -1;
    // The parameter t at which the segment crosses the far side of the current cell, per axis.
    auto firstCrossing = [this](double start, double inverse, int cell, int step, double originM) {
        if (std::isinf(inverse))
            return std::numeric_limits<double>::infinity();
        const double boundary = originM + (cell + (step > 0 ? 1 : 0)) * static_cast<double>(cellM_);
        return (boundary - start) * inverse;
    };
    double tMaxX = firstCrossing(p1.x, invDx, x, stepX, origin_.x);
    double tMaxY = firstCrossing(p1.y, invDy, y, stepY, origin_.y);
    const double tDeltaX = cellM_ * std::abs(invDx);
    const double tDeltaY = cellM_ * std::abs(invDy);
    const std::int32_t* starts = cellStart_.data();
    const std::ptrdiff_t rowStep = stepY * static_cast<std::ptrdiff_t>(columns_);
    std::ptrdiff_t cell = static_cast<std::ptrdiff_t>(y) * columns_ + x;
    for (;;) {
        for (std::int32_t e = starts[cell], end = starts[cell + 1]; e < end; ++e) {
            const auto index = static_cast<std::size_t>(entries_[static_cast<std::size_t>(e)]);
            if (testedStamp_[index] == stamp_)
                continue;
            testedStamp_[index] = stamp_;
            // The fraction a shape reports does not depend on input.maxFraction (which only
            // decides whether it is reported), so the smallest one is what b2World::RayCast
            // would find.
            if (isEdge_[index] != 0) {
                float fraction;
                if (edgeRayFraction(edges_[index], localP1, localD, &fraction))
                    best = std::min(best, fraction);
                continue;
            }
            b2RayCastOutput output;
            if (shapes_[index]->RayCast(&output, input, transform_, 0))
                best = std::min(best, output.fraction);
        }
        // A hit before the segment leaves this cell cannot be beaten by a later cell.
        if (tMaxX < tMaxY) {
            if (best <= tMaxX || tMaxX >= 1.0)
                break;
            x += stepX;
            if (x < 0 || x >= columns_)
                break;  // left the grid: nothing further out
            cell += stepX;
            tMaxX += tDeltaX;
        } else {
            if (best <= tMaxY || tMaxY >= 1.0)
                break;
            y += stepY;
            if (y < 0 || y >= rows_)
                break;
            cell += rowStep;
            tMaxY += tDeltaY;
        }
    }
    return best;
}

}  // namespace qnav
