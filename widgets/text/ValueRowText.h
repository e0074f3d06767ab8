#pragma once
// The rows of a run's values as the window names them, in the student's language: a state's
// vector ("[1 3 2]"), or linear Q's feature ("left near 400 mm", "links bei 400 mm"). The core
// names features in English for files (LinearFeatures::key) and logs; the window says them here.

#include "core/learning/ValueRows.h"

#include <QCoreApplication>
#include <QString>

namespace qnav {

/// Feature `f` of linear Q, translated.
inline QString featureLabel(const LinearFeatures& features, int f) {
    int distance = 0;
    double centreMm = 0.0;
    if (features.radialFeature(f, distance, centreMm)) {
        const QString sides[] = {QCoreApplication::translate("ValueRowText", "left"),
                                 QCoreApplication::translate("ValueRowText", "right"),
                                 QCoreApplication::translate("ValueRowText", "front")};
        return QCoreApplication::translate("ValueRowText", "%1 near %2 mm")
            .arg(sides[distance])
            .arg(static_cast<long>(centreMm + 0.5));
    }
    const int bias = 3 * features.settings().centresPerDistance;
    if (f == bias)
        return QCoreApplication::translate("ValueRowText", "bias");
    return QCoreApplication::translate("ValueRowText", "rank %1")
        .arg(QString::fromStdString(
            stateVectorText(kRankStateLabels[static_cast<std::size_t>(f - bias - 1)])));
}

/// Row `row` of `rows`, translated where it has words.
inline QString valueRowLabel(const ValueRows& rows, int row) {
    if (const LinearFeatures* features = rows.features())
        return featureLabel(*features, row);
    return QString::fromStdString(rows.label(row));
}

}  // namespace qnav
