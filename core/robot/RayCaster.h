#pragma once
#include "core/common/Geometry.h"

namespace qnav {

/// Anything a sonar ray can be cast into. The physics world implements it with Box2D; tests use
/// simple analytic scenes. The sonar model knows only this interface.
class RayCaster {
  public:
    virtual ~RayCaster() = default;
    /// Distance in metres from `originM` along the unit vector `direction` to the first obstacle
    /// surface, or `maxRangeM` when nothing is hit within that range. The robot's own body is
    /// never hit.
    virtual double castRay(const Vec2& originM, const Vec2& direction, double maxRangeM) const = 0;
};

}  // namespace qnav
