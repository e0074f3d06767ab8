#include "widgets/figures/FigureExport.h"

#include "core/common/AtomicFileSet.h"

#include <QBuffer>
#include <QChart>
#include <QChartView>
#include <QFile>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>
#include <QWidget>

namespace qnav {

namespace {

/// Through the core's atomic writer, as every file QNav writes: whole or not at all, flushed to
/// the disk, a replaced file's mode and links kept.
bool writeBytes(const QString& path, const QByteArray& bytes, QString* error) {
    try {
        writeFileAtomically(QFile::encodeName(path).toStdString(), bytes.toStdString());
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

template <typename Render>
bool saveRendered(const QString& path, const QSize& size, Render render, QString* error) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (suffix == "svg") {
        QSvgGenerator generator;
        generator.setOutputDevice(&buffer);
        generator.setSize(size);
        generator.setViewBox(QRect(QPoint(0, 0), size));
        generator.setTitle(QFileInfo(path).baseName());
        generator.setDescription(QObject::tr("Made by QNav"));
        QPainter painter(&generator);
        render(painter);
        painter.end();
    } else if (suffix == "png" || suffix == "jpg" || suffix == "jpeg") {
        QImage image(size * 2, QImage::Format_ARGB32_Premultiplied);  // 2x for print and slides
        image.setDevicePixelRatio(2.0);
        image.fill(Qt::white);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        render(painter);
        painter.end();
        image.save(&buffer, suffix == "png" ? "PNG" : "JPG");
    } else {
        if (error)
            *error = QObject::tr("%1: unknown figure format (use .png or .svg)").arg(path);
        return false;
    }
    return writeBytes(path, bytes, error);
}

}  // namespace

bool saveWidgetFigure(QWidget* widget, const QString& path, QString* error) {
    return saveRendered(
        path, widget->size(), [widget](QPainter& painter) { widget->render(&painter); }, error);
}

bool saveChartFigure(QChart* chart, const QSize& size, const QString& path, QString* error) {
    // The chart may already live in a view; render it through its own scene when it has one.
    if (QGraphicsScene* scene = chart->scene()) {
        const QRectF source = chart->sceneBoundingRect();
        return saveRendered(
            path, source.size().toSize(),
            [&](QPainter& painter) {
                scene->render(&painter, QRectF(QPointF(0, 0), source.size()), source);
            },
            error);
    }
    QGraphicsScene scene;
    scene.addItem(chart);
    chart->resize(size);
    const bool ok = saveRendered(
        path, size,
        [&](QPainter& painter) {
            scene.render(&painter, QRectF(QPointF(0, 0), size), QRectF(QPointF(0, 0), size));
        },
        error);
    scene.removeItem(chart);
    return ok;
}

bool savePaintedFigure(const QSize& size, const std::function<void(QPainter&)>& paint,
                       const QString& path, QString* error) {
    return saveRendered(path, size, paint, error);
}

}  // namespace qnav
