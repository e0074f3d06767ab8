// The qnav window started as a user starts it, in a real X server (Xvfb) and driven with xdotool:
// a run autosaved, the process killed, the restore question at the next start, the restored
// run's quit question, the autosave gone after a clean exit, and the last maze opened again.
// Nothing of the window is faked: the same binary, its event loop, its dialogs and its files.
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

namespace {

/// An X server of the test's own. Xvfb chooses a free display itself (-displayfd) and says its
/// number on the pipe, so parallel tests and a user's own X servers never collide.
class XServer {
  public:
    XServer() {
        // Log to nothing: Xvfb writes its font and keyboard warnings on stderr.
        server_.setStandardErrorFile(QProcess::nullDevice());
        // -noreset: by default the server resets when its last client leaves (a killed qnav, the
        // end of an xdotool call), and a client that connects during the reset is refused.
        server_.start(QStringLiteral("Xvfb"), {"-displayfd", "1", "-screen", "0", "1280x1024x24",
                                               "-nolisten", "tcp", "-noreset"});
        if (!server_.waitForStarted(10'000)) {
            problem_ = "Xvfb did not start: " + server_.errorString();
            return;
        }
        QByteArray said;
        while (!said.contains('\n') && server_.waitForReadyRead(10'000))
            said += server_.readAllStandardOutput();
        bool isNumber = false;
        const int number = said.trimmed().toInt(&isNumber);
        if (!isNumber) {
            problem_ = "Xvfb gave no display number (it said \"" + QString::fromUtf8(said) + "\")";
            return;
        }
        display_ = QStringLiteral(":%1").arg(number);
    }
    ~XServer() {
        server_.terminate();
        if (!server_.waitForFinished(5000)) {
            server_.kill();
            server_.waitForFinished(5000);
        }
    }
    XServer(const XServer&) = delete;
    XServer& operator=(const XServer&) = delete;

    QString display() const { return display_; }
    /// Why there is no server, or empty.
    QString problem() const { return problem_; }

  private:
    QProcess server_;
    QString display_;
    QString problem_;
};

/// A user's home of the test's own: settings, data and the autosave never touch the real one.
class UserHome {
  public:
    QString path(const QString& relative) const { return dir_.filePath(relative); }
    /// Where qnav autosaves: <AppDataLocation>/autosave, AppDataLocation being
    /// $XDG_DATA_HOME/<organization>/<application> (both "QNav").
    QString autosaveFolder() const { return path("data/QNav/QNav/autosave"); }

    /// The environment of a qnav (or xdotool) on `display`: X, no desktop's theme (so that the
    /// dialogs' buttons are Qt's own, the same everywhere), this home.
    QProcessEnvironment environment(const QString& display) const {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* name : {"WAYLAND_DISPLAY", "XAUTHORITY", "XDG_CURRENT_DESKTOP",
                                 "DESKTOP_SESSION", "QT_QPA_PLATFORMTHEME", "QT_STYLE_OVERRIDE",
                                 "DBUS_SESSION_BUS_ADDRESS", "SESSION_MANAGER"})
            env.remove(QString::fromLatin1(name));
        env.insert("QT_QPA_PLATFORM", "xcb");
        env.insert("DISPLAY", display);
        env.insert("HOME", path("home"));
        env.insert("XDG_CONFIG_HOME", path("config"));
        env.insert("XDG_DATA_HOME", path("data"));
        env.insert("XDG_CACHE_HOME", path("cache"));
        env.insert("XDG_STATE_HOME", path("state"));
        env.insert("LANG", "C.UTF-8");  // English dialogs
        env.remove("LANGUAGE");
        env.remove("LC_ALL");
        return env;
    }

  private:
    QTemporaryDir dir_;
};

/// A qnav process that is always gone at the end of the scope, however the test ends.
class Qnav {
  public:
    Qnav(const QProcessEnvironment& env, const QStringList& arguments) {
        process_.setProcessEnvironment(env);
        process_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        process_.setStandardOutputFile(QProcess::nullDevice());
        process_.start(QStringLiteral(QNAV_GUI_PATH), arguments);
        process_.waitForStarted(10'000);
    }
    ~Qnav() {
        if (process_.state() != QProcess::NotRunning) {
            process_.kill();
            process_.waitForFinished(10'000);
        }
    }
    Qnav(const Qnav&) = delete;
    Qnav& operator=(const Qnav&) = delete;

    QProcess& process() { return process_; }
    qint64 pid() const { return process_.processId(); }
    bool running() const { return process_.state() == QProcess::Running; }

  private:
    QProcess process_;
};

/// Runs xdotool on the test's display; true when it succeeded, with its output in `output`.
bool xdotool(const QProcessEnvironment& env, const QStringList& arguments,
             QString* output = nullptr) {
    QProcess tool;
    tool.setProcessEnvironment(env);
    tool.start(QStringLiteral("xdotool"), arguments);
    if (!tool.waitForFinished(10'000) || tool.exitStatus() != QProcess::NormalExit ||
        tool.exitCode() != 0)
        return false;
    if (output)
        *output = QString::fromUtf8(tool.readAllStandardOutput()).trimmed();
    return true;
}

/// What xdotool printed, or empty when it failed.
QString xdotoolSays(const QProcessEnvironment& env, const QStringList& arguments) {
    QString output;
    return xdotool(env, arguments, &output) ? output : QString();
}

/// The first mapped window whose title matches `pattern` (a regular expression), or empty.
QString visibleWindow(const QProcessEnvironment& env, const QString& pattern) {
    return xdotoolSays(env, {"search", "--onlyvisible", "--name", pattern}).section('\n', 0, 0);
}

/// Polls for such a window for up to `timeoutMs`; empty if none came.
QString waitForWindow(const QProcessEnvironment& env, const QString& pattern,
                      int timeoutMs = 30'000) {
    QString window;
    // An empty window says the wait ran out; the result of the wait says nothing more.
    (void)QTest::qWaitFor([&] { return !(window = visibleWindow(env, pattern)).isEmpty(); },
                          timeoutMs);
    return window;
}

/// Gives `window` the keyboard and types `keys` (xdotool key names) into it. Without a window
/// manager, windowfocus sets the X input focus itself; --sync waits until the server has it.
bool typeInto(const QProcessEnvironment& env, const QString& window, const QStringList& keys) {
    if (!xdotool(env, {"windowfocus", "--sync", window}))
        return false;
    QTest::qWait(200);  // Qt has taken the focus in before the first key
    return xdotool(env, QStringList{"key", "--delay", "150"} + keys);
}

/// The session folders (session-PID) in the autosave folder.
QStringList sessionsIn(const QString& autosaveFolder) {
    return QDir(autosaveFolder).entryList({"session-*"}, QDir::Dirs | QDir::NoDotAndDotDot);
}

/// The steps of the run an autosaved session holds ("run": {"steps": N} of its experiment.json),
/// or -1 when it holds none.
qint64 stepsSavedIn(const QString& sessionFolder) {
    QFile file(QDir(sessionFolder).filePath("experiment.json"));
    if (!file.open(QIODevice::ReadOnly))
        return -1;
    const QJsonObject run =
        QJsonDocument::fromJson(file.readAll()).object().value("run").toObject();
    return run.contains("steps") ? run.value("steps").toInteger() : -1;
}

QString sessionOf(const UserHome& home, qint64 pid) {
    return QDir(home.autosaveFolder()).filePath(QStringLiteral("session-%1").arg(pid));
}

/// Waits for qnav to end by itself; true when it exited with status 0.
bool exitsCleanly(Qnav& qnav, int timeoutMs = 20'000) {
    return qnav.process().waitForFinished(timeoutMs) &&
           qnav.process().exitStatus() == QProcess::NormalExit && qnav.process().exitCode() == 0;
}

// The titles the window and its dialogs have (MainWindow: "QNav — <maze name>"; the field test's
// maze is "Field test (paper Fig. 7)"), as xdotool's regular expressions.
const QString kFieldTestWindow = QStringLiteral("^QNav .* Field test \\(paper Fig\\. 7\\)$");
const QString kAnyQnavWindow = QStringLiteral("^QNav ");
const QString kRestoreQuestion = QStringLiteral("^Restore the last session\\?$");
const QString kUnsavedRunQuestion = QStringLiteral("^Unsaved run$");

}  // namespace

class GuiInteractiveStartTest : public QObject {
    Q_OBJECT
  private slots:
    void aKilledSessionIsRestoredThenGoneAfterACleanQuitAndTheLastMazeOpensAgain() {
        if (QStandardPaths::findExecutable("Xvfb").isEmpty() ||
            QStandardPaths::findExecutable("xdotool").isEmpty())
            QSKIP("needs Xvfb and xdotool (scripts/deps.sh installs them)");
        const XServer x;
        if (!x.problem().isEmpty())
            QSKIP(qPrintable(x.problem()));
        const UserHome home;
        const QProcessEnvironment env = home.environment(x.display());
        if (!xdotool(env, {"getdisplaygeometry"}))
            QSKIP(qPrintable("xdotool cannot reach the X server " + x.display()));
        QVERIFY(QDir().mkpath(home.path("home")) && QDir().mkpath(home.path("mazes")));
        const QString maze = home.path("mazes/field-test.json");
        QVERIFY(QFile::copy(QStringLiteral(QNAV_MAZE_DIR "/field-test.json"), maze));
        constexpr int kSteps = 3;

        // 1. The maze named on the command line; N three times makes three decisions, which the
        // autosave (every 5 s while something changed) writes into this process's folder.
        qint64 crashedPid = 0;
        {
            Qnav first(env, {maze});
            QVERIFY2(first.running(), "step 1: qnav did not start");
            crashedPid = first.pid();
            const QString window = waitForWindow(env, kFieldTestWindow);
            QVERIFY2(!window.isEmpty(), "step 1: no window titled with the field test's maze");
            QVERIFY2(typeInto(env, window, QStringList(kSteps, "n")),
                     "step 1: the keys did not reach the window");
            const QString session = sessionOf(home, crashedPid);
            QVERIFY2(QTest::qWaitFor([&] { return stepsSavedIn(session) == kSteps; }, 30'000),
                     qPrintable(QString("step 1: %1 holds a run of %2 steps, not %3")
                                    .arg(session)
                                    .arg(stepsSavedIn(session))
                                    .arg(kSteps)));

            // 2. A crash: SIGKILL, nothing runs on the way out. The autosave stays.
            first.process().kill();
            QVERIFY2(first.process().waitForFinished(10'000), "step 2: qnav outlived SIGKILL");
            QCOMPARE(first.process().exitStatus(), QProcess::CrashExit);
            QVERIFY2(stepsSavedIn(session) == kSteps,
                     "step 2: the killed process's autosave is not there as it was");
        }

        // 3. No maze named: the last one opens, and the killed session is offered. Return is
        // Restore (the default button); the restored run is saved at once as the new process's
        // session, and the killed one's folder goes.
        {
            Qnav second(env, {});
            QVERIFY2(second.running(), "step 3: qnav did not start");
            const QString question = waitForWindow(env, kRestoreQuestion);
            QVERIFY2(!question.isEmpty(), "step 3: no \"Restore the last session?\" question");
            QVERIFY2(typeInto(env, question, {"Return"}),
                     "step 3: Return did not reach the question");
            const QString restored = sessionOf(home, second.pid());
            QVERIFY2(QTest::qWaitFor(
                         [&] {
                             return stepsSavedIn(restored) == kSteps &&
                                    !QFileInfo::exists(sessionOf(home, crashedPid));
                         },
                         20'000),
                     qPrintable(QString("step 3: after Restore, the sessions are %1 (the new one "
                                        "with %2 steps, %3 wanted)")
                                    .arg(sessionsIn(home.autosaveFolder()).join(", "))
                                    .arg(stepsSavedIn(restored))
                                    .arg(kSteps)));
            const QString window = waitForWindow(env, kFieldTestWindow, 10'000);
            QVERIFY2(!window.isEmpty(), "step 3: the restored window is not the field test's");
            // The autosave was the only copy of the run: quitting asks, and Discard quits.
            QVERIFY2(typeInto(env, window, {"ctrl+q"}), "step 3: Ctrl+Q did not reach the window");
            const QString unsaved = waitForWindow(env, kUnsavedRunQuestion, 10'000);
            QVERIFY2(!unsaved.isEmpty(), "step 3: Ctrl+Q on the restored run asked nothing");
            // The buttons are Save (the default, focused), Discard, Cancel in Qt's own order:
            // Tab moves to Discard, Space presses it.
            QVERIFY2(typeInto(env, unsaved, {"Tab", "space"}),
                     "step 3: the keys did not reach the question");
            QVERIFY2(exitsCleanly(second), "step 3: Discard did not end qnav with status 0");
        }

        // 4. A clean exit with nothing unsaved (the run discarded) leaves no session behind.
        QVERIFY2(sessionsIn(home.autosaveFolder()).isEmpty(),
                 qPrintable("step 4: sessions left after a clean quit: " +
                            sessionsIn(home.autosaveFolder()).join(", ")));

        // 5. The next start offers nothing and opens the last maze again, not the spiral; with
        // nothing unsaved Ctrl+Q quits at once.
        {
            Qnav third(env, {});
            QVERIFY2(third.running(), "step 5: qnav did not start");
            const QString window = waitForWindow(env, kAnyQnavWindow);
            QVERIFY2(!window.isEmpty(), "step 5: no qnav window");
            QVERIFY2(QTest::qWaitFor(
                         [&] { return !visibleWindow(env, kFieldTestWindow).isEmpty(); }, 5000),
                     qPrintable("step 5: the window is not the last maze's but \"" +
                                xdotoolSays(env, {"getwindowname", window}) + "\""));
            // The question would come right after the window shows; a few seconds is plenty.
            QVERIFY2(!QTest::qWaitFor(
                         [&] { return !visibleWindow(env, kRestoreQuestion).isEmpty(); }, 3000),
                     "step 5: the restore question came again after a clean quit");
            QVERIFY2(typeInto(env, window, {"ctrl+q"}), "step 5: Ctrl+Q did not reach the window");
            QVERIFY2(exitsCleanly(third),
                     qPrintable("step 5: Ctrl+Q did not end qnav with status 0" +
                                (visibleWindow(env, kUnsavedRunQuestion).isEmpty()
                                     ? QString()
                                     : QString(" (it asked \"Unsaved run\")"))));
            QVERIFY2(sessionsIn(home.autosaveFolder()).isEmpty(),
                     "step 5: the clean quit left a session");
        }
    }
};

QTEST_MAIN(GuiInteractiveStartTest)
#include "GuiInteractiveStartTest.moc"
