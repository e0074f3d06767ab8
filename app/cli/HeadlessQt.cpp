#include "app/cli/HeadlessQt.h"

#include <QApplication>

namespace qnav::cli {

HeadlessQt::HeadlessQt() {
    // No display is needed to render charts and scenes into images.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    if (!QCoreApplication::instance())
        app_ = std::make_unique<QApplication>(argc_, argv_);
}

HeadlessQt::~HeadlessQt() = default;

}  // namespace qnav::cli
