#include "core/maze/Maze.h"

#include <algorithm>
#include <limits>

namespace qnav {

std::array<Vec2, 4> Box::corners() const {
    const Pose2 frame{centerM, degToRad(angleDeg)};
    const double hx = sizeM.x() / 2.0, hy = sizeM.y() / 2.0;
    return {toWorld(frame, {-hx, -hy}), toWorld(frame, {hx, -hy}), toWorld(frame, {hx, hy}),
            toWorld(frame, {-hx, hy})};
}

void Maze::bounds(Vec2& minM, Vec2& maxM) const {
    const double inf = std::numeric_limits<double>::infinity();
    minM = {inf, inf};
    maxM = {-inf, -inf};
    auto grow = [&](const Vec2& p) {
        minM = minM.cwiseMin(p);
        maxM = maxM.cwiseMax(p);
    };
    for (const auto& wall : walls) {
        grow(wall.fromM);
        grow(wall.toM);
    }
    for (const auto& box : boxes)
        for (const auto& corner : box.corners())
            grow(corner);
    for (const auto& cone : cones) {
        grow(cone.centerM - Vec2{cone.radiusM, cone.radiusM});
        grow(cone.centerM + Vec2{cone.radiusM, cone.radiusM});
    }
    grow(start.positionM);
    grow(exit.minM);
    grow(exit.maxM);
}

}  // namespace qnav
