#include "widgets/shell/GuiApp.h"

#include "core/config/BundledMazes.h"
#include "core/config/ParamSources.h"
#include "core/config/Presets.h"
#include "core/config/Scenarios.h"
#include "widgets/session/AppIdentity.h"
#include "widgets/session/ParameterEditing.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/Autosave.h"
#include "widgets/shell/BundledMazes.h"
#include "widgets/shell/MainWindow.h"
#include "widgets/shell/Translations.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QScreen>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>

#include <iostream>
#include <string_view>

// Q_INIT_RESOURCE must be used outside any namespace; this wraps it.
static void initQnavResources() {
    Q_INIT_RESOURCE(qnav);
}

namespace qnav {

namespace {

int usageError(const QString& message) {
    std::cerr << "qnav: error: " << message.toStdString() << "\n(see qnav --help)\n";
    return 2;
}

}  // namespace

int runGui(int argc, char** argv) {
    // A screenshot needs no screen: with no display and no platform chosen, render offscreen
    // rather than fail to connect to X.
    bool screenshotRequested = false;
    for (int i = 1; i < argc; ++i)
        screenshotRequested =
            screenshotRequested || std::string_view(argv[i]).starts_with("--screenshot");
    if (screenshotRequested && qEnvironmentVariableIsEmpty("DISPLAY") &&
        qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
        qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    initQnavResources();  // the icon lives in the static widgets library
    setApplicationIdentity();
    QApplication::setApplicationVersion(QNAV_VERSION);
    QApplication::setWindowIcon(QIcon(":/qnav/qnav.svg"));
    // The installed menu entry's name, so that a desktop matches the window to it.
    QGuiApplication::setDesktopFileName(QNAV_APP_ID);

    QCommandLineParser parser;
    parser.setApplicationDescription(
        "QNav: watch an AmigoBot learn by Q-learning to drive out of a spiral maze "
        "(\"A Reinforcement Learning Based Robotic Navigation System\").");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("maze", "Maze file to open (default: the paper's spiral).",
                                 "[MAZE]");
    QCommandLineOption decisions("decisions", "Make N decisions at start (no animation).", "N");
    // qnav-cli's --steps is each episode's step limit; the window's old --steps made decisions.
    QCommandLineOption steps("steps",
                             "The old name of --decisions (qnav-cli --steps is the step "
                             "limit of each episode; here use --set max_steps=N).",
                             "N");
    QCommandLineOption episodes("episodes", "Episodes of the run, the Q-table kept between them.",
                                "N");
    QCommandLineOption config(
        "config", "JSON file of parameters (and \"preset\", \"rewards\"), as qnav-cli reads it.",
        "FILE");
    QCommandLineOption screenshot(
        "screenshot", "Save the whole window to FILE (PNG) after --decisions, then exit.", "FILE");
    QCommandLineOption set("set", "Set a parameter, key=value (repeatable; see qnav-cli params).",
                           "key=value");
    QCommandLineOption preset(
        "preset",
        "Start from a named parameter set or classroom scenario (see qnav-cli presets, qnav-cli "
        "scenarios); a scenario also opens its maze unless MAZE is given.",
        "NAME");
    QCommandLineOption seed("seed", "Seed of the run.", "N");
    QCommandLineOption speed("speed",
                             "Speed: a multiple of real AmigoBot time, " +
                                 SimulationController::speedChoicesText() +
                                 " (as fast as possible).",
                             "SPEED");
    QCommandLineOption runSeconds(
        "run-seconds",
        "After --decisions, press Run and let the window run live for S seconds (then, with "
        "--screenshot, pause and save it).",
        "S");
    QCommandLineOption lang(
        "lang",
        "Language of the window, e.g. de or en (default: the system locale, from LANG). Numbers "
        "in the window follow it; the files QNav writes never do.",
        "LANG");
    QCommandLineOption size("size",
                            "Window size for --screenshot, WIDTHxHEIGHT (default 1600x1000).",
                            "WxH", "1600x1000");
    for (const auto* o : {&decisions, &steps, &screenshot, &set, &preset, &config, &episodes, &seed,
                          &size, &speed, &runSeconds, &lang})
        parser.addOption(*o);
    if (!parser.parse(QCoreApplication::arguments()))
        return usageError(parser.errorText());
    if (parser.isSet("help")) {
        std::cout << parser.helpText().toStdString();
        return 0;
    }
    if (parser.isSet("version")) {
        std::cout << "qnav " << QNAV_VERSION << "\n";
        return 0;
    }

    // The language before any window or message: --lang, else the system's.
    QLocale locale = QLocale::system();
    if (parser.isSet(lang)) {
        const auto named = localeNamed(parser.value(lang));
        if (!named)
            return usageError("--lang: \"" + parser.value(lang) + "\" names no language (try " +
                              (QStringList{"en"} + translatedLanguages()).join(", ") + ")");
        locale = *named;
    }
    const LanguageChoice language = installLanguage(locale);
    if (parser.isSet(lang) && !language.qnavCatalogue)
        std::cerr << "qnav: warning: no "
                  << QLocale::languageToString(locale.language()).toStdString()
                  << " translation of QNav; the window is in English\n";

    // Each source over the last, as qnav-cli layers them (core's layerParams); the first problem
    // names its option or file.
    ParamLayers layers;
    layers.preset = parser.value(preset).toStdString();
    layers.configFile = parser.value(config).toStdString();
    for (const QString& assignment : parser.values(set))
        layers.settings.push_back(assignment.toStdString());
    std::optional<QString> problem;
    if (parser.isSet(episodes)) {
        bool ok = false;
        layers.episodes = parser.value(episodes).toInt(&ok);
        if (!ok)
            problem = "--episodes: expected a whole number, got \"" + parser.value(episodes) + "\"";
    }
    if (parser.isSet(seed))
        layers.seed = parser.value(seed).toStdString();
    const Result<SimulationParams> layered = layerParams(layers);
    if (!problem && !layered.ok())
        problem = QString::fromStdString(layered.errorText());
    const SimulationParams params = layered.ok() ? *layered : SimulationParams{};
    if (problem)
        return usageError(*problem);
    int stepCount = 0;
    const QCommandLineOption& decisionsGiven = parser.isSet(decisions) ? decisions : steps;
    if (parser.isSet(decisions) && parser.isSet(steps))
        return usageError("--steps is the old name of --decisions: give one of them");
    if (parser.isSet(decisionsGiven)) {
        bool ok = false;
        const QString name = "--" + decisionsGiven.names().front();
        stepCount = parser.value(decisionsGiven).toInt(&ok);
        if (!ok || stepCount < 0 || stepCount > 10'000'000)
            return usageError(name + ": expected a whole number from 0 to 10000000");
        if (parser.isSet(steps))
            std::cerr << "qnav: note: --steps is the old name of --decisions (decisions to make "
                         "now; qnav-cli's --steps is each episode's step limit)\n";
    }
    int speedIndex = -1;
    if (parser.isSet(speed)) {
        const QString wanted = parser.value(speed);
        speedIndex = SimulationController::speedIndexOf(wanted);
        if (speedIndex < 0)
            return usageError("--speed: expected " + SimulationController::speedChoicesText() +
                              ", got \"" + wanted + "\"");
    }
    double liveSeconds = 0.0;
    if (parser.isSet(runSeconds)) {
        bool ok = false;
        liveSeconds = parser.value(runSeconds).toDouble(&ok);
        if (!ok || !(liveSeconds > 0.0) || liveSeconds > 3600.0)
            return usageError("--run-seconds: expected a number of seconds above 0, at most 3600");
    }
    const bool takeScreenshot = parser.isSet(screenshot);
    QSize windowSize(1600, 1000);
    {
        const QStringList parts = parser.value(size).split('x');
        bool okW = false, okH = false;
        if (parts.size() == 2)
            windowSize = QSize(parts[0].toInt(&okW), parts[1].toInt(&okH));
        if (!okW || !okH || windowSize.width() < 400 || windowSize.height() < 300 ||
            windowSize.width() > 8000 || windowSize.height() > 8000)
            return usageError("--size: expected WIDTHxHEIGHT, e.g. 1600x1000");
    }

    QString mazePath = parser.positionalArguments().value(0);
    // A bare name that is no file here is a bundled maze, as in qnav-cli: `qnav spiral`.
    if (const auto bundled = bundledMazeNamed(mazePath.toStdString()))
        mazePath = QString::fromStdString(bundled->string());
    if (mazePath.isEmpty() && parser.isSet(preset))
        if (const Scenario* scenario = findScenario(parser.value(preset).toStdString())) {
            mazePath = bundledMazePath(QString::fromStdString(scenario->mazeFile));
            if (mazePath.isEmpty()) {
                std::cerr << "qnav: error: --preset " << scenario->name
                          << ": cannot find its bundled maze " << scenario->mazeFile << '\n';
                return 2;
            }
        }
    if (mazePath.isEmpty() && !takeScreenshot) {
        // Where the user left off, if that file is still there.
        const QString last = QSettings().value(settings_keys::kLastMaze).toString();
        if (!last.isEmpty() && QFileInfo::exists(last))
            mazePath = last;
    }
    if (mazePath.isEmpty())
        mazePath = bundledMazePath("spiral.json");  // the paper's maze, wherever QNav is
    // A screenshot shows the default layout, not the user's, and must leave the user's settings
    // (recent files, layout, last maze) alone: its settings live in a folder of their own,
    // thrown away when it ends.
    QTemporaryDir screenshotSettings;
    if (takeScreenshot) {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                           screenshotSettings.path());
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, screenshotSettings.path());
    }

