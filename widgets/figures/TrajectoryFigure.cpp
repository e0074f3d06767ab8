#include "widgets/figures/TrajectoryFigure.h"

#include "widgets/charts/NiceNumbers.h"
#include "widgets/figures/FigureExport.h"
#include "widgets/scene/MazeScene.h"

#include <QFontMetricsF>
#include <QLinearGradient>
#include <QPainter>

#include <cmath>
#include <numbers>

namespace qnav {

namespace {

QFont fontOfPixels(double pixels, bool bold = false) {
    QFont font;
    font.setPixelSize(static_cast<int>(std::lround(pixels)));
    font.setBold(bold);
    return font;
}

/// The decision poses of the episode and its final pose: the path the robot drove.
std::vector<QPointF> episodePath(const History& history, const EpisodeRecord& episode) {
    std::vector<QPointF> points;
    points.reserve(episode.stepCount + 1);
    for (std::size_t i = 0; i < episode.stepCount; ++i) {
        const StepRecord& s = history.steps()[episode.firstStep + i];
        points.emplace_back(s.xM, s.yM);
    }
    if (episode.finished || episode.stepCount > 0)
        points.emplace_back(episode.finalXM, episode.finalYM);
    return points;
}

void drawLegendSwatch(QPainter& painter, const QRectF& box, const QString& text,
                      const std::function<void(QPainter&, const QRectF&)>& swatch) {
    painter.save();
    swatch(painter, QRectF(box.left(), box.top(), 26, box.height()));
    painter.restore();
    painter.setPen(Qt::black);
    painter.drawText(QRectF(box.left() + 32, box.top(), box.width() - 32, box.height()),
                     Qt::AlignVCenter | Qt::AlignLeft, text);
}

}  // namespace

void paintTrajectoryFigure(QPainter& painter, const QSize& size, const Maze& maze,
                           const History& history, std::size_t episodeIndex) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(QRectF(QPointF(0, 0), size), Qt::white);

    const EpisodeRecord* episode =
        episodeIndex < history.episodes().size() ? &history.episodes()[episodeIndex] : nullptr;
    MazeScene scene;
    scene.setMaze(maze);
    const std::vector<QPointF> path =
        episode ? episodePath(history, *episode) : std::vector<QPointF>{};
    scene.trail()->setPoints(path);
    scene.trail()->setLineScale(1.3);
    RobotItem* robot = scene.robot();
    robot->setShowCones(false);
    robot->setShowRays(false);
    robot->setShowRings(false);
    RobotSnapshot snapshot;
    snapshot.pose = episode ? episode->finalPose() : maze.start.pose();
    robot->setSnapshot(snapshot);

    // --- layout -------------------------------------------------------------------------------
    const double titleHeight = 58, left = 62, bottom = 52, legendWidth = 190, right = 16;
    const QRectF available(left, titleHeight, size.width() - left - legendWidth - right,
                           size.height() - titleHeight - bottom);
    const QRectF world = scene.mazeRect();  // metres, y up
    const double scale =
        std::min(available.width() / world.width(), available.height() / world.height());
    const QSizeF plotSize(world.width() * scale, world.height() * scale);
    const QRectF plot(available.left() + (available.width() - plotSize.width()) / 2,
                      available.top() + (available.height() - plotSize.height()) / 2,
                      plotSize.width(), plotSize.height());
    auto toPixel = [&](double x, double y) {
        return QPointF(plot.left() + (x - world.left()) * scale,
                       plot.bottom() - (y - world.top()) * scale);
    };

    // --- title --------------------------------------------------------------------------------
    painter.setPen(Qt::black);
    painter.setFont(fontOfPixels(17, true));
    painter.drawText(QRectF(0, 6, size.width(), 24), Qt::AlignHCenter | Qt::AlignVCenter,
                     QObject::tr("Trajectory of the robot, coloured by time (paper Fig. 8)"));
    QString subtitle = QString::fromStdString(maze.name);
    if (episode) {
        subtitle += QObject::tr(", episode %1: ").arg(episode->episode);
        subtitle += episode->escaped
                        ? QObject::tr("got out after %1 steps").arg(episode->stepCount)
                        : QObject::tr("did not get out in %1 steps").arg(episode->stepCount);
    }
    painter.setFont(fontOfPixels(13));
    painter.drawText(QRectF(0, 30, size.width(), 20), Qt::AlignHCenter | Qt::AlignVCenter,
                     subtitle);

