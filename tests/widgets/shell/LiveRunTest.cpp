// The live run as the window draws it and as the user changes it. The maze view's robot, read
// from its pixels: next to a wall the sonar cones end at the readings (none reaches past the
// wall) and the sub-health ring is lit, far from walls it is not; the trail grows a point a step
// and starts afresh with each episode. And an edit of a reward-table cell in the window's panel
// gives that reward to the very next steps of that state and action, the steps before it keeping
// theirs.
#include "core/common/Geometry.h"
#include "core/learning/StateEncoder.h"
#include "core/robot/AmigoBot.h"
#include "tests/widgets/support/ShownWindow.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/panels/RewardTablesPanel.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/MazeView.h"
#include "widgets/scene/RobotItem.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"

#include <QImage>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

using namespace qnav;

namespace {

/// A closed box around the robot, which starts at the origin facing +x; the wall ahead is at
/// x = `aheadM`, the others `sideM` away.
Maze boxAround(double aheadM, double sideM) {
    Maze maze;
    maze.name = "box";
    maze.walls = {{{aheadM, -sideM}, {aheadM, sideM}},
                  {{-sideM, -sideM}, {-sideM, sideM}},
                  {{-sideM, sideM}, {aheadM, sideM}},
                  {{-sideM, -sideM}, {aheadM, -sideM}}};
    maze.start = {{0.0, 0.0}, 0.0};
    maze.exit = {{-sideM + 0.05, sideM - 0.25}, {-sideM + 0.25, sideM - 0.05}};
    return maze;
}

/// The maze view's viewport as it draws itself now (what File > Save view as image saves).
QImage drawnView(MazeView& view) {
    QImage image(view.viewport()->size(), QImage::Format_ARGB32);
    image.fill(Qt::white);
    view.viewport()->render(&image);
    return image;
}

/// The largest difference of one colour channel between two pixels.
int channelDifference(QRgb a, QRgb b) {
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))});
}

/// Distance from `p` to the segment from `a` to `b`.
double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
    const QPointF ab = b - a;
    const double length2 = QPointF::dotProduct(ab, ab);
    const double t =
        length2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    return QLineF(p, a + t * ab).length();
}

/// Distance (metres, in the robot's frame) from `p` to the 30 degree wedge of sonar `unit` cut at
/// `rangeM`; 0 inside it.
double distanceToCone(const QPointF& p, const amigo::SonarUnit& unit, double rangeM) {
    const QPointF origin(unit.xMm / 1000.0, unit.yMm / 1000.0);
    const QPointF v = p - origin;
    const double distance = std::hypot(v.x(), v.y());
    const double half = amigo::kSonarFieldOfViewDeg / 2.0;
    double off = radToDeg(std::atan2(v.y(), v.x())) - unit.headingDeg;
    off = std::remainder(off, 360.0);
    if (std::abs(off) <= half)
        return std::max(0.0, distance - rangeM);
    double nearest = 1e9;
    for (double edge : {unit.headingDeg - half, unit.headingDeg + half}) {
        const QPointF end =
            origin + rangeM * QPointF(std::cos(degToRad(edge)), std::sin(degToRad(edge)));
        nearest = std::min(nearest, distanceToSegment(p, origin, end));
    }
    return nearest;
}

/// What one drawing option adds to the maze view: the view drawn with `option` on and off (it is
/// left on).
struct Added {
    QImage with, without;
    bool at(const QPoint& pixel, int threshold = 3) const {
        return channelDifference(with.pixel(pixel), without.pixel(pixel)) > threshold;
    }
};

}  // namespace

class LiveRunTest : public QObject {
    Q_OBJECT
  private slots:
    void init() { testing::showWindow(window_); }

    void cleanup() { testing::letGo(window_); }

