#pragma once
// What every drawing of the maze in a scene shares (the maze scene, the editor's overlay and
// tools): a core point as Qt's, and a pen of a width in pixels whatever the zoom.

#include "core/common/Geometry.h"

#include <QColor>
#include <QPen>
#include <QPointF>

namespace qnav {

/// The same point in Qt's type (metres stay metres: the view flips y).
inline QPointF toQt(const Vec2& v) {
    return {v.x(), v.y()};
}

/// A cosmetic pen (its width in pixels at any zoom) with round caps.
inline QPen cosmeticPen(const QColor& color, double width, Qt::PenStyle style = Qt::SolidLine) {
    QPen pen(color, width, style);
    pen.setCosmetic(true);
    pen.setCapStyle(Qt::RoundCap);
    return pen;
}

}  // namespace qnav
