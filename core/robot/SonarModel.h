#pragma once
// The AmigoBot's sonar ring as the learner sees it: each unit casts several rays over its 30 degree
// cone into a RayCaster, keeps the closest echo, adds optional Gaussian noise, clips to the
// sensor's range and rounds to whole millimetres as ARIA reports it. Per-ray ranges are kept so the
// GUI can draw the cones.

#include "core/common/GroupedDistances.h"
#include "core/common/ParamDefaults.h"
#include "core/common/Rng.h"
#include "core/robot/AmigoBot.h"
#include "core/robot/RayCaster.h"

#include <array>
#include <limits>

namespace qnav {

inline constexpr int kMaxRaysPerCone = 15;

struct SonarSettings {
    int raysPerCone = defaults::kSonarRaysPerCone;  ///< rays spread evenly over the cone, edges in
    /// Gaussian noise added to each front unit's range: none unless a run asks (a model of the
    /// sonar alone is noiseless; a run's default is defaults::kSonarNoiseMm).
    double noiseSigmaMm = 0.0;
    double minRangeMm = 100.0;  ///< readings are clipped to [minRangeMm, maxRangeMm]
    double maxRangeMm = amigo::kSonarMaxRangeMm;
    double fieldOfViewDeg = amigo::kSonarFieldOfViewDeg;
};

/// One unit's reading.
struct SonarUnitReading {
    double rangeMm = 0.0;      ///< what the robot reads: closest ray + noise, clipped, whole mm
    double echoRangeMm = 0.0;  ///< closest ray before noise and clipping
    int rayCount = 0;
    std::array<float, kMaxRaysPerCone> rayRangeMm{};  ///< per-ray distances, for drawing
};

struct SonarScan {
    std::array<SonarUnitReading, amigo::kSonarUnitCount> units{};
    bool rearScanned = false;  ///< units 6 and 7 are cast only on request (they cost rays)
    /// left = min(s0, s1), front = min(s2, s3), right = min(s4, s5).
    GroupedDistances grouped() const;
};

class SonarModel {
  public:
    explicit SonarModel(SonarSettings settings = {});
    const SonarSettings& settings() const { return settings_; }

    /// Reads every front unit (and the rear ones when `includeRear`) from `pose`. Noise draws come
    /// from `rng` in unit order, one per front unit, and only when the noise sigma is positive;
    /// the rear units are never noisy, so reading them does not change the random sequence.
    SonarScan scan(const RayCaster& world, const Pose2& pose, Rng& rng,
                   bool includeRear = false) const;

    /// The direction, in the robot frame, of ray `ray` of `rayCount` across a cone centred on
    /// `unitHeadingDeg`.
    double rayAngleDeg(double unitHeadingDeg, int ray, int rayCount) const;

  private:
    SonarUnitReading readUnit(const RayCaster& world, const Pose2& pose, const PoseFrame& frame,
                              const amigo::SonarUnit& unit, Rng& rng) const;
    SonarSettings settings_;
    /// Per unit and ray, the ray's direction relative to the robot's heading, radians (worked out
    /// once: the same numbers for every scan).
    std::array<std::array<double, kMaxRaysPerCone>, amigo::kSonarUnitCount> rayOffsetRad_{};
    /// The world directions of each unit's rays for the heading they were last worked out for:
    /// a drive keeps the heading to the bit, and the cosines and sines of 30 rays were an eighth
    /// of a decision's time. Recomputed whenever the heading differs in any bit, so the
    /// directions are always exactly unitVector(heading + offset). One model per environment,
    /// never shared between threads.
    struct RayDirections {
        double headingRad = std::numeric_limits<double>::quiet_NaN();  ///< NaN: not yet worked out
        std::array<Vec2, kMaxRaysPerCone> direction{};
    };
    mutable std::array<RayDirections, amigo::kSonarUnitCount> rayDirections_{};
};

}  // namespace qnav
