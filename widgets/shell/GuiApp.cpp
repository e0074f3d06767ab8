#include "widgets/shell/GuiApp.h"

#include "core/common/AtomicFileSet.h"
#include "core/config/BundledMazes.h"
#include "widgets/session/AppIdentity.h"
#include "widgets/session/ParameterEditing.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/Autosave.h"
#include "widgets/shell/GuiOptions.h"
#include "widgets/shell/MainWindow.h"
#include "widgets/shell/Translations.h"

#include <QApplication>
#include <QBuffer>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QTemporaryDir>

#include <iostream>
#include <memory>

// Q_INIT_RESOURCE must be used outside any namespace; this wraps it.
static void initQnavResources() {
    Q_INIT_RESOURCE(qnav);
}

namespace qnav {

namespace {

/// The application's name, version, icon and desktop entry.
void identifyApplication() {
    initQnavResources();  // the icon lives in the static widgets library
    setApplicationIdentity();
    QApplication::setApplicationVersion(QNAV_VERSION);
    QApplication::setWindowIcon(QIcon(":/qnav/qnav.svg"));
    // The installed menu entry's name, so that a desktop matches the window to it.
    QGuiApplication::setDesktopFileName(QNAV_APP_ID);
}

/// The window's language before any window or message: --lang, else the system's.
void installChosenLanguage(const GuiOptions& options) {
    const QLocale locale = options.language.value_or(QLocale::system());
    const LanguageChoice language = installLanguage(locale);
    if (options.language && !language.qnavCatalogue)
        std::cerr << "qnav: warning: no "
                  << QLocale::languageToString(locale.language()).toStdString()
                  << " translation of QNav; the window is in English\n";
}

/// The maze to open: the one the command line names, else where the user left off (if that file
/// is still there; never for a screenshot, which shows what its command says), else the spiral.
QString startMazePath(const GuiOptions& options) {
    if (!options.mazePath.isEmpty())
        return options.mazePath;
    if (!options.takesScreenshot()) {
        const QString last = QSettings().value(settings_keys::kLastMaze).toString();
        if (!last.isEmpty() && QFileInfo::exists(last))
            return last;
    }
    return QString::fromStdString(findBundledMaze("spiral.json")
                                      .value_or("")
                                      .string());  // the paper's maze, wherever QNav is
}

/// A screenshot shows the default layout, not the user's, and must leave the user's settings
/// (recent files, layout, last maze) alone: while this lives, settings live in a folder of their
/// own, thrown away at its end.
class ThrowawaySettings {
  public:
    ThrowawaySettings() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, folder_.path());
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, folder_.path());
    }

  private:
    QTemporaryDir folder_;
};

/// Prints what a --run-seconds run did live when it ends, for the speed table of docs/speed.md
/// (scripts/bench.sh).
void reportLiveRunAtItsEnd(MainWindow& window) {
    const std::size_t stepsBefore = window.controller()->simulation().history().size();
    QElapsedTimer clock;
    clock.start();
    QObject::connect(&window, &MainWindow::liveRunEnded, &window, [&window, stepsBefore, clock] {
        const auto& history = window.controller()->simulation().history();
        const double seconds = static_cast<double>(clock.elapsed()) / 1000.0;
        const auto made = static_cast<double>(history.size() - stepsBefore);
        std::cout << "qnav: " << history.size() - stepsBefore << " decisions in " << seconds
                  << " s live (" << static_cast<long long>(made / seconds) << " per second), "
                  << history.episodes().size() << " episodes" << std::endl;
    });
}

/// Saves the whole window as `file` (PNG) once its layout has settled, through the core's
/// atomic writer as every file QNav writes. 0, or 1 with a message.
int saveScreenshot(MainWindow& window, const QString& file) {
    for (int i = 0; i < 5; ++i)  // docks and chart views settle
        QApplication::processEvents();
    window.prepareForScreenshot();
    for (int i = 0; i < 5; ++i)
        QApplication::processEvents();
    const QPixmap pixmap = window.grab();
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    try {
        if (!pixmap.save(&buffer, "PNG"))
            throw std::runtime_error("the picture could not be made");
        writeFileAtomically(QFile::encodeName(file).toStdString(), png.toStdString());
    } catch (const std::exception& e) {
        std::cerr << "qnav: error: " << file.toStdString() << ": cannot write the screenshot ("
                  << e.what() << ")\n";
        return 1;
    }
    std::cout << "qnav: wrote " << file.toStdString() << " (" << pixmap.width() << " x "
              << pixmap.height() << ")\n";
    return 0;
}

}  // namespace

int runGui(int argc, char** argv) {
    // A screenshot needs no screen: with no display and no platform chosen, render offscreen
    // rather than fail to connect to X.
    if (screenshotRequested(argc, argv) && qEnvironmentVariableIsEmpty("DISPLAY") &&
        qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
        qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    identifyApplication();
    const auto read = readGuiOptions(QCoreApplication::arguments());
    if (const auto* exit = std::get_if<GuiExit>(&read))
        return exit->status;
    const GuiOptions& options = std::get<GuiOptions>(read);
    installChosenLanguage(options);
    for (const QString& note : options.notes)
        std::cerr << "qnav: note: " << note.toStdString() << '\n';
    const QString mazePath = startMazePath(options);
    std::unique_ptr<ThrowawaySettings> screenshotSettings;
    if (options.takesScreenshot())
        screenshotSettings = std::make_unique<ThrowawaySettings>();

    MainWindow window;
    // A script has nobody to ask.
    window.files()->setAsksBeforeDiscardingRun(!options.takesScreenshot());
    window.controller()->setParams(options.params);
    window.parameterEditing()->showParams(options.params);
    if (!mazePath.isEmpty()) {
        QString error;
        if (!window.files()->openMaze(mazePath, &error, OnFailure::Quiet)) {
            std::cerr << "qnav: error: " << error.toStdString() << '\n';
            return 2;
        }
    }
    window.controller()->resetLearning();
    if (options.takesScreenshot())
        window.resize(options.screenshotSize);
    window.show();
    // Crash safety for an interactive session (not for a scripted screenshot or timing run).
    Autosave autosave({window.controller(), window.files(), window.mazeEditor()});
    if (options.interactive()) {
        offerAutosaveRestore(autosave, &window);
        autosave.start();
    }
    if (options.speedIndex >= 0)
        window.controller()->setSpeedIndex(options.speedIndex);
    if (options.decisionsAtStart > 0)
        window.controller()->runSteps(options.decisionsAtStart);
    if (options.liveSeconds > 0.0) {
        // The real event loop: frames, chart refreshes and repaints as a user sees them.
        reportLiveRunAtItsEnd(window);
        window.runLiveFor(options.liveSeconds);
        if (options.takesScreenshot()) {
            // Until the time is up, or the window is closed (which ends every event loop).
            QEventLoop live;
            QObject::connect(&window, &MainWindow::liveRunEnded, &live, &QEventLoop::quit);
            live.exec();
        }
    }
    if (options.takesScreenshot())
        return saveScreenshot(window, options.screenshotFile);

    const int status = QApplication::exec();
    // A clean exit with nothing unsaved: nothing to restore next time. Else the copy stays, to
    // be offered at the next start.
    if (window.closedWithNothingUnsaved())
        autosave.discard();
    else if (options.interactive())
        autosave.saveNow();
    return status;
}

}  // namespace qnav
