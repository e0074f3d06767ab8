#pragma once
// Facts about the Adept MobileRobots AmigoBot used by the paper, from ARIA's amigo.p parameter
// file and the MobileSim robot model. Lengths in metres (the *Mm constants in millimetres),
// angles in degrees where the name says Deg.

#include "core/common/Geometry.h"

#include <array>

namespace qnav::amigo {

inline constexpr double kLengthFrontM = 0.160;  ///< body extends this far ahead of the centre
inline constexpr double kLengthRearM = 0.170;   ///< ... and this far behind it (330 mm in all)
inline constexpr double kWidthM = 0.279;
inline constexpr double kSonarMaxRangeMm = 4335.0;
inline constexpr double kSonarFieldOfViewDeg = 30.0;

/// One sonar transducer in the robot frame (x forward, y left), heading counter-clockwise.
struct SonarUnit {
    int index;
    double xMm;
    double yMm;
    double headingDeg;
};

inline constexpr int kSonarUnitCount = 8;
inline constexpr std::array<SonarUnit, kSonarUnitCount> kSonarUnits{{
    {0, 76, 100, 90},
    {1, 125, 75, 41},
    {2, 150, 30, 15},
    {3, 150, -30, -15},
    {4, 125, -75, -41},
    {5, 76, -100, -90},
    {6, -140, -58, -145},
    {7, -140, 58, 145},
}};
/// Units 0..5 face forward and sideways; 6 and 7 look backward and are unused by the paper.
inline constexpr int kFrontSonarCount = 6;

/// Which of the paper's three directions (Fig. 3) a front unit belongs to.
enum class SonarGroup { Left, Front, Right, Rear };
SonarGroup groupOfUnit(int unitIndex);

/// The octagonal body outline in the robot frame, counter-clockwise, metres. A 330 x 279 mm
/// rectangle with its four corners cut, the shape of the AmigoBot's shell.
std::array<Vec2, 8> bodyOutline();

}  // namespace qnav::amigo
