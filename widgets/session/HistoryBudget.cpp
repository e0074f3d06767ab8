#include "widgets/session/HistoryBudget.h"

#include "widgets/session/SettingsKeys.h"
#include "widgets/session/SimulationController.h"

#include <QDir>
#include <QSettings>
#include <QStandardPaths>

#include <algorithm>

namespace qnav {

void applySavedHistoryBudget(SimulationController& controller) {
    const QSettings settings;
    // 0 keeps the whole history in memory; the bounds keep a mistyped setting from shifting
    // past the size type.
    const qlonglong residentMb = std::clamp<qlonglong>(
        settings.value(settings_keys::kHistoryMemoryMb, kDefaultHistoryMemoryMB).toLongLong(), 0,
        1 << 20);
    const qlonglong storeMb = std::clamp<qlonglong>(
        settings.value(settings_keys::kHistoryStoreMb, kDefaultHistoryStoreMB).toLongLong(), 1,
        1 << 26);
    QString cache = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
    if (cache.isEmpty() || !QDir().mkpath(cache))
        cache = QDir::tempPath();
    controller.setHistoryMemoryBudget(static_cast<std::size_t>(residentMb) << 20, cache,
                                      static_cast<std::size_t>(storeMb) << 20);
}

}  // namespace qnav
