// The sonar ring: closest ray of each 30 degree cone, measured from the transducer, noise, clipping
// to [100, 4335] mm, whole millimetres, per-ray ranges; first against an analytic wall, then
// against the real Box2D world.
#include "core/robot/SonarModel.h"

#include "core/maze/Maze.h"
#include "core/physics/PhysicsWorld.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace qnav {
namespace {

/// An infinite wall: the line x = wallX (wallX set) or y = wallY, seen from either side.
class AnalyticWall final : public RayCaster {
  public:
    static AnalyticWall vertical(double x) {
        AnalyticWall w;
        w.x_ = x;
        return w;
    }
    static AnalyticWall horizontal(double y) {
        AnalyticWall w;
        w.y_ = y;
        return w;
    }
    static AnalyticWall none() { return AnalyticWall(); }

    double castRay(const Vec2& originM, const Vec2& direction, double maxRangeM) const override {
        ++calls;
        EXPECT_NEAR(direction.norm(), 1.0, 1e-12);
        double t = std::numeric_limits<double>::infinity();
        if (x_ && direction.x() != 0.0)
            t = (*x_ - originM.x()) / direction.x();
        if (y_ && direction.y() != 0.0)
            t = (*y_ - originM.y()) / direction.y();
        if (!(t >= 0.0))
            t = std::numeric_limits<double>::infinity();
        return std::min(t, maxRangeM);
    }

    mutable int calls = 0;

