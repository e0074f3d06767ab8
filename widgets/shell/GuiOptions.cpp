#include "widgets/shell/GuiOptions.h"

#include "core/config/BundledMazes.h"
#include "core/config/ParamSources.h"
#include "core/config/Scenarios.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/Translations.h"

#include <QCommandLineParser>

#include <iostream>
#include <string_view>

namespace qnav {

namespace {

GuiExit usageError(const QString& message) {
    std::cerr << "qnav: error: " << message.toStdString() << "\n(see qnav --help)\n";
    return {2};
}

/// The options as `qnav --help` lists them.
struct OptionList {
    QCommandLineOption decisions{"decisions", "Make N decisions at start (no animation).", "N"};
    // qnav-cli's --steps is each episode's step limit; the window's old --steps made decisions.
    QCommandLineOption steps{"steps",
                             "The old name of --decisions (qnav-cli --steps is the step "
                             "limit of each episode; here use --set max_steps=N).",
                             "N"};
    QCommandLineOption episodes{"episodes", "Episodes of the run, the Q-table kept between them.",
                                "N"};
    QCommandLineOption config{
        "config", "JSON file of parameters (and \"preset\", \"rewards\"), as qnav-cli reads it.",
        "FILE"};
    QCommandLineOption screenshot{
        "screenshot", "Save the whole window to FILE (PNG) after --decisions, then exit.", "FILE"};
    QCommandLineOption set{"set", "Set a parameter, key=value (repeatable; see qnav-cli params).",
                           "key=value"};
    QCommandLineOption preset{
        "preset",
        "Start from a named parameter set or classroom scenario (see qnav-cli presets, qnav-cli "
        "scenarios); a scenario also opens its maze unless MAZE is given.",
        "NAME"};
    QCommandLineOption seed{"seed", "Seed of the run.", "N"};
    QCommandLineOption speed{"speed",
                             "Speed: a multiple of real AmigoBot time, " +
                                 SimulationController::speedChoicesText() +
                                 " (as fast as possible).",
                             "SPEED"};
    QCommandLineOption runSeconds{
        "run-seconds",
        "After --decisions, press Run and let the window run live for S seconds (then, with "
        "--screenshot, pause and save it).",
        "S"};
    QCommandLineOption lang{
        "lang",
        "Language of the window, e.g. de or en (default: the system locale, from LANG). Numbers "
        "in the window follow it; the files QNav writes never do.",
        "LANG"};
    QCommandLineOption size{"size",
                            "Window size for --screenshot, WIDTHxHEIGHT (default 1600x1000).",
                            "WxH", "1600x1000"};

