#include "core/physics/PhysicsWorld.h"

#include "core/physics/StaticShapeIndex.h"
#include "core/robot/AmigoBot.h"

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace qnav {

namespace {

b2Vec2 toB2(const Vec2& v) {
    return {static_cast<float>(v.x()), static_cast<float>(v.y())};
}

/// Closest-hit ray callback that ignores the robot's own fixtures and sensors: Box2D reports
/// every fixture the ray crosses, and returning the fraction clips the ray to the closest so far.
class ClosestObstacleCallback final : public b2RayCastCallback {
  public:
    explicit ClosestObstacleCallback(const b2Body* robot) : robot_(robot) {}
    float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
        if (fixture->GetBody() == robot_ || fixture->IsSensor())
            return -1.0f;  // ignore, go on
        closestFraction = fraction;
        return fraction;
    }
    float closestFraction = 1.0f;

  private:
    const b2Body* robot_;
};

}  // namespace

struct PhysicsWorld::Impl {
    b2World world{b2Vec2(0.0f, 0.0f)};
    b2Body* walls = nullptr;
    b2Body* robot = nullptr;
    std::unique_ptr<StaticShapeIndex> obstacles;  ///< the walls body's shapes on a grid
    float robotSkinM = b2_polygonRadius;          ///< the robot polygon's radius

    /// The fixtures the robot touches now. A fixed-size set: this runs after every sub-step and
    /// must not allocate; a body touches at most a handful of fixtures at once.
    struct FixtureSet {
        std::array<const b2Fixture*, 16> items{};
        std::size_t count = 0;
        void insert(const b2Fixture* f) {
            if (count < items.size() && !contains(f))
                items[count++] = f;
        }
        bool contains(const b2Fixture* f) const {
            return std::find(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(count),
                             f) != items.begin() + static_cast<std::ptrdiff_t>(count);
        }
        bool empty() const { return count == 0; }
    };
    FixtureSet touchingFixtures() const {
        FixtureSet touching;
        for (const b2ContactEdge* edge = robot->GetContactList(); edge; edge = edge->next) {
            const b2Contact* contact = edge->contact;
            if (!contact->IsTouching())
                continue;
            const b2Fixture* other = contact->GetFixtureA()->GetBody() == robot
                                         ? contact->GetFixtureB()
                                         : contact->GetFixtureA();
            touching.insert(other);
        }
        return touching;
    }
};

PhysicsWorld::PhysicsWorld(const Maze& maze, const PhysicsSettings& settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
    b2World& world = impl_->world;
    b2BodyDef staticDef;
    impl_->walls = world.CreateBody(&staticDef);
    for (const auto& wall : maze.walls) {
        b2EdgeShape edge;
        edge.SetTwoSided(toB2(wall.fromM), toB2(wall.toM));
        impl_->walls->CreateFixture(&edge, 0.0f);
    }
    for (const auto& box : maze.boxes) {
        b2PolygonShape polygon;
        polygon.SetAsBox(static_cast<float>(box.sizeM.x() / 2),
                         static_cast<float>(box.sizeM.y() / 2), toB2(box.centerM),
                         static_cast<float>(degToRad(box.angleDeg)));
        impl_->walls->CreateFixture(&polygon, 0.0f);
    }
    for (const auto& cone : maze.cones) {
        b2CircleShape circle;
        circle.m_p = toB2(cone.centerM);
        circle.m_radius = static_cast<float>(cone.radiusM);
        impl_->walls->CreateFixture(&circle, 0.0f);
    }

    b2BodyDef robotDef;
    robotDef.type = b2_dynamicBody;
    robotDef.position = toB2(maze.start.positionM);
    robotDef.angle = static_cast<float>(degToRad(maze.start.headingDeg));
    robotDef.bullet = false;
    robotDef.allowSleep = false;
    impl_->robot = world.CreateBody(&robotDef);
    const auto outline = amigo::bodyOutline();
    b2Vec2 points[8];
    for (std::size_t i = 0; i < outline.size(); ++i)
        points[i] = toB2(outline[i]);
    b2PolygonShape body;
    body.Set(points, 8);
    b2FixtureDef fixture;
    fixture.shape = &body;
    fixture.density = 30.0f;  // ~3.6 kg over the 0.1 m^2 shell, the AmigoBot's weight
    fixture.friction = 0.3f;
    fixture.restitution = 0.0f;
    impl_->robot->CreateFixture(&fixture);
    // The AmigoBot turns about its wheel axle, the origin of the robot frame and of the sonar
    // positions. Box2D turns a body about its centre of mass, which for the shell alone lies 5 mm
    // behind the axle (160 mm ahead, 170 mm behind), so every 15 degree turn would also shift the
    // robot by 1.3 mm. Put the centre of mass on the axle (where the drive and battery sit).
    b2MassData mass;
    impl_->robot->GetMassData(&mass);  // inertia about the body origin
    mass.center.SetZero();
    impl_->robot->SetMassData(&mass);

    std::vector<const b2Shape*> shapes;
    for (const b2Fixture* f = impl_->walls->GetFixtureList(); f; f = f->GetNext())
        shapes.push_back(f->GetShape());
    impl_->obstacles =
        std::make_unique<StaticShapeIndex>(std::move(shapes), impl_->walls->GetTransform());
}