    void nextToAWallTheConesEndAtTheReadingsAndTheSubHealthRingIsLit() {
        // No sonar noise: each reading is then the distance to the wall, worked out here.
        SimulationParams params = controller()->params();
        params.sonarNoiseMm = 0;
        controller()->setParams(params);
        const double wallX = 0.42;
        controller()->setMaze(boxAround(wallX, 1.5), QString());
        QCoreApplication::processEvents();
        toggle("Sonar rays and hits", false);  // the wedges alone

        const RobotSnapshot& drawn = robot()->snapshot();
        const auto& units = drawn.scan.units;
        // The two front units face the wall square on: their nearest ray is the straight one.
        for (int u : {2, 3}) {
            const double toWallMm = (wallX * 1000.0 - amigo::kSonarUnits[u].xMm);
            QVERIFY2(std::abs(units[u].rangeMm - toWallMm) <= 1.0,
                     qPrintable(QString("unit %1 reads %2 mm, the wall is %3 mm away")
                                    .arg(u)
                                    .arg(units[u].rangeMm)
                                    .arg(toWallMm)));
        }
        QVERIFY(units[2].rangeMm < params.subHealthMm);

        const Added cones = added("Sonar cones");
        const QTransform toScene = view()->viewportTransform().inverted();
        const double pxM = 1.0 / view()->transform().m11();  // a pixel in metres
        int conePixels = 0;
        for (int y = 0; y < cones.with.height(); ++y)
            for (int x = 0; x < cones.with.width(); ++x) {
                if (!cones.at({x, y}))
                    continue;
                ++conePixels;
                const QPointF scene = toScene.map(QPointF(x + 0.5, y + 0.5));
                QVERIFY2(scene.x() <= wallX + 2 * pxM,
                         qPrintable(QString("a cone drawn at x = %1 m, past the wall at %2 m")
                                        .arg(scene.x())
                                        .arg(wallX)));
                const QPointF local = robot()->mapFromScene(scene);
                double nearest = 1e9;
                for (const auto& unit : amigo::kSonarUnits)
                    if (unit.index < amigo::kFrontSonarCount || drawn.scan.rearScanned)
                        nearest = std::min(
                            nearest,
                            distanceToCone(local, unit, units[unit.index].rangeMm / 1000.0));
                QVERIFY2(nearest <= 3 * pxM,
                         qPrintable(QString("a cone pixel %1 mm outside every reading's wedge")
                                        .arg(nearest * 1000.0)));
            }
        QVERIFY2(conePixels > 1000, qPrintable(QString::number(conePixels)));
        // And the wall-facing cones do reach the wall: drawn to just short of their reading.
        for (int u : {2, 3}) {
            const auto& unit = amigo::kSonarUnits[u];
            const double r = 0.9 * units[u].rangeMm / 1000.0;
            const QPointF nearTheWall(unit.xMm / 1000.0 + r * std::cos(degToRad(unit.headingDeg)),
                                      unit.yMm / 1000.0 + r * std::sin(degToRad(unit.headingDeg)));
            QVERIFY2(cones.at(pixelOf(nearTheWall)), qPrintable(QString("unit %1").arg(u)));
        }

        // The sub-health ring: lit, with its tint inside it behind the robot (no cone there).
        QVERIFY(drawn.subHealth);
        const Added rings = added("Sub-health and protection rings");
        const QPoint behind = pixelOf(behindTheRobot(drawn));
        QVERIFY(rings.at(behind));
        QVERIFY2(qBlue(rings.with.pixel(behind)) < qBlue(rings.without.pixel(behind)) - 15,
                 "the ring's tint is not the sub-health yellow");
    }

    void farFromWallsTheSubHealthRingIsNotLit() {
        controller()->setMaze(boxAround(2.5, 2.5), QString());
        QCoreApplication::processEvents();
        const RobotSnapshot& drawn = robot()->snapshot();
        for (int u = 0; u < amigo::kFrontSonarCount; ++u)
            QVERIFY(drawn.scan.units[u].rangeMm > controller()->params().subHealthMm);
        QVERIFY(!drawn.subHealth);
        QVERIFY(!drawn.protection);
        const Added rings = added("Sub-health and protection rings");
        QVERIFY(!rings.at(pixelOf(behindTheRobot(drawn))));  // an unlit ring is not filled
    }

    void theTrailGrowsWithEachStepAndStartsAfreshWithEachEpisode() {
        SimulationParams params = controller()->params();
        params.episodes = 3;
        controller()->setParams(params);
        controller()->setMaze(testing::corridorToExit(0.5), QString());
        const auto& history = controller()->simulation().history();
        TrailItem* trail = window_->mazeScene()->trail();
        QCOMPARE(trail->size(), std::size_t(0));
        for (std::size_t n = 1; n <= 3; ++n) {
            QTest::keyClick(window_.get(), Qt::Key_N);
            QCOMPARE(trail->size(), n);
        }
        // Ctrl+R: a new episode, an empty trail; then it grows again.
        QTest::keyClick(window_.get(), Qt::Key_R, Qt::ControlModifier);
        QCOMPARE(trail->size(), std::size_t(0));
        QTest::keyClick(window_.get(), Qt::Key_N);
        QCOMPARE(trail->size(), std::size_t(1));
        // An episode that ends at the exit: the next one's trail starts from nothing.
        const std::size_t episodes = history.episodes().size();
        for (int n = 0; n < 3000 && history.episodes().size() == episodes; ++n)
            QTest::keyClick(window_.get(), Qt::Key_N);
        QCOMPARE(history.episodes().size(), episodes + 1);
        const std::size_t ended = history.episodes()[episodes - 1].stepCount;
        QVERIFY2(ended > 1, qPrintable(QString::number(ended)));
        if (history.episodes().back().stepCount == 0)
            QTest::keyClick(window_.get(), Qt::Key_N);
        QCOMPARE(history.episodes().back().stepCount, std::size_t(1));
        QCOMPARE(trail->size(), std::size_t(1));
    }

