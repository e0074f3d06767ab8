#include "core/robot/AmigoBot.h"

namespace qnav::amigo {

SonarGroup groupOfUnit(int unitIndex) {
    switch (unitIndex) {
        case 0:
        case 1:
            return SonarGroup::Left;
        case 2:
        case 3:
            return SonarGroup::Front;
        case 4:
        case 5:
            return SonarGroup::Right;
        default:
            return SonarGroup::Rear;
    }
}

std::array<Vec2, 8> bodyOutline() {
    // Corner cuts: 60 mm along the length and 50 mm across, which puts the front sonar ring
    // (units 1..4 at x = 125..150 mm) on the shell as on the real robot.
    constexpr double cutX = 0.060, cutY = 0.050;
    constexpr double f = kLengthFrontM, r = -kLengthRearM, h = kWidthM / 2.0;
    return {{{f, -h + cutY},
             {f, h - cutY},
             {f - cutX, h},
             {r + cutX, h},
             {r, h - cutY},
             {r, -h + cutY},
             {r + cutX, -h},
             {f - cutX, -h}}};
}

}  // namespace qnav::amigo