    void addTo(QCommandLineParser& parser) const {
        for (const auto* o : {&decisions, &steps, &screenshot, &set, &preset, &config, &episodes,
                              &seed, &size, &speed, &runSeconds, &lang})
            parser.addOption(*o);
    }
};

/// Each source over the last, as qnav-cli layers them (core's layerParams); the first problem
/// names its option or file.
std::variant<SimulationParams, GuiExit> layeredParams(const QCommandLineParser& parser,
                                                      const OptionList& o) {
    ParamLayers layers;
    layers.preset = parser.value(o.preset).toStdString();
    layers.configFile = parser.value(o.config).toStdString();
    for (const QString& assignment : parser.values(o.set))
        layers.settings.push_back(assignment.toStdString());
    if (parser.isSet(o.episodes)) {
        bool ok = false;
        layers.episodes = parser.value(o.episodes).toInt(&ok);
        if (!ok)
            return usageError("--episodes: expected a whole number, got \"" +
                              parser.value(o.episodes) + "\"");
    }
    if (parser.isSet(o.seed))
        layers.seed = parser.value(o.seed).toStdString();
    const Result<SimulationParams> layered = layerParams(layers);
    if (!layered.ok())
        return usageError(QString::fromStdString(layered.errorText()));
    return *layered;
}

/// --decisions, or its old name --steps (with a note that says so).
std::optional<GuiExit> readDecisions(const QCommandLineParser& parser, const OptionList& o,
                                     GuiOptions& options) {
    if (parser.isSet(o.decisions) && parser.isSet(o.steps))
        return usageError("--steps is the old name of --decisions: give one of them");
    const QCommandLineOption& given = parser.isSet(o.decisions) ? o.decisions : o.steps;
    if (!parser.isSet(given))
        return std::nullopt;
    bool ok = false;
    options.decisionsAtStart = parser.value(given).toInt(&ok);
    if (!ok || options.decisionsAtStart < 0 || options.decisionsAtStart > 10'000'000)
        return usageError("--" + given.names().front() +
                          ": expected a whole number from 0 to 10000000");
    if (parser.isSet(o.steps))
        options.notes << "--steps is the old name of --decisions (decisions to make now; "
                         "qnav-cli's --steps is each episode's step limit)";
    return std::nullopt;
}

/// --speed, --run-seconds and --size.
std::optional<GuiExit> readPacing(const QCommandLineParser& parser, const OptionList& o,
                                  GuiOptions& options) {
    if (parser.isSet(o.speed)) {
        const QString wanted = parser.value(o.speed);
        options.speedIndex = SimulationController::speedIndexOf(wanted);
        if (options.speedIndex < 0)
            return usageError("--speed: expected " + SimulationController::speedChoicesText() +
                              ", got \"" + wanted + "\"");
    }
    if (parser.isSet(o.runSeconds)) {
        bool ok = false;
        options.liveSeconds = parser.value(o.runSeconds).toDouble(&ok);
        if (!ok || !(options.liveSeconds > 0.0) || options.liveSeconds > 3600.0)
            return usageError("--run-seconds: expected a number of seconds above 0, at most 3600");
    }
    const QStringList parts = parser.value(o.size).split('x');
    bool okWidth = false, okHeight = false;
    if (parts.size() == 2)
        options.screenshotSize = QSize(parts[0].toInt(&okWidth), parts[1].toInt(&okHeight));
    const QSize& s = options.screenshotSize;
    if (!okWidth || !okHeight || s.width() < 400 || s.height() < 300 || s.width() > 8000 ||
        s.height() > 8000)
        return usageError("--size: expected WIDTHxHEIGHT, e.g. 1600x1000");
    return std::nullopt;
}

/// The maze the command line names: MAZE (a bundled maze by bare name, as in qnav-cli), else a
/// --preset scenario's.
std::optional<GuiExit> readMaze(const QCommandLineParser& parser, const OptionList& o,
                                GuiOptions& options) {
    options.mazePath = parser.positionalArguments().value(0);
    if (const auto bundled = bundledMazeNamed(options.mazePath.toStdString()))
        options.mazePath = QString::fromStdString(bundled->string());
    if (!options.mazePath.isEmpty() || !parser.isSet(o.preset))
        return std::nullopt;
    if (const Scenario* scenario = findScenario(parser.value(o.preset).toStdString())) {
        options.mazePath =
            QString::fromStdString(findBundledMaze(scenario->mazeFile).value_or("").string());
        if (options.mazePath.isEmpty()) {
            std::cerr << "qnav: error: --preset " << scenario->name
                      << ": cannot find its bundled maze " << scenario->mazeFile << '\n';
            return GuiExit{2};
        }
    }
    return std::nullopt;
}

}  // namespace

bool screenshotRequested(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::string_view(argv[i]).starts_with("--screenshot"))
            return true;
    return false;
}

std::variant<GuiOptions, GuiExit> readGuiOptions(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "QNav: watch an AmigoBot learn by Q-learning to drive out of a spiral maze "
        "(\"A Reinforcement Learning Based Robotic Navigation System\").");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("maze", "Maze file to open (default: the paper's spiral).",
                                 "[MAZE]");
    const OptionList o;
    o.addTo(parser);
    if (!parser.parse(arguments))
        return usageError(parser.errorText());
    if (parser.isSet("help")) {
        std::cout << parser.helpText().toStdString();
        return GuiExit{0};
    }
    if (parser.isSet("version")) {
        std::cout << "qnav " << QNAV_VERSION << "\n";
        return GuiExit{0};
    }
    GuiOptions options;
    // The language first: the messages after it may be in it.
    if (parser.isSet(o.lang)) {
        options.language = localeNamed(parser.value(o.lang));
        if (!options.language)
            return usageError("--lang: \"" + parser.value(o.lang) + "\" names no language (try " +
                              (QStringList{"en"} + translatedLanguages()).join(", ") + ")");
    }
    auto params = layeredParams(parser, o);
    if (auto* exit = std::get_if<GuiExit>(&params))
        return *exit;
    options.params = std::get<SimulationParams>(params);
    for (const auto read : {readDecisions, readPacing, readMaze})
        if (auto exit = read(parser, o, options))
            return *exit;
    options.screenshotFile = parser.value(o.screenshot);
    if (parser.isSet(o.screenshot) && options.screenshotFile.isEmpty())
        return usageError("--screenshot: expected the name of the PNG file to write");
    return options;
}

}  // namespace qnav