    void aRewardEditActsOnTheNextStepsOfItsStateAndAction() {
        QVERIFY(window_->files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                           OnFailure::Quiet));
        controller()->setPauseAtEpisodeEnd(false);
        controller()->runSteps(300);
        const auto& history = controller()->simulation().history();
        const RewardTables paper = controller()->params().rewards;
        // The state and action most often rewarded from the health table so far: the cell the
        // next steps are most likely to use.
        const auto rankOf = [](const StepRecord& s) {
            return rankStateIndex({static_cast<double>(s.readingsMm[0]),
                                   static_cast<double>(s.readingsMm[1]),
                                   static_cast<double>(s.readingsMm[2])});
        };
        const auto fromHealthTable = [](const StepRecord& s) {
            return !s.has(StepRecord::kProtection) && !s.has(StepRecord::kSubHealth);
        };
        std::map<std::pair<int, int>, int> uses;
        for (std::size_t i = 0; i < history.size(); ++i)
            if (fromHealthTable(history.steps()[i]))
                ++uses[{rankOf(history.steps()[i]), actionIndex(history.steps()[i].action)}];
        QVERIFY(!uses.empty());
        const auto [state, action] =
            std::max_element(uses.begin(), uses.end(), [](const auto& a, const auto& b) {
                return a.second < b.second;
            })->first;

        // The user's edit: the cell of the health table in the window's panel.
        RewardTableModel* model =
            window_->findChild<RewardTablesPanel*>()->model(RewardTableModel::Kind::Health);
        const double before = paper.health[state][action];
        const double edited = before + 7.25;
        QVERIFY(model->setData(model->index(state, action), edited, Qt::EditRole));
        QCOMPARE(controller()->params().rewards.health[state][action], edited);

        const std::size_t editedAt = history.size();
        QTest::keyClick(window_.get(), Qt::Key_N);
        controller()->runSteps(1500);
        int editedUses = 0;
        for (std::size_t i = 0; i < history.size(); ++i) {
            const StepRecord& s = history.steps()[i];
            if (s.has(StepRecord::kProtection)) {
                QCOMPARE(s.reward, 0.0);
                continue;
            }
            const int rank = rankOf(s);
            const int a = actionIndex(s.action);
            const bool cell = fromHealthTable(s) && rank == state && a == action;
            RewardTables expected = paper;
            if (i >= editedAt)
                expected.health[state][action] = edited;
            QVERIFY2(s.reward == expected.reward(rank, s.action, s.has(StepRecord::kSubHealth)),
                     qPrintable(QString("step %1 (%2 the edit): reward %3, state %4, action %5")
                                    .arg(i + 1)
                                    .arg(i >= editedAt ? "after" : "before")
                                    .arg(s.reward)
                                    .arg(rank)
                                    .arg(a)));
            editedUses += cell && i >= editedAt ? 1 : 0;
        }
        QVERIFY2(editedUses > 0, "no step after the edit used the edited cell");
    }

  private:
    SimulationController* controller() { return window_->controller(); }
    MazeView* view() { return window_->mazeView(); }
    RobotItem* robot() { return window_->mazeScene()->robot(); }

    /// Sets the View menu's toggle `text` as a user's click would.
    void toggle(const QString& text, bool on) {
        QAction* action = testing::actionNamed(window_.get(), text);
        QVERIFY2(action && action->isCheckable(), qPrintable(text));
        if (action->isChecked() != on)
            action->trigger();
        QCOMPARE(action->isChecked(), on);
    }

    /// The view drawn with the View menu's toggle `text` on, then off; left on.
    Added added(const QString& text) {
        Added out;
        toggle(text, true);
        out.with = drawnView(*view());
        toggle(text, false);
        out.without = drawnView(*view());
        toggle(text, true);
        return out;
    }

    /// The viewport pixel of `robotLocal`, a point in the robot's frame (metres).
    QPoint pixelOf(const QPointF& robotLocal) {
        return view()->viewportTransform().map(robot()->mapToScene(robotLocal)).toPoint();
    }

    /// A point behind the robot between its protection and sub-health rings, where the rear
    /// sonars (not scanned) draw no cone.
    static QPointF behindTheRobot(const RobotSnapshot& drawn) {
        const double ringsMidM = 0.15 + (drawn.protectMm + drawn.subHealthMm) / 2000.0;
        return {-ringsMidM, 0.0};
    }

    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(LiveRunTest)
#include "LiveRunTest.moc"