    // --- grid and axes ------------------------------------------------------------------------
    const double step = niceStep(std::max(world.width(), world.height()) / 7.0);
    painter.setFont(fontOfPixels(12));
    QPen gridPen(QColor(225, 225, 225), 1);
    for (double x = std::ceil(world.left() / step) * step; x <= world.right() + 1e-9; x += step) {
        const QPointF p = toPixel(x, world.top());
        painter.setPen(gridPen);
        painter.drawLine(QPointF(p.x(), plot.top()), QPointF(p.x(), plot.bottom()));
        painter.setPen(Qt::black);
        painter.drawLine(QPointF(p.x(), plot.bottom()), QPointF(p.x(), plot.bottom() + 5));
        painter.drawText(QRectF(p.x() - 30, plot.bottom() + 6, 60, 16), Qt::AlignCenter,
                         QString::number(x, 'g', 4));
    }
    for (double y = std::ceil(world.top() / step) * step; y <= world.bottom() + 1e-9; y += step) {
        const QPointF p = toPixel(world.left(), y);
        painter.setPen(gridPen);
        painter.drawLine(QPointF(plot.left(), p.y()), QPointF(plot.right(), p.y()));
        painter.setPen(Qt::black);
        painter.drawLine(QPointF(plot.left() - 5, p.y()), QPointF(plot.left(), p.y()));
        painter.drawText(QRectF(plot.left() - 48, p.y() - 8, 40, 16),
                         Qt::AlignRight | Qt::AlignVCenter, QString::number(y, 'g', 4));
    }
    painter.setFont(fontOfPixels(13));
    painter.drawText(QRectF(plot.left(), plot.bottom() + 26, plot.width(), 20), Qt::AlignCenter,
                     QObject::tr("x (m)"));
    painter.save();
    painter.translate(16, plot.center().y());
    painter.rotate(-90);
    painter.drawText(QRectF(-plot.height() / 2, -10, plot.height(), 20), Qt::AlignCenter,
                     QObject::tr("y (m)"));
    painter.restore();

    // --- the maze scene, y up -----------------------------------------------------------------
    painter.save();
    painter.setClipRect(plot);
    QTransform worldToPixel;
    worldToPixel.translate(plot.left(), plot.bottom());
    worldToPixel.scale(scale, -scale);
    worldToPixel.translate(-world.left(), -world.top());
    painter.setTransform(worldToPixel, true);
    scene.render(&painter, world, world, Qt::IgnoreAspectRatio);
    painter.restore();
    painter.setPen(QPen(Qt::black, 1));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(plot);

    // Labels on the start and the exit, drawn upright in pixel space.
    painter.setFont(fontOfPixels(12, true));
    const QPointF start = toPixel(maze.start.positionM.x(), maze.start.positionM.y());
    painter.setPen(QColor(60, 60, 60));
    painter.drawText(QRectF(start.x() + 14, start.y() + 6, 60, 16),
                     Qt::AlignLeft | Qt::AlignVCenter, QObject::tr("start"));
    const QPointF exitCentre = toPixel((maze.exit.minM.x() + maze.exit.maxM.x()) / 2,
                                       (maze.exit.minM.y() + maze.exit.maxM.y()) / 2);
    painter.setPen(QColor(20, 120, 50));
    painter.drawText(QRectF(exitCentre.x() - 30, exitCentre.y() - 8, 60, 16), Qt::AlignCenter,
                     QObject::tr("exit"));

