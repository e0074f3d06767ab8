#include "tests/widgets/support/ModalDialogWatchdog.h"

#include <QApplication>
#include <QDialog>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QProgressDialog>
#include <QtTest>

#include <cstdio>
#include <cstdlib>

namespace qnav::testing {

namespace {

/// The modal window on top, if any: Qt's modal stack first, then any visible modal top level
/// (a window-modal box over a hidden parent is not always on the stack).
QWidget* openModalWindow() {
    if (QWidget* modal = QApplication::activeModalWidget())
        return modal;
    for (QWidget* window : QApplication::topLevelWidgets())
        if (window->isVisible() && window->isModal())
            return window;
    return nullptr;
}

}  // namespace

void ModalDialogWatchdog::install() {
    // One per application. (Not findChild: this class has no Q_OBJECT, so qobject_cast would
    // take any child of the application for a watchdog.)
    static QPointer<ModalDialogWatchdog> installed;
    if (QCoreApplication::instance() == nullptr || installed)
        return;
    installed = new ModalDialogWatchdog(QCoreApplication::instance());
}

ModalDialogWatchdog::ModalDialogWatchdog(QObject* parent) : QObject(parent) {
    timer_.setInterval(kCheckIntervalMs);
    QObject::connect(&timer_, &QTimer::timeout, this, [this] { check(); });
    timer_.start();
}

void ModalDialogWatchdog::check() {
    if (qobject_cast<QApplication*>(QCoreApplication::instance()) == nullptr)
        return;  // a QCoreApplication or QGuiApplication test has no widgets
    QWidget* modal = openModalWindow();
    // A progress dialog closes by itself when its work is done (opening a long experiment).
    if (modal == nullptr || qobject_cast<QProgressDialog*>(modal) != nullptr) {
        seen_ = nullptr;
        return;
    }
    if (modal != seen_) {
        seen_ = modal;
        seenFor_.start();
        return;
    }
    if (seenFor_.elapsed() >= kGraceMs)
        fail(modal);
}

QString ModalDialogWatchdog::describe(const QWidget* window) {
    QString text;
    if (const auto* box = qobject_cast<const QMessageBox*>(window)) {
        text = box->text();
        if (!box->informativeText().isEmpty())
            text += "\n" + box->informativeText();
    } else if (const auto* files = qobject_cast<const QFileDialog*>(window)) {
        text = "a file dialog in " + files->directory().path();
    } else if (const auto* input = qobject_cast<const QInputDialog*>(window)) {
        text = input->labelText();
    } else {
        QStringList labels;
        for (const QLabel* label : window->findChildren<QLabel*>())
            if (!label->text().isEmpty())
                labels << label->text();
        text = labels.join("\n");
    }
    return QString("%1 \"%2\": %3")
        .arg(QString::fromLatin1(window->metaObject()->className()), window->windowTitle(), text);
}

void ModalDialogWatchdog::fail(QWidget* window) {
    const QString message = "unexpected modal dialog, closed by the watchdog after " +
                            QString::number(kGraceMs) + " ms: " + describe(window);
    seen_ = nullptr;
    if (QTest::currentTestFunction() != nullptr) {
        QTest::qFail(qPrintable(message), __FILE__, __LINE__);
    } else {
        std::fprintf(stderr, "FAIL!  : %s\n", qPrintable(message));
        std::fflush(stderr);
        std::_Exit(EXIT_FAILURE);  // outside a test function there is no test to fail
    }
    if (++dialogsClosed_ >= kMaxDialogs) {
        std::fprintf(stderr, "FAIL!  : %d unexpected modal dialogs: the test is stopped\n",
                     dialogsClosed_);
        std::fflush(stderr);
        std::_Exit(EXIT_FAILURE);
    }
    if (auto* dialog = qobject_cast<QDialog*>(window))
        dialog->reject();  // its exec() returns, so the test function goes on and ends
    else
        window->close();
}

}  // namespace qnav::testing

// Every widget test installs the watchdog when its application starts, before any test function.
static void installModalDialogWatchdog() {
    qnav::testing::ModalDialogWatchdog::install();
}
Q_COREAPP_STARTUP_FUNCTION(installModalDialogWatchdog)
