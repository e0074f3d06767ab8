#pragma once
// The keys of what the window remembers between sessions (QSettings, in the user's QNav.conf).
// One list, so that a key is spelt once and a reader of the settings file finds every one here.

namespace qnav::settings_keys {

inline constexpr char kGeometry[] = "geometry";        ///< the window's place and size
inline constexpr char kWindowState[] = "windowState";  ///< its docks and toolbars
inline constexpr char kSpeed[] = "speed";        ///< index into SimulationController::speeds()
inline constexpr char kLastMaze[] = "lastMaze";  ///< opened again at the next start
inline constexpr char kRecentMazes[] = "recentMazes";  ///< File > Open recent, newest first
/// The folder File > Export figures offered last.
inline constexpr char kExportFiguresDir[] = "exportFiguresDir";
/// The run's history in memory and in its file store, MB (see docs/hardening.md).
inline constexpr char kHistoryMemoryMb[] = "historyMemoryMB";
inline constexpr char kHistoryStoreMb[] = "historyStoreMB";

}  // namespace qnav::settings_keys