    // --- colour bar: time -------------------------------------------------------------------
    const double barLeft = plot.right() + 28;
    const QRectF bar(barLeft, plot.top() + 22, 18, std::min(240.0, plot.height() * 0.45));
    QLinearGradient gradient(bar.bottomLeft(), bar.topLeft());
    for (int i = 0; i <= 10; ++i)
        gradient.setColorAt(i / 10.0, TrailItem::colorAt(i / 10.0));
    painter.fillRect(bar, gradient);
    painter.setPen(Qt::black);
    painter.drawRect(bar);
    painter.setFont(fontOfPixels(13, true));
    painter.drawText(QRectF(barLeft - 4, plot.top(), legendWidth, 18),
                     Qt::AlignLeft | Qt::AlignVCenter, QObject::tr("time (step)"));
    painter.setFont(fontOfPixels(12));
    const int steps = episode ? static_cast<int>(episode->stepCount) : 0;
    for (int i = 0; i <= 4; ++i) {
        const double t = i / 4.0;
        const double y = bar.bottom() - t * bar.height();
        painter.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 4, y));
        const int label = static_cast<int>(std::lround(t * steps));
        painter.drawText(QRectF(bar.right() + 8, y - 8, 80, 16), Qt::AlignLeft | Qt::AlignVCenter,
                         i == 0 ? QObject::tr("0 (start)") : QString::number(label));
    }

    // --- legend -------------------------------------------------------------------------------
    double y = bar.bottom() + 30;
    const double rowHeight = 24;
    painter.setFont(fontOfPixels(12));
    auto row = [&](const QString& text,
                   const std::function<void(QPainter&, const QRectF&)>& swatch) {
        drawLegendSwatch(painter, QRectF(barLeft, y, legendWidth - 10, rowHeight - 4), text,
                         swatch);
        y += rowHeight;
    };
    if (!maze.walls.empty())
        row(QObject::tr("wall"), [](QPainter& p, const QRectF& r) {
            p.setPen(QPen(QColor(40, 40, 50), 4, Qt::SolidLine, Qt::RoundCap));
            p.drawLine(QPointF(r.left() + 2, r.center().y()),
                       QPointF(r.right() - 2, r.center().y()));
        });
    if (!maze.cones.empty())
        row(QObject::tr("cone"), [](QPainter& p, const QRectF& r) {
            p.setPen(QPen(QColor(200, 80, 0), 1.5));
            p.setBrush(QColor(255, 140, 30));
            p.drawEllipse(r.center(), 6, 6);
        });
    if (!maze.boxes.empty())
        row(QObject::tr("box"), [](QPainter& p, const QRectF& r) {
            p.setPen(QPen(QColor(120, 80, 30), 1.5));
            p.setBrush(QColor(205, 160, 100));
            p.drawRect(QRectF(r.center().x() - 9, r.center().y() - 6, 18, 12));
        });
    row(QObject::tr("exit region"), [](QPainter& p, const QRectF& r) {
        p.setPen(QPen(QColor(20, 140, 60), 1.5));
        p.setBrush(QColor(60, 200, 100, 70));
        p.drawRect(r.adjusted(2, 2, -2, -2));
    });
    row(QObject::tr("start pose"), [](QPainter& p, const QRectF& r) {
        QPen dashed(QColor(90, 90, 90), 1.2, Qt::DashLine);
        p.setPen(dashed);
        p.setBrush(Qt::NoBrush);
        p.drawRect(r.adjusted(5, 2, -5, -2));
    });
    row(QObject::tr("robot's path"), [](QPainter& p, const QRectF& r) {
        QLinearGradient g(r.topLeft(), r.topRight());
        g.setColorAt(0, TrailItem::colorAt(0));
        g.setColorAt(0.5, TrailItem::colorAt(0.5));
        g.setColorAt(1, TrailItem::colorAt(1));
        p.setPen(QPen(QBrush(g), 3, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(r.left() + 2, r.center().y()), QPointF(r.right() - 2, r.center().y()));
    });
    row(QObject::tr("robot at the end"), [](QPainter& p, const QRectF& r) {
        // The robot's octagon as RobotItem draws it.
        QPolygonF octagon;
        for (int k = 0; k < 8; ++k) {
            const double angle = (22.5 + 45.0 * k) * std::numbers::pi / 180.0;
            octagon << r.center() + QPointF(8.5 * std::cos(angle), 8.5 * std::sin(angle));
        }
        p.setPen(QPen(QColor(60, 10, 10), 1.2));
        p.setBrush(QColor(200, 40, 40));
        p.drawPolygon(octagon);
    });
    painter.restore();
}

bool saveTrajectoryFigure(const Maze& maze, const History& history, std::size_t episodeIndex,
                          const QSize& size, const QString& path, QString* error) {
    return savePaintedFigure(
        size,
        [&](QPainter& painter) {
            paintTrajectoryFigure(painter, size, maze, history, episodeIndex);
        },
        path, error);
}

}  // namespace qnav
