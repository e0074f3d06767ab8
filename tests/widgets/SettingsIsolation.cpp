// Linked into every widget test: before main, the application gets QNav's names and Qt's
// standard-paths test mode is switched on, so that QSettings (and any standard location) is
// under ~/.qttest, never the user's real ~/.config/QNav. CTest also gives each test a HOME and
// XDG folders of its own in the build tree (tests/CMakeLists.txt), so even that stays out of the
// user's home. SettingsIsolationTest checks both.

#include "widgets/session/AppIdentity.h"

#include <QStandardPaths>

namespace {

const bool isolated = [] {
    QStandardPaths::setTestModeEnabled(true);
    qnav::setApplicationIdentity();
    return true;
}();

}  // namespace
