#pragma once
// Helpers shared by the widget tests: the bundled mazes (tests/support/TestMazes.h), reading
// back the files a test wrote, finding a window's action by its text, and the process's
// resident memory.
#include "tests/support/Files.h"
#include "tests/support/TestMazes.h"

#include <QAction>
#include <QFile>
#include <QWidget>
#include <QtTest>

namespace qnav::testing {

/// The bytes of the file at `path` as Qt holds them, or none when it cannot be read (the
/// std::string form, for any test, is tests/support/Files.h's readFile).
inline QByteArray fileBytes(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

/// The same as text.
inline std::string readText(const QString& path) {
    return readFile(std::filesystem::path(QFile::encodeName(path).toStdString()));
}

/// The action of `window` whose text, without its & accelerator, is `text`; null if none.
inline QAction* actionNamed(QWidget* window, const QString& text) {
    for (QAction* action : window->findChildren<QAction*>())
        if (action->text().remove('&') == text)
            return action;
    return nullptr;
}

/// A line of /proc/self/status, in MB ("VmRSS": resident now; "VmHWM": the most so far); -1
/// when it cannot be read.
inline double statusMb(const char* key) {
    QFile status("/proc/self/status");
    if (!status.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray& line : status.readAll().split('\n'))
        if (line.startsWith(key))
            return line.mid(line.indexOf(':') + 1).trimmed().split(' ').front().toDouble() / 1024;
    return -1;
}

}  // namespace qnav::testing
