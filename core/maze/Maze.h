#pragma once
// The maze as a plain value: what a file describes, in metres and degrees. Read-only to the
// simulation (the physics world is built from it); edited as a whole value by the GUI's document.

#include "core/common/Geometry.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace qnav {

/// A thin two-sided wall segment.
struct Wall {
    Vec2 fromM;
    Vec2 toM;
    bool operator==(const Wall&) const = default;
};

/// A rectangular box (e.g. the cardboard boxes of the paper's Fig. 7).
struct Box {
    Vec2 centerM;
    Vec2 sizeM;  ///< full width (along its local x) and height
    double angleDeg = 0.0;
    bool operator==(const Box&) const = default;
    /// Corners counter-clockwise in the world frame.
    std::array<Vec2, 4> corners() const;
};

/// A plastic traffic cone, modelled as a circle of its base radius.
struct Cone {
    Vec2 centerM;
    double radiusM = 0.12;
    bool operator==(const Cone&) const = default;
};

struct StartPose {
    Vec2 positionM{0.0, 0.0};
    double headingDeg = 90.0;
    bool operator==(const StartPose&) const = default;
    Pose2 pose() const { return {positionM, degToRad(headingDeg)}; }
};

/// The axis-aligned exit region: an episode terminates when the robot's centre enters it.
struct ExitRegion {
    Vec2 minM{0.0, 0.0};
    Vec2 maxM{0.0, 0.0};
    bool operator==(const ExitRegion&) const = default;
    bool contains(const Vec2& p) const {
        return p.x() >= minM.x() && p.x() <= maxM.x() && p.y() >= minM.y() && p.y() <= maxM.y();
    }
};

struct Maze {
    std::string name;
    std::vector<Wall> walls;
    std::vector<Box> boxes;
    std::vector<Cone> cones;
    StartPose start;
    ExitRegion exit;
    /// Keys of the file that QNav does not interpret ("description", ...), kept on save.
    nlohmann::json extraKeys = nlohmann::json::object();

    bool operator==(const Maze&) const = default;

    /// Smallest axis-aligned rectangle holding every obstacle, the start and the exit.
    void bounds(Vec2& minM, Vec2& maxM) const;
};

}  // namespace qnav
