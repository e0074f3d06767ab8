#pragma once
// The core's marked texts (core/common/Translatable.h) in the GUI's language: a parameter's name,
// group and meaning, a preset's or a scenario's title and text, a maze problem. The core returns
// them in English (the CLI prints them so); the GUI looks each up in the loaded catalogue.

#include <QCoreApplication>
#include <QString>

#include <string>

namespace qnav {

/// `text` translated in `context` ("Parameters", "Presets", "Scenarios" or "MazeProblems", the
/// contexts the core marks), or `text` itself when the catalogue has none (English, or a text the
/// core composes at run time).
inline QString coreText(const char* context, const std::string& text) {
    return QCoreApplication::translate(context, text.c_str());
}

/// A parameter's unit as the GUI writes it: "mm", "\u00B0", "\u00B0/s", "Hz", "Schritte" (the CLI
/// and the files say "deg" and "steps").
inline QString unitText(const std::string& unit) {
    if (unit == "steps")
        return QCoreApplication::translate("Parameters", "steps");
    return QString::fromStdString(unit).replace(QStringLiteral("deg"), QStringLiteral("\u00B0"));
}

}  // namespace qnav
