#pragma once
// A guard every widget test has (tests/CMakeLists.txt links it into each): a modal dialog or
// message box that a test did not expect would otherwise wait for a click until CTest's time
// limit, and say nothing of why. The watchdog fails the running test function within seconds with
// the dialog's title and text, then closes the dialog so the test can finish.

#include <QElapsedTimer>
#include <QPointer>
#include <QString>
#include <QTimer>
#include <QWidget>

namespace qnav::testing {

/// Looks for a modal window every kCheckIntervalMs while the event loop runs (a modal dialog runs
/// its own loop, so it always does); one still open after kGraceMs fails the current Qt test with
/// the dialog's text and is rejected. Owned by the application (a child of qApp).
class ModalDialogWatchdog : public QObject {
  public:
    static constexpr int kCheckIntervalMs = 100;
    /// How long a modal window may stay open: a test that opens one on purpose closes it sooner.
    static constexpr int kGraceMs = 1000;
    /// After this many unexpected dialogs the test is stopped: it would open one after another.
    static constexpr int kMaxDialogs = 10;

    /// Installs one watchdog on the running application (called at its start-up).
    static void install();

    /// The title, kind and text of `window` as the failure message gives them.
    static QString describe(const QWidget* window);

  private:
    explicit ModalDialogWatchdog(QObject* parent);
    void check();
    void fail(QWidget* window);

    QTimer timer_;
    QPointer<QWidget> seen_;  ///< the modal window being timed
    QElapsedTimer seenFor_;
    int dialogsClosed_ = 0;
};

}  // namespace qnav::testing
