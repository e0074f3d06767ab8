#pragma once
// Private to core/physics (it uses Box2D types): the maze's static shapes on a uniform grid, so
// that a sonar ray or a robot move asks only the shapes near it. Box2D's own world queries walk
// its dynamic tree for every ray and test the robot's own body each time; with a few dozen static
// shapes a grid walk is much cheaper, and it calls the same shape functions (b2Shape::RayCast),
// so the distances are the same to the bit.

#include <box2d/box2d.h>

#include <cstdint>
#include <vector>

namespace qnav {

class StaticShapeIndex {
  public:
    /// Indexes `shapes` (owned by the world's static body, which must outlive the index), all in
    /// the frame `transform`.
    StaticShapeIndex(std::vector<const b2Shape*> shapes, const b2Transform& transform);

    /// The smallest fraction along p1 -> p2 at which the segment meets a shape, or 1.
    float rayCastFraction(const b2Vec2& p1, const b2Vec2& p2) const;

    /// Calls `visit(shape)` once for every shape whose bounding box overlaps `box`, until it
    /// returns false.
    template <typename Visit>
    void forEachShapeNear(const b2AABB& box, Visit&& visit) const {
        if (shapes_.empty())
            return;
        ++stamp_;
        for (int y = cellY(box.lowerBound.y); y <= cellY(box.upperBound.y); ++y)
            for (int x = cellX(box.lowerBound.x); x <= cellX(box.upperBound.x); ++x)
                for (const std::int32_t* it = cellBegin(x, y); it != cellEnd(x, y); ++it) {
                    const auto index = static_cast<std::size_t>(*it);
                    if (testedStamp_[index] == stamp_)
                        continue;
                    testedStamp_[index] = stamp_;
                    if (b2TestOverlap(boxes_[index], box) && !visit(*shapes_[index]))
                        return;
                }
    }

  private:
    int cellX(float x) const;
    int cellY(float y) const;
    const std::int32_t* cellBegin(int x, int y) const;
    const std::int32_t* cellEnd(int x, int y) const;

    /// What b2EdgeShape::RayCast works out from the edge alone, once per edge instead of once per
    /// ray (it normalises the edge's normal every time). The test itself is the same sequence of
    /// single-precision operations as Box2D's, so the fractions are the same to the bit; other
    /// shapes (boxes, circles) go through their own RayCast.
    struct EdgeForRays {
        b2Vec2 v1, v2;
        b2Vec2 normal;       ///< (e.y, -e.x) normalised as b2Vec2::Normalize does
        b2Vec2 along;        ///< v2 - v1
        float alongSquared;  ///< dot(along, along)
        bool oneSided;
    };
    /// Box2D's edge ray test on the ray p1 -> p1 + d already in the shapes' frame, maxFraction 1.
    static bool edgeRayFraction(const EdgeForRays& edge, const b2Vec2& p1, const b2Vec2& d,
                                float* fraction);

    std::vector<const b2Shape*> shapes_;
    std::vector<EdgeForRays> edges_;    ///< per shape; meaningful where isEdge_ is set
    std::vector<std::uint8_t> isEdge_;  ///< per shape: a b2EdgeShape, tested by edgeRayFraction
    std::vector<b2AABB> boxes_;         ///< each shape's bounding box, widened by the filing margin
    b2Transform transform_;
    b2Vec2 origin_{0.0f, 0.0f};  ///< lower corner of cell (0, 0), metres
    float cellM_ = 1.0f;
    float inverseCellM_ = 1.0f;
    int columns_ = 1, rows_ = 1;
    std::vector<std::int32_t> cellStart_;  ///< cell c's shapes: entries_[cellStart_[c] ...]
    std::vector<std::int32_t> entries_;
    mutable std::vector<std::uint32_t> testedStamp_;  ///< per shape: the query that tested it
    mutable std::uint32_t stamp_ = 0;
};

}  // namespace qnav
