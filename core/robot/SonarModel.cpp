#include "core/robot/SonarModel.h"

#include <algorithm>
#include <cmath>

namespace qnav {

GroupedDistances SonarScan::grouped() const {
    return {std::min(units[0].rangeMm, units[1].rangeMm),
            std::min(units[4].rangeMm, units[5].rangeMm),
            std::min(units[2].rangeMm, units[3].rangeMm)};
}

SonarModel::SonarModel(SonarSettings settings) : settings_(settings) {
    settings_.raysPerCone = std::clamp(settings_.raysPerCone, 1, kMaxRaysPerCone);
    for (std::size_t u = 0; u < amigo::kSonarUnits.size(); ++u)
        for (int ray = 0; ray < settings_.raysPerCone; ++ray)
            rayOffsetRad_[u][static_cast<std::size_t>(ray)] =
                degToRad(rayAngleDeg(amigo::kSonarUnits[u].headingDeg, ray, settings_.raysPerCone));
}

double SonarModel::rayAngleDeg(double unitHeadingDeg, int ray, int rayCount) const {
    if (rayCount <= 1)
        return unitHeadingDeg;
    const double half = settings_.fieldOfViewDeg / 2.0;
    return unitHeadingDeg - half + settings_.fieldOfViewDeg * ray / (rayCount - 1);
}

SonarUnitReading SonarModel::readUnit(const RayCaster& world, const Pose2& pose,
                                      const PoseFrame& frame, const amigo::SonarUnit& unit,
                                      Rng& rng) const {
    SonarUnitReading reading;
    reading.rayCount = settings_.raysPerCone;
    const Vec2 originM = frame.toWorld(Vec2{unit.xMm, unit.yMm} / 1000.0);
    const auto unitIndex = static_cast<std::size_t>(unit.index);
    RayDirections& directions = rayDirections_[unitIndex];
    // An equal heading gives equal directions; any other (or none yet: NaN) works them out anew.
    if (!(directions.headingRad == pose.headingRad)) {
        const auto& offsets = rayOffsetRad_[unitIndex];
        for (std::size_t ray = 0; ray < static_cast<std::size_t>(reading.rayCount); ++ray)
            directions.direction[ray] = unitVector(pose.headingRad + offsets[ray]);
        directions.headingRad = pose.headingRad;
    }
    const double maxRangeM = settings_.maxRangeMm / 1000.0;
    double closestM = maxRangeM;
    for (int ray = 0; ray < reading.rayCount; ++ray) {
        const double rangeM =
            world.castRay(originM, directions.direction[static_cast<std::size_t>(ray)], maxRangeM);
        reading.rayRangeMm[static_cast<std::size_t>(ray)] = static_cast<float>(rangeM * 1000.0);
        closestM = std::min(closestM, rangeM);
    }
    reading.echoRangeMm = closestM * 1000.0;
    double rangeMm = reading.echoRangeMm;
    // Only the six front units the learner uses draw noise, so scanning the rear units for the
    // GUI never changes a run's random sequence.
    const bool noisy = settings_.noiseSigmaMm > 0.0 && unit.index < amigo::kFrontSonarCount;
    if (noisy)
        rangeMm += settings_.noiseSigmaMm * rng.standardNormal();
    reading.rangeMm = std::round(std::clamp(rangeMm, settings_.minRangeMm, settings_.maxRangeMm));
    return reading;
}

SonarScan SonarModel::scan(const RayCaster& world, const Pose2& pose, Rng& rng,
                           bool includeRear) const {
    SonarScan result;
    const PoseFrame frame(pose);
    const int unitCount = includeRear ? amigo::kSonarUnitCount : amigo::kFrontSonarCount;
    for (int i = 0; i < unitCount; ++i) {
        const auto& unit = amigo::kSonarUnits[static_cast<std::size_t>(i)];
        result.units[static_cast<std::size_t>(i)] = readUnit(world, pose, frame, unit, rng);
    }
    result.rearScanned = includeRear;
    return result;
}

}  // namespace qnav