  private:
    std::optional<double> x_, y_;
};

SonarSettings noiseless(int rays = 5) {
    SonarSettings s;
    s.raysPerCone = rays;
    s.noiseSigmaMm = 0.0;
    return s;
}

/// The analytic closest echo of unit `u` (metres), robot at `pose`, in front of `wall`.
double expectedEchoM(const SonarModel& model, const RayCaster& wall, const Pose2& pose, int u,
                     int rays) {
    const auto& unit = amigo::kSonarUnits[static_cast<std::size_t>(u)];
    const Vec2 origin = toWorld(pose, Vec2{unit.xMm, unit.yMm} / 1000.0);
    double closest = amigo::kSonarMaxRangeMm / 1000.0;
    for (int r = 0; r < rays; ++r) {
        const double angle =
            pose.headingRad + degToRad(model.rayAngleDeg(unit.headingDeg, r, rays));
        closest = std::min(closest, wall.castRay(origin, unitVector(angle), closest + 10.0));
    }
    return closest;
}

TEST(SonarModel, FrontUnitsReadTheWallDistanceFromTheTransducer) {
    // Robot at the origin facing +x, wall 1 m ahead: the front transducers sit 150 mm ahead of
    // the centre and the cone edge at 0 deg is perpendicular to the wall.
    const SonarModel model(noiseless());
    const AnalyticWall wall = AnalyticWall::vertical(1.0);
    Rng rng(1);
    const SonarScan scan = model.scan(wall, Pose2{{0.0, 0.0}, 0.0}, rng);
    EXPECT_EQ(scan.units[2].rangeMm, 850.0);
    EXPECT_EQ(scan.units[3].rangeMm, 850.0);
    EXPECT_NEAR(scan.units[2].echoRangeMm, 850.0, 1e-9);
    EXPECT_EQ(scan.grouped().frontMm, 850.0);
    EXPECT_FALSE(scan.rearScanned);
}

TEST(SonarModel, EveryFrontUnitKeepsItsClosestRay) {
    const SonarModel model(noiseless());
    const AnalyticWall wall = AnalyticWall::vertical(1.0);
    const Pose2 pose{{0.0, 0.0}, 0.0};
    Rng rng(1);
    const SonarScan scan = model.scan(wall, pose, rng);
    for (int u = 0; u < amigo::kFrontSonarCount; ++u) {
        const auto& reading = scan.units[static_cast<std::size_t>(u)];
        const double echoMm = 1000.0 * expectedEchoM(model, wall, pose, u, 5);
        EXPECT_NEAR(reading.echoRangeMm, echoMm, 1e-9) << "unit " << u;
        EXPECT_EQ(reading.rangeMm, std::round(std::clamp(echoMm, 100.0, 4335.0))) << "unit " << u;
        EXPECT_EQ(reading.rayCount, 5);
    }
    // Hand-checked values: unit 1 at (125, 75) mm looks 26..56 deg, closest at 26 deg.
    EXPECT_EQ(scan.units[1].rangeMm, std::round(875.0 / std::cos(degToRad(26.0))));
    EXPECT_EQ(scan.units[1].rangeMm, 974.0);
    EXPECT_EQ(scan.units[4].rangeMm, 974.0);
    // Unit 0 at (76, 100) mm looks 75..105 deg, closest at 75 deg.
    EXPECT_EQ(scan.units[0].rangeMm, std::round(924.0 / std::cos(degToRad(75.0))));
    const auto grouped = scan.grouped();
    EXPECT_EQ(grouped.leftMm, 974.0);
    EXPECT_EQ(grouped.rightMm, 974.0);
}

TEST(SonarModel, PerRayRangesAreKept) {
    const SonarModel model(noiseless(7));
    const AnalyticWall wall = AnalyticWall::vertical(1.0);
    const Pose2 pose{{0.0, 0.0}, 0.0};
    Rng rng(1);
    const SonarScan scan = model.scan(wall, pose, rng);
    const auto& unit = amigo::kSonarUnits[2];
    const Vec2 origin = toWorld(pose, Vec2{unit.xMm, unit.yMm} / 1000.0);
    ASSERT_EQ(scan.units[2].rayCount, 7);
    for (int r = 0; r < 7; ++r) {
        const double angle = degToRad(model.rayAngleDeg(unit.headingDeg, r, 7));
        const double expectedMm = 1000.0 * (1.0 - origin.x()) / std::cos(angle);
        EXPECT_NEAR(scan.units[2].rayRangeMm[static_cast<std::size_t>(r)], expectedMm, 1e-3)
            << "ray " << r;
    }
    // The closest of them is the reading.
    const auto& rays = scan.units[2].rayRangeMm;
    EXPECT_NEAR(*std::min_element(rays.begin(), rays.begin() + 7), scan.units[2].echoRangeMm, 1e-3);
}

TEST(SonarModel, RaysSpanTheThirtyDegreeConeEdgesIncluded) {
    const SonarModel model(noiseless());
    EXPECT_DOUBLE_EQ(model.rayAngleDeg(15.0, 0, 5), 0.0);
    EXPECT_DOUBLE_EQ(model.rayAngleDeg(15.0, 2, 5), 15.0);
    EXPECT_DOUBLE_EQ(model.rayAngleDeg(15.0, 4, 5), 30.0);
    EXPECT_DOUBLE_EQ(model.rayAngleDeg(-41.0, 0, 2), -56.0);
    EXPECT_DOUBLE_EQ(model.rayAngleDeg(90.0, 0, 1), 90.0);  // one ray: the axis
    // The ray count is clamped to what a reading can hold.
    EXPECT_EQ(SonarModel(noiseless(100)).settings().raysPerCone, kMaxRaysPerCone);
    EXPECT_EQ(SonarModel(noiseless(0)).settings().raysPerCone, 1);
}

TEST(SonarModel, OneRayPerConeLooksAlongTheUnitAxis) {
    const SonarModel model(noiseless(1));
    const AnalyticWall wall = AnalyticWall::vertical(1.0);
    Rng rng(1);
    const SonarScan scan = model.scan(wall, Pose2{{0.0, 0.0}, 0.0}, rng);
    EXPECT_EQ(scan.units[2].rangeMm, std::round(850.0 / std::cos(degToRad(15.0))));
    EXPECT_EQ(wall.calls, amigo::kFrontSonarCount);
}

TEST(SonarModel, ReadingsAreRoundedToWholeMillimetres) {
    const SonarModel model(noiseless());
    Rng rng(1);
    const Pose2 pose{{0.0, 0.0}, 0.0};
    const SonarScan below = model.scan(AnalyticWall::vertical(1.0004), pose, rng);
    EXPECT_NEAR(below.units[2].echoRangeMm, 850.4, 1e-9);
    EXPECT_EQ(below.units[2].rangeMm, 850.0);
    const SonarScan above = model.scan(AnalyticWall::vertical(1.0006), pose, rng);
    EXPECT_EQ(above.units[2].rangeMm, 851.0);
}

TEST(SonarModel, ReadingsAreClippedToTheSensorRange) {
    const SonarModel model(noiseless());
    Rng rng(1);
    const Pose2 pose{{0.0, 0.0}, 0.0};
    // 50 mm from the transducer: below the 100 mm minimum.
    const SonarScan near = model.scan(AnalyticWall::vertical(0.2), pose, rng);
    EXPECT_NEAR(near.units[2].echoRangeMm, 50.0, 1e-9);
    EXPECT_EQ(near.units[2].rangeMm, 100.0);
    EXPECT_EQ(near.grouped().frontMm, 100.0);
    // Nothing in range: the maximum.
    const SonarScan open = model.scan(AnalyticWall::none(), pose, rng);
    for (int u = 0; u < amigo::kFrontSonarCount; ++u) {
        EXPECT_EQ(open.units[static_cast<std::size_t>(u)].rangeMm, 4335.0);
        EXPECT_NEAR(open.units[static_cast<std::size_t>(u)].echoRangeMm, 4335.0, 1e-9);
    }
    // Noise never pushes a reading outside the range either.
    SonarSettings noisy = noiseless();
    noisy.noiseSigmaMm = 500.0;
    const SonarModel noisyModel(noisy);
    for (int i = 0; i < 200; ++i) {
        const SonarScan a = noisyModel.scan(AnalyticWall::vertical(0.2), pose, rng);
        const SonarScan b = noisyModel.scan(AnalyticWall::none(), pose, rng);
        for (int u = 0; u < amigo::kFrontSonarCount; ++u) {
            ASSERT_GE(a.units[static_cast<std::size_t>(u)].rangeMm, 100.0);
            ASSERT_LE(b.units[static_cast<std::size_t>(u)].rangeMm, 4335.0);
        }
    }
}

TEST(SonarModel, ScanIsRotationInvariant) {
    const SonarModel model(noiseless());
    Rng rng(1);
    const SonarScan east = model.scan(AnalyticWall::vertical(1.0), Pose2{{0.0, 0.0}, 0.0}, rng);
    const SonarScan north =
        model.scan(AnalyticWall::horizontal(3.0), Pose2{{5.0, 2.0}, std::numbers::pi / 2}, rng);
    for (int u = 0; u < amigo::kFrontSonarCount; ++u)
        EXPECT_EQ(east.units[static_cast<std::size_t>(u)].rangeMm,
                  north.units[static_cast<std::size_t>(u)].rangeMm)
            << "unit " << u;
}

TEST(SonarModel, NoiseIsOneGaussianDrawPerFrontUnitInUnitOrder) {
    SonarSettings settings = noiseless();
    settings.noiseSigmaMm = 30.0;
    const SonarModel model(settings);
    const SonarModel ideal(noiseless());
    const AnalyticWall wall = AnalyticWall::vertical(1.0);
    const Pose2 pose{{0.0, 0.0}, 0.0};
    Rng rng(77), replica(77), unused(1);
    const SonarScan clean = ideal.scan(wall, pose, unused);
    const SonarScan scan = model.scan(wall, pose, rng);
    int changed = 0;
    for (int u = 0; u < amigo::kFrontSonarCount; ++u) {
        const auto i = static_cast<std::size_t>(u);
        const double noisy = clean.units[i].echoRangeMm + 30.0 * replica.standardNormal();
        EXPECT_EQ(scan.units[i].rangeMm, std::round(std::clamp(noisy, 100.0, 4335.0)));
        EXPECT_EQ(scan.units[i].echoRangeMm, clean.units[i].echoRangeMm);  // echo is noise-free
        changed += scan.units[i].rangeMm != clean.units[i].rangeMm ? 1 : 0;
    }
    EXPECT_GE(changed, 1);
    EXPECT_EQ(rng.next(), replica.next());  // exactly six draws were taken
}

TEST(SonarModel, NoiseSigmaSetsTheSpreadOfTheReadings) {
    SonarSettings settings = noiseless();
    settings.noiseSigmaMm = 30.0;
    const SonarModel model(settings);
    const AnalyticWall wall = AnalyticWall::vertical(1.0);
    Rng rng(2024);
    const int n = 4000;
    double sum = 0.0, sumSquares = 0.0;
    int differing = 0;
    for (int i = 0; i < n; ++i) {
        const double front = model.scan(wall, Pose2{{0.0, 0.0}, 0.0}, rng).units[2].rangeMm;
        sum += front;
        sumSquares += front * front;
        differing += front != 850.0 ? 1 : 0;
    }
    const double mean = sum / n;
    const double sd = std::sqrt(sumSquares / n - mean * mean);
    EXPECT_NEAR(mean, 850.0, 3.0);     // se ~ 0.5 mm
    EXPECT_NEAR(sd, 30.0, 3.0);        // se ~ 0.35 mm
    EXPECT_GT(differing, n * 9 / 10);  // P(|30 z| < 0.5) ~ 1.3 %
}

TEST(SonarModel, RearUnitsNeverDrawNoise) {
    SonarSettings settings = noiseless();
    settings.noiseSigmaMm = 40.0;
    const SonarModel model(settings);
    const AnalyticWall wall = AnalyticWall::vertical(-1.0);  // behind the robot
    const Pose2 pose{{0.0, 0.0}, 0.0};
    Rng withRear(5), withoutRear(5);
    const SonarScan full = model.scan(wall, pose, withRear, /*includeRear=*/true);
    const SonarScan front = model.scan(wall, pose, withoutRear, /*includeRear=*/false);
    EXPECT_TRUE(full.rearScanned);
    // Same random sequence afterwards, same front readings.
    EXPECT_EQ(withRear.next(), withoutRear.next());
    for (int u = 0; u < amigo::kFrontSonarCount; ++u)
        EXPECT_EQ(full.units[static_cast<std::size_t>(u)].rangeMm,
                  front.units[static_cast<std::size_t>(u)].rangeMm);
    for (int u = amigo::kFrontSonarCount; u < amigo::kSonarUnitCount; ++u) {
        const auto& reading = full.units[static_cast<std::size_t>(u)];
        const double echoMm = 1000.0 * expectedEchoM(model, wall, pose, u, 5);
        EXPECT_LT(echoMm, 1000.0);  // the rear units do see this wall
        EXPECT_EQ(reading.rangeMm, std::round(echoMm)) << "unit " << u;
    }
    // Unscanned rear units are left empty.
    EXPECT_EQ(front.units[6].rayCount, 0);
}

TEST(SonarModel, GroupingTakesTheSmallerReadingOfEachPair) {
    SonarScan scan;
    const double ranges[8] = {900, 400, 1200, 700, 350, 2000, 10, 10};
    for (std::size_t i = 0; i < 8; ++i)
        scan.units[i].rangeMm = ranges[i];
    const GroupedDistances d = scan.grouped();
    EXPECT_EQ(d.leftMm, 400.0);
    EXPECT_EQ(d.frontMm, 700.0);
    EXPECT_EQ(d.rightMm, 350.0);
    EXPECT_EQ(d.minimumMm(), 350.0);
}

/// A maze with one long wall 1 m ahead of a robot at the origin facing north.
Maze oneWallAhead() {
    Maze maze;
    maze.walls.push_back({{-10.0, 1.0}, {10.0, 1.0}});
    maze.start = {{0.0, 0.0}, 90.0};
    maze.exit = {{20.0, 20.0}, {21.0, 21.0}};
    return maze;
}

TEST(SonarModel, ReadsTheRealPhysicsWorld) {
    PhysicsWorld world(oneWallAhead(), PhysicsSettings{});
    const SonarModel model(noiseless());
    Rng rng(1);
    const Pose2 pose = world.robotPose();
    const SonarScan scan = model.scan(world, pose, rng, true);
    // Box2D works in single precision: allow a millimetre.
    EXPECT_NEAR(scan.units[2].rangeMm, 850.0, 1.0);
    EXPECT_NEAR(scan.units[3].rangeMm, 850.0, 1.0);
    EXPECT_NEAR(scan.grouped().frontMm, 850.0, 1.0);
    // Every unit agrees with the analytic wall: in particular the robot's own body (which the
    // rays start inside or on) is never hit.
    const AnalyticWall wall = AnalyticWall::horizontal(1.0);
    for (int u = 0; u < amigo::kSonarUnitCount; ++u) {
        const double echoMm = 1000.0 * expectedEchoM(model, wall, pose, u, 5);
        EXPECT_NEAR(scan.units[static_cast<std::size_t>(u)].rangeMm,
                    std::round(std::clamp(echoMm, 100.0, 4335.0)), 1.0)
            << "unit " << u;
    }
    EXPECT_EQ(world.counters().rayCasts, static_cast<std::uint64_t>(8 * 5));
}

TEST(SonarModel, RealWorldClipsAndRounds) {
    Maze maze = oneWallAhead();
    maze.walls[0] = {{-10.0, 0.22}, {10.0, 0.22}};  // 70 mm ahead of the front transducers
    PhysicsWorld world(maze, PhysicsSettings{});
    const SonarModel model(noiseless());
    Rng rng(1);
    const SonarScan scan = model.scan(world, world.robotPose(), rng);
    EXPECT_EQ(scan.units[2].rangeMm, 100.0);
    EXPECT_NEAR(scan.units[2].echoRangeMm, 70.0, 0.5);
    for (const auto& unit : scan.units)
        EXPECT_EQ(unit.rangeMm, std::round(unit.rangeMm));

    Maze nothing;
    nothing.start = {{0.0, 0.0}, 90.0};
    nothing.exit = {{5.0, 5.0}, {6.0, 6.0}};
    PhysicsWorld empty(nothing, PhysicsSettings{});
    const SonarScan open = model.scan(empty, empty.robotPose(), rng);
    for (int u = 0; u < amigo::kFrontSonarCount; ++u)
        EXPECT_EQ(open.units[static_cast<std::size_t>(u)].rangeMm, 4335.0);
}

}  // namespace
}  // namespace qnav
