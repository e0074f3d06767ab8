#include "app/cli/HeadlessQt.h"

#include <QApplication>
#include <QLocale>

namespace qnav::cli {

HeadlessQt::HeadlessQt() {
    // No display is needed to render charts and scenes into images.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    if (!QCoreApplication::instance())
        app_ = std::make_unique<QApplication>(argc_, argv_);
    // The CLI's figures are files: their numbers never follow the user's locale ("0.5", not
    // "0,5" under LANG=de_DE), as the GUI's do.
    QLocale::setDefault(QLocale::c());
}

HeadlessQt::~HeadlessQt() = default;

}  // namespace qnav::cli
