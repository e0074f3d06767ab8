#include "widgets/panels/StateLegend.h"

#include <QCoreApplication>

namespace qnav {

QString stateLegend(const StateEncoder& encoder) {
    switch (encoder.encoding()) {
        case StateEncoding::Rank:
            break;
        case StateEncoding::RankHealth:
            return QCoreApplication::translate(
                       "StateLegend",
                       "ranks of left, right, front, 1 = smallest; sub: a distance below %1 mm, "
                       "health: none")
                .arg(encoder.subHealthMm(), 0, 'f', 0);
        case StateEncoding::Binned:
            return QCoreApplication::translate(
                       "StateLegend",
                       "levels of left, right, front: n(ear) below %1 mm, m(id) below %2 mm, "
                       "f(ar) from %2 mm; then their ranks, 1 = smallest")
                .arg(encoder.subHealthMm(), 0, 'f', 0)
                .arg(encoder.farMm(), 0, 'f', 0);
    }
    return QCoreApplication::translate("StateLegend", "ranks of left, right, front; 1 = smallest");
}

}  // namespace qnav