    MainWindow window;
    window.files()->setAsksBeforeDiscardingRun(!takeScreenshot);  // a script has nobody to ask
    window.controller()->setParams(params);
    window.parameterEditing()->showParams(params);
    if (!mazePath.isEmpty()) {
        QString error;
        if (!window.files()->openMaze(mazePath, &error, OnFailure::Quiet)) {
            std::cerr << "qnav: error: " << error.toStdString() << '\n';
            return 2;
        }
    }
    window.controller()->resetLearning();
    if (takeScreenshot)
        window.resize(windowSize);
    window.show();
    // Crash safety for an interactive session (not for a scripted screenshot or timing run).
    const bool interactive = !takeScreenshot && stepCount == 0 && liveSeconds == 0.0;
    Autosave autosave({window.controller(), window.files(), window.mazeEditor()});
    if (interactive) {
        offerAutosaveRestore(autosave, &window);
        autosave.start();
    }
    if (speedIndex >= 0)
        window.controller()->setSpeedIndex(speedIndex);
    if (stepCount > 0)
        window.controller()->runSteps(stepCount);
    if (liveSeconds > 0.0) {
        // The real event loop: frames, chart refreshes and repaints as a user sees them.
        const std::size_t stepsBefore = window.controller()->simulation().history().size();
        QElapsedTimer clock;
        clock.start();
        QObject::connect(&window, &MainWindow::liveRunEnded, &window,
                         [&window, stepsBefore, clock] {
                             // What the run did live, for the speed table of docs/speed.md
                             // (scripts/bench.sh).
                             const auto& history = window.controller()->simulation().history();
                             const double seconds = static_cast<double>(clock.elapsed()) / 1000.0;
                             const auto made = static_cast<double>(history.size() - stepsBefore);
                             std::cout << "qnav: " << history.size() - stepsBefore
                                       << " decisions in " << seconds << " s live ("
                                       << static_cast<long long>(made / seconds) << " per second), "
                                       << history.episodes().size() << " episodes" << std::endl;
                         });
        window.runLiveFor(liveSeconds);
        if (takeScreenshot) {
            // Until the time is up, or the window is closed (which ends every event loop).
            QEventLoop live;
            QObject::connect(&window, &MainWindow::liveRunEnded, &live, &QEventLoop::quit);
            live.exec();
        }
    }

    if (takeScreenshot) {
        const QString file = parser.value(screenshot);
        // Let the layout settle (docks, chart views) before grabbing.
        for (int i = 0; i < 5; ++i)
            QApplication::processEvents();
        window.prepareForScreenshot();
        for (int i = 0; i < 5; ++i)
            QApplication::processEvents();
        const QPixmap pixmap = window.grab();
        if (!pixmap.save(file)) {
            std::cerr << "qnav: error: " << file.toStdString() << ": cannot write the screenshot\n";
            return 1;
        }
        std::cout << "qnav: wrote " << file.toStdString() << " (" << pixmap.width() << " x "
                  << pixmap.height() << ")\n";
        return 0;
    }
    const int status = QApplication::exec();
    // A clean exit with nothing unsaved: nothing to restore next time. Else the copy stays, to
    // be offered at the next start.
    if (window.closedWithNothingUnsaved())
        autosave.discard();
    else if (interactive)
        autosave.saveNow();
    return status;
}

}  // namespace qnav