PhysicsWorld::~PhysicsWorld() = default;

Pose2 PhysicsWorld::robotPose() const {
    const b2Vec2 p = impl_->robot->GetPosition();
    return {{p.x, p.y}, impl_->robot->GetAngle()};
}

void PhysicsWorld::setRobotPose(const Pose2& pose) {
    impl_->robot->SetTransform(toB2(pose.positionM), static_cast<float>(pose.headingRad));
    impl_->robot->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    impl_->robot->SetAngularVelocity(0.0f);
}

bool PhysicsWorld::robotTouching() const {
    return !impl_->touchingFixtures().empty();
}

MotionResult PhysicsWorld::drive(double distanceM,
                                 const std::function<void(const Pose2&)>& onSubstep) {
    return move(distanceM, 0.0, onSubstep);
}

MotionResult PhysicsWorld::turn(double angleRad,
                                const std::function<void(const Pose2&)>& onSubstep) {
    return move(0.0, angleRad, onSubstep);
}

namespace {

/// Distance from the robot's centre to its farthest shell corner, metres.
double bodyRadiusM() {
    double radius = 0.0;
    for (const Vec2& corner : amigo::bodyOutline())
        radius = std::max(radius, corner.norm());
    return radius;
}

/// Most sample poses of a turn's clearance test.
constexpr int kMaxTurnSamples = 32;
/// A turn's sample poses are this far apart at most, so that a corner's arc between two samples
/// strays at most bodyRadius * (1 - cos(kTurnSampleRad / 2)) = 1 mm from its chord.
constexpr double kTurnSampleRad = 0.19;
/// Extra clearance beyond Box2D's contact distance, for single-precision rounding, metres.
constexpr double kClearanceSafetyM = 0.01;

}  // namespace

bool PhysicsWorld::moveIsClear(double linearM, double angularRad) const {
    // Box2D only integrates a body that has no touching contact (its shell and an obstacle's
    // closer than their two skins, b2_polygonRadius each) and whose continuous collision finds
    // no impact (closer than that again). The contact flags the next move starts from lag one
    // sub-step behind, so the body must stay clear by one sub-step's travel more.
    const double radius = bodyRadiusM();
    const double travelPerSubstep =
        std::max(settings_.driveSpeedMPerS, settings_.turnSpeedRadPerS * radius) * stepSeconds();
    const bool turning = angularRad != 0.0;
    const Pose2 start = robotPose();
    std::array<b2Vec2, 8 * (kMaxTurnSamples + 1)> cloud;
    int count = 0;
    double sagittaM = 0.0;
    auto addBody = [&](const Pose2& pose) {
        for (const Vec2& corner : amigo::bodyOutline())
            cloud[static_cast<std::size_t>(count++)] = toB2(toWorld(pose, corner));
    };
    if (turning) {
        const int segments =
            std::max(1, static_cast<int>(std::ceil(std::abs(angularRad) / kTurnSampleRad)));
        if (segments > kMaxTurnSamples)
            return false;
        const double segmentRad = angularRad / segments;
        sagittaM = radius * (1.0 - std::cos(segmentRad / 2.0));
        for (int k = 0; k <= segments; ++k)
            addBody({start.positionM, start.headingRad + k * segmentRad});
    } else {
        addBody(start);
        addBody({start.positionM + unitVector(start.headingRad) * linearM, start.headingRad});
    }
    const double required = kClearanceSafetyM + travelPerSubstep + sagittaM;
    b2DistanceProxy swept;
    swept.Set(cloud.data(), count, impl_->robotSkinM);
    b2AABB box;
    box.lowerBound = box.upperBound = cloud[0];
    for (int i = 1; i < count; ++i) {
        box.lowerBound = b2Min(box.lowerBound, cloud[static_cast<std::size_t>(i)]);
        box.upperBound = b2Max(box.upperBound, cloud[static_cast<std::size_t>(i)]);
    }
    // Only shapes whose box comes within reach can be too close.
    const float reach = static_cast<float>(required) + 2.0f * b2_polygonRadius;
    box.lowerBound -= b2Vec2(reach, reach);
    box.upperBound += b2Vec2(reach, reach);
    bool clear = true;
    b2Transform identity;
    identity.SetIdentity();
    const b2Transform& wallsFrame = impl_->walls->GetTransform();
    impl_->obstacles->forEachShapeNear(box, [&](const b2Shape& shape) {
        b2DistanceInput input;
        input.proxyA = swept;
        input.proxyB.Set(&shape, 0);
        input.transformA = identity;
        input.transformB = wallsFrame;
        input.useRadii = true;
        b2SimplexCache cache;
        cache.count = 0;
        b2DistanceOutput output;
        b2Distance(&output, &cache, &input);
        clear = output.distance > required;
        return clear;
    });
    return clear;
}

