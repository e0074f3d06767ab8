// The greedy action and Q-row drawn on the robot (widgets/scene/PolicyOverlay): the card says the
// state and each Q-value, starring every greedy one; the arrows are drawn on the side of the
// greedy action whatever the robot's heading; nothing is drawn while the toggle is off or no
// state is known; the card sits beside the robot wherever it goes.
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/PolicyOverlay.h"

#include <QGraphicsView>
#include <QImage>
#include <QLocale>
#include <QtTest>

#include <cmath>

using namespace qnav;

namespace {

PolicyOverlayValues valuesOf(double left, double right, double forward) {
    PolicyOverlayValues v;
    v.known = true;
    v.stateLabel = "[3 1 2]";
    v.q = {left, right, forward};
    return v;
}

/// The arrows' green pixels of the scene around the robot, as a view 100 px per metre with y up
/// draws them (the robot's body and cones are off; the card, up and to the right, is left out).
struct GreenCentroid {
    int count = 0;
    QPointF metres;  ///< their mean position in world coordinates, relative to the robot
};

GreenCentroid greenAround(MazeScene& scene) {
    QGraphicsView view(&scene);
    view.setRenderHint(QPainter::Antialiasing, false);
    view.resize(400, 400);
    view.setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    view.setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    view.scale(100, -100);
    view.setSceneRect(-2, -2, 4, 4);
    view.centerOn(0, 0);
    const QImage image = view.viewport()->grab().toImage();
    GreenCentroid c;
    double sx = 0, sy = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor p = image.pixelColor(x, y);
            if (p.green() > 90 && p.red() < 60 && p.blue() < 100) {
                const QPointF world = view.mapToScene(QPoint(x, y));
                if (world.x() > 0.19 && world.y() > 0.19)
                    continue;  // the card's greedy line, up and to the right
                sx += world.x();
                sy += world.y();
                ++c.count;
            }
        }
    if (c.count > 0)
        c.metres = {sx / c.count, sy / c.count};
    return c;
}

/// Only the card and the arrows: the body, cones, rays and rings are off.
void bareRobotAt(MazeScene& scene, double headingDeg) {
    RobotSnapshot s;
    s.pose = {{0.0, 0.0}, headingDeg * std::numbers::pi / 180.0};
    scene.robot()->setSnapshot(s);
    scene.robot()->setShowCones(false);
    scene.robot()->setShowRays(false);
    scene.robot()->setShowRings(false);
    scene.robotMoved();
}

}  // namespace

class PolicyOverlayTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QLocale::setDefault(QLocale::c()); }

    void theCardStarsEveryGreedyValue() {
        MazeScene scene;
        scene.setPolicy(valuesOf(0.5, -1.25, 2.0));
        QCOMPARE(scene.actionValueCard()->lines(),
                 QStringList({"State [3 1 2]", "L  0.50", "R  -1.25", "F  2.00 \u2605"}));
        scene.setPolicy(valuesOf(0.0, 0.0, 0.0));  // a fresh table: all three tie
        QCOMPARE(
            scene.actionValueCard()->lines(),
            QStringList({"State [3 1 2]", "L  0.00 \u2605", "R  0.00 \u2605", "F  0.00 \u2605"}));
        scene.setPolicy(PolicyOverlayValues{});
        QVERIFY(scene.actionValueCard()->lines().isEmpty());
    }

    void offByDefaultAndToggled() {
        MazeScene scene;
        QVERIFY(!scene.showsPolicy());
        bareRobotAt(scene, 0.0);
        scene.setPolicy(valuesOf(0.0, 0.0, 1.0));
        QCOMPARE(greenAround(scene).count, 0);  // off: nothing drawn
        scene.setShowPolicy(true);
        QVERIFY(scene.showsPolicy());
        QVERIFY(greenAround(scene).count > 0);
        scene.setPolicy(PolicyOverlayValues{});
        QCOMPARE(greenAround(scene).count, 0);  // no state: nothing drawn
    }

    void theArrowPointsToTheGreedySideAtAnyHeading() {
        for (const double headingDeg : {0.0, 90.0, 200.0}) {
            MazeScene scene;
            scene.setShowPolicy(true);
            bareRobotAt(scene, headingDeg);
            const double h = headingDeg * std::numbers::pi / 180.0;
            const QPointF ahead(std::cos(h), std::sin(h)), left(-std::sin(h), std::cos(h));
            auto along = [](QPointF a, QPointF b) { return a.x() * b.x() + a.y() * b.y(); };
            scene.setPolicy(valuesOf(0.0, 0.0, 1.0));  // F
            GreenCentroid g = greenAround(scene);
            QVERIFY(g.count > 0);
            QVERIFY2(along(g.metres, ahead) > 0.15, qPrintable(QString::number(headingDeg)));
            QVERIFY(std::abs(along(g.metres, left)) < 0.05);
            scene.setPolicy(valuesOf(1.0, 0.0, 0.0));  // L: to the robot's left
            g = greenAround(scene);
            QVERIFY2(along(g.metres, left) > 0.08, qPrintable(QString::number(headingDeg)));
            scene.setPolicy(valuesOf(0.0, 1.0, 0.0));  // R: to its right
            g = greenAround(scene);
            QVERIFY2(along(g.metres, left) < -0.08, qPrintable(QString::number(headingDeg)));
        }
    }

    void theCardFollowsTheRobot() {
        MazeScene scene;
        scene.setShowPolicy(true);
        scene.setPolicy(valuesOf(0.0, 1.0, 0.0));
        RobotSnapshot s;
        s.pose = {{1.5, -0.75}, 0.3};
        scene.robot()->setSnapshot(s);
        scene.robotMoved();
        const QPointF corner = scene.actionValueCard()->pos();
        QVERIFY(std::abs(corner.x() - 1.7) < 1e-9 && std::abs(corner.y() - (-0.55)) < 1e-9);
        // The card keeps its size in pixels: it ignores the view's scale.
        QVERIFY(
            scene.actionValueCard()->flags().testFlag(QGraphicsItem::ItemIgnoresTransformations));
    }

    void theCardStaysInTheView() {
        MazeScene scene;
        scene.setShowPolicy(true);
        scene.setPolicy(valuesOf(0.0, 1.0, 0.0));
        QGraphicsView view(&scene);
        view.resize(400, 400);
        view.scale(100, -100);
        view.setSceneRect(-2, -2, 4, 4);
        view.centerOn(0, 0);
        auto cardInView = [&] {
            const QRectF card = scene.actionValueCard()->boundingRect().translated(
                QPointF(view.mapFromScene(scene.actionValueCard()->pos())));
            return QRectF(view.viewport()->rect()).contains(card);
        };
        for (const QPointF robot : {QPointF(0, 0), QPointF(1.7, 0), QPointF(0, 1.7),
                                    QPointF(1.7, 1.7), QPointF(-1.7, -1.7)}) {
            RobotSnapshot s;
            s.pose = {{robot.x(), robot.y()}, 0.0};
            scene.robot()->setSnapshot(s);
            scene.robotMoved();
            scene.fitActionValueCardIn(view);
            QVERIFY2(cardInView(),
                     qPrintable(QString("robot at %1, %2").arg(robot.x()).arg(robot.y())));
            // Still beside the robot, not over its body.
            QVERIFY(std::abs((scene.actionValueCard()->pos() - robot).manhattanLength() - 0.4) <
                    1e-9);
        }
    }
};

QTEST_MAIN(PolicyOverlayTest)
#include "PolicyOverlayTest.moc"
