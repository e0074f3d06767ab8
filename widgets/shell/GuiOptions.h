#pragma once
// The qnav program's command line, read and checked whole before any window opens: what to
// open, the run's parameters (layered as qnav-cli layers them), what to do at start, and for
// --screenshot the file and the window size. A bad option gives its message and exit status 2.

#include "core/params/SimulationParams.h"

#include <QLocale>
#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>
#include <variant>

namespace qnav {

struct GuiOptions {
    /// The maze the command line names (a file, or a bundled maze by name, as in qnav-cli),
    /// else the maze of a --preset scenario; empty when it names none.
    QString mazePath;
    SimulationParams params;
    /// --lang, when given; else the system's language.
    std::optional<QLocale> language;
    int decisionsAtStart = 0;  ///< --decisions (or its old name --steps)
    int speedIndex = -1;       ///< --speed as an index of SimulationController::speeds(); -1: unset
    double liveSeconds = 0.0;  ///< --run-seconds: run live this long after the decisions
    QString screenshotFile;    ///< --screenshot; empty when none
    QSize screenshotSize{1600, 1000};
    /// Notes for stderr that are no error (an old option name).
    QStringList notes;

    bool takesScreenshot() const { return !screenshotFile.isEmpty(); }
    /// A session a person uses (autosave, restore offer): no screenshot, nothing scripted.
    bool interactive() const {
        return !takesScreenshot() && decisionsAtStart == 0 && liveSeconds == 0.0;
    }
};

/// What reading the command line ended in when no window is to open: the exit status, after
/// --help or --version (0) or a message on stderr (2).
struct GuiExit {
    int status = 0;
};

/// Reads `arguments` (argv[0] first). Prints --help, --version and errors itself.
std::variant<GuiOptions, GuiExit> readGuiOptions(const QStringList& arguments);

/// True when argv asks for --screenshot (read before the application exists, to choose the
/// platform).
bool screenshotRequested(int argc, char** argv);

}  // namespace qnav