MotionResult PhysicsWorld::move(double linearM, double angularRad,
                                const std::function<void(const Pose2&)>& onSubstep) {
    MotionResult result;
    const double dt = stepSeconds();
    const bool turning = angularRad != 0.0;
    const double amount = turning ? std::abs(angularRad) : std::abs(linearM);
    const double speed = turning ? settings_.turnSpeedRadPerS : settings_.driveSpeedMPerS;
    if (amount == 0.0 || !(speed > 0.0))
        return result;
    // A whole number of sub-steps at a speed just under the nominal one, so the commanded
    // distance is covered exactly when nothing is in the way.
    const int substeps = std::max(1, static_cast<int>(std::ceil(amount / (speed * dt) - 1e-9)));
    const double perStep = amount / substeps;  // metres or radians per sub-step
    const double sign = (turning ? angularRad : linearM) < 0.0 ? -1.0 : 1.0;

    b2Body* robot = impl_->robot;
    const Pose2 startPose = robotPose();
    const Vec2 forward = unitVector(startPose.headingRad);
    auto achievedAt = [&](const Pose2& pose) {
        return turning ? sign * (pose.headingRad - startPose.headingRad)
                       : sign * (pose.positionM - startPose.positionM).dot(forward);
    };
    // The velocity each sub-step commands, in Box2D's single precision.
    const float h = static_cast<float>(dt);
    const float commanded = static_cast<float>(sign * perStep / dt);
    auto velocityAt = [&](float angle) {
        return turning ? b2Vec2(0.0f, 0.0f) : commanded * b2Vec2(std::cos(angle), std::sin(angle));
    };
    const float angularVelocity = turning ? commanded : 0.0f;
    // Box2D would clamp a sub-step beyond b2_maxTranslation or b2_maxRotation: leave those to it.
    const bool withinStepLimits =
        (turning ? static_cast<double>(h * commanded) * (h * commanded) < b2_maxRotationSquared
                 : static_cast<double>(h * commanded) * (h * commanded) < b2_maxTranslationSquared);
    if (settings_.kinematicClearMoves && withinStepLimits) {
        ++counters_.clearanceTests;
        if (moveIsClear(linearM, angularRad)) {
            // Exactly what b2Island::Solve does to a free body with no gravity, force or
            // damping: c += h * v, a += h * w, in single precision, sub-step by sub-step.
            b2Vec2 c = robot->GetPosition();
            float a = robot->GetAngle();
            for (int i = 0; i < substeps; ++i) {
                const b2Vec2 v = velocityAt(a);
                c += h * v;
                a += h * angularVelocity;
                ++counters_.clearSubsteps;
                ++result.substeps;
                const Pose2 pose{{c.x, c.y}, a};
                (turning ? result.turnedRad : result.distanceM) = achievedAt(pose);
                if (onSubstep)
                    onSubstep(pose);
            }
            robot->SetTransform(c, a);
            return result;
        }
    }

    const auto touchingBefore = impl_->touchingFixtures();
    double previousAchieved = 0.0;  // metres or radians along the command, as perStep
    for (int i = 0; i < substeps; ++i) {
        robot->SetLinearVelocity(velocityAt(robot->GetAngle()));
        robot->SetAngularVelocity(angularVelocity);
        impl_->world.Step(h, settings_.velocityIterations, settings_.positionIterations);
        ++counters_.worldSteps;
        ++result.substeps;
        const Pose2 pose = robotPose();
        const double achieved = achievedAt(pose);
        (turning ? result.turnedRad : result.distanceM) = achieved;
        if (onSubstep)
            onSubstep(pose);
        // A collision: a new touching contact, or the body stalled (moved less than half of
        // what this sub-step commanded) against something it was already touching.
        bool newContact = false;
        const auto touchingNow = impl_->touchingFixtures();
        for (std::size_t k = 0; k < touchingNow.count; ++k)
            newContact = newContact || !touchingBefore.contains(touchingNow.items[k]);
        const bool stalled = achieved - previousAchieved < 0.5 * perStep;
        previousAchieved = achieved;
        if (newContact || stalled) {
            result.collided = true;
            break;
        }
    }
    robot->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    robot->SetAngularVelocity(0.0f);
    return result;
}

double PhysicsWorld::castRay(const Vec2& originM, const Vec2& direction, double maxRangeM) const {
    ++counters_.rayCasts;
    const b2Vec2 p1 = toB2(originM);
    const b2Vec2 p2 = toB2(originM + direction * maxRangeM);
    if (settings_.indexedRayCasts)  // only the static shapes can echo: ask them directly
        return impl_->obstacles->rayCastFraction(p1, p2) * maxRangeM;
    ClosestObstacleCallback callback(impl_->robot);
    impl_->world.RayCast(&callback, p1, p2);
    return callback.closestFraction * maxRangeM;
}

}  // namespace qnav
