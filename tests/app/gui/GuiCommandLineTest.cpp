// The qnav command line, run as a user runs it: a screenshot after N decisions, presets and
// scenarios, and bad input refused with exit status 2 and nothing written.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Result {
    int exitCode = -1;
    QString errors;
    QString output;
};

Result runQnav(const QStringList& arguments) {
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    // Its settings go to a scratch directory, not the user's (a screenshot run clears them).
    static QTemporaryDir settingsHome;
    env.insert("XDG_CONFIG_HOME", settingsHome.path());
    process.setProcessEnvironment(env);
    process.start(QStringLiteral(QNAV_GUI_PATH), arguments);
    if (!process.waitForFinished(120'000))
        return {};
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            QString::fromUtf8(process.readAllStandardError()),
            QString::fromUtf8(process.readAllStandardOutput())};
}

/// The CPU time process `pid` has used, in clock ticks (utime + stime of /proc/PID/stat), or -1.
qint64 cpuTicksOf(qint64 pid) {
    QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!stat.open(QIODevice::ReadOnly))
        return -1;
    const QByteArray text = stat.readAll();
    // "PID (name) STATE ..." with utime and stime the 14th and 15th fields.
    const QList<QByteArray> fields = text.mid(text.lastIndexOf(')') + 2).split(' ');
    return fields.size() > 12 ? fields[11].toLongLong() + fields[12].toLongLong() : -1;
}

}  // namespace

class GuiCommandLineTest : public QObject {
    Q_OBJECT
  private slots:
    void screenshotAfterStepsIsTheWholeWindow() {
        QTemporaryDir dir;
        const QString shot = dir.filePath("shot.png");
        const Result r = runQnav({QStringLiteral(QNAV_MAZE_DIR "/spiral.json"), "--decisions",
                                  "200", "--screenshot", shot});
        QCOMPARE(r.exitCode, 0);
        const QImage image(shot);
        QVERIFY(!image.isNull());
        QVERIFY2(image.width() >= 1400 && image.height() >= 900,
                 qPrintable(QString("%1 x %2").arg(image.width()).arg(image.height())));
    }

    void aScreenshotLeavesTheUsersSettingsAlone() {
        // A teacher who makes a slide picture keeps recent files, layout and last maze.
        QTemporaryDir home;
        QDir().mkpath(home.filePath("config/QNav"));
        const QString conf = home.filePath("config/QNav/QNav.conf");
        {
            QFile file(conf);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(
                "[General]\nlastMaze=/home/teacher/lesson.json\nrecentMazes=/home/teacher/"
                "lesson.json\n");
        }
        const auto contents = [&conf] {
            QFile file(conf);
            return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
        };
        const QByteArray before = contents();
        QProcess process;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("XDG_CONFIG_HOME", home.filePath("config"));
        env.insert("XDG_DATA_HOME", home.filePath("data"));
        process.setProcessEnvironment(env);
        process.start(QStringLiteral(QNAV_GUI_PATH),
                      {"spiral", "--decisions", "20", "--screenshot", home.filePath("shot.png")});
        QVERIFY(process.waitForFinished(120'000));
        QCOMPARE(process.exitCode(), 0);
        QVERIFY(!QImage(home.filePath("shot.png")).isNull());
        QCOMPARE(contents(), before);
    }

    void aGermanWindowIsWhatLangDeShows() {
        QTemporaryDir dir;
        const QString shot = dir.filePath("de.png");
        const Result r = runQnav({"--lang", "de", "--steps", "20", "--screenshot", shot});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(QFileInfo::exists(shot));
        // A language with no catalogue: English, and said so.
        const Result french = runQnav({"--lang", "fr", "--screenshot", dir.filePath("fr.png")});
        QCOMPARE(french.exitCode, 0);
        QVERIFY2(french.errors.contains("no French translation"), qPrintable(french.errors));
    }

    void theParametersAreLayeredAsQnavCliLayersThem() {
        // --config and --episodes as in qnav-cli, by the same code: a config file's problem is
        // placed in the file, a good one runs.
        QTemporaryDir dir;
        const QString good = dir.filePath("good.json"), bad = dir.filePath("bad.json");
        QFile goodFile(good), badFile(bad);
        QVERIFY(goodFile.open(QIODevice::WriteOnly) && badFile.open(QIODevice::WriteOnly));
        goodFile.write(R"({"preset": "paper", "eta": 0.3, "max_steps": 40})");
        badFile.write(R"({"eta": 0.3, "beta": 7})");
        goodFile.close();
        badFile.close();
        const QString shot = dir.filePath("config.png");
        const Result r = runQnav({"--config", good, "--episodes", "3", "--set", "beta=0.4",
                                  "--decisions", "30", "--screenshot", shot});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(QFileInfo::exists(shot));
        const Result refused = runQnav({"--config", bad, "--screenshot", dir.filePath("no.png")});
        QCOMPARE(refused.exitCode, 2);
        QVERIFY2(refused.errors.contains(bad + ": /beta"), qPrintable(refused.errors));
        QVERIFY(!QFileInfo::exists(dir.filePath("no.png")));
        // The window's old --steps still makes decisions, and says it is the old name.
        const Result old = runQnav({"--steps", "20", "--screenshot", dir.filePath("old.png")});
        QCOMPARE(old.exitCode, 0);
        QVERIFY2(old.errors.contains("--steps is the old name of --decisions"),
                 qPrintable(old.errors));
    }

    void aScenarioNameOpensItsMaze() {
        QTemporaryDir dir;
        const QString shot = dir.filePath("scenario.png");
        const Result r =
            runQnav({"--preset", "field-test-cones", "--decisions", "20", "--screenshot", shot});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(QFileInfo::exists(shot));
    }

    void aLiveRunAtTheFastestSpeedRecordsThousandsOfSteps() {
        QTemporaryDir dir;
        const QString shot = dir.filePath("live.png");
        const Result r = runQnav({"--speed", "max", "--set", "episodes=1000", "--run-seconds", "2",
                                  "--screenshot", shot});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(QFileInfo::exists(shot));
        // "qnav: N decisions in T s live (...)": thousands, read from what the run says it made.
        const QRegularExpressionMatch said =
            QRegularExpression("qnav: (\\d+) decisions in").match(r.output);
        QVERIFY2(said.hasMatch(), qPrintable(r.output));
        QVERIFY2(said.captured(1).toLongLong() >= 1000, qPrintable(said.captured(0)));
    }

    void runSecondsWithoutAScreenshotPausesAndLeavesTheWindowOpen() {
        QProcess process;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        QTemporaryDir home;
        env.insert("XDG_CONFIG_HOME", home.filePath("config"));
        env.insert("XDG_DATA_HOME", home.filePath("data"));
        process.setProcessEnvironment(env);
        process.start(QStringLiteral(QNAV_GUI_PATH),
                      {QStringLiteral(QNAV_MAZE_DIR "/spiral.json"), "--speed", "max", "--set",
                       "episodes=1000", "--run-seconds", "1"});
        QVERIFY(process.waitForStarted(10'000));
        // The live run's report comes when the time is up and the run pauses.
        QByteArray said;
        QElapsedTimer clock;
        clock.start();
        while (!said.contains("decisions in") && clock.elapsed() < 60'000 &&
               process.state() == QProcess::Running)
            if (process.waitForReadyRead(1000))
                said += process.readAllStandardOutput();
        QVERIFY2(said.contains("decisions in"), said.constData());
        // ... and the window stays open, paused: a run at full speed would keep a core busy.
        const qint64 busyBefore = cpuTicksOf(process.processId());
        QVERIFY(!process.waitForFinished(2000));
        QCOMPARE(process.state(), QProcess::Running);
        const qint64 busy = cpuTicksOf(process.processId()) - busyBefore;
        QVERIFY2(busyBefore >= 0 && busy < 60,  // of 200 ticks in 2 s
                 qPrintable(QString("%1 ticks of CPU in 2 s after the pause").arg(busy)));
        process.kill();
        QVERIFY(process.waitForFinished(10'000));
    }

    void aScreenshotIntoAReadOnlyFileLeavesItWhole();
    void badInputExitsTwoAndWritesNothing_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown preset")
            << QStringList{"--preset", "nope"} << "unknown preset or scenario \"nope\"";
        QTest::newRow("bad setting") << QStringList{"--set", "eta=7"} << "--set: eta";
        QTest::newRow("missing maze")
            << QStringList{"/nonexistent/maze.json"} << "/nonexistent/maze.json";
        QTest::newRow("bad steps") << QStringList{"--steps", "many"} << "--steps";
        QTest::newRow("bad decisions") << QStringList{"--decisions", "many"} << "--decisions";
        QTest::newRow("bad episodes") << QStringList{"--episodes", "0"} << "--episodes: episodes";
        QTest::newRow("missing config")
            << QStringList{"--config", "/nonexistent/params.json"} << "/nonexistent/params.json";
        QTest::newRow("bad speed") << QStringList{"--speed", "3"} << "--speed: expected";
        QTest::newRow("bad run time") << QStringList{"--run-seconds", "-1"} << "--run-seconds";
        QTest::newRow("both names of decisions")
            << QStringList{"--steps", "5", "--decisions", "5"} << "give one of them";
        QTest::newRow("bad size") << QStringList{"--size", "300x200"} << "--size: expected";
        QTest::newRow("unknown language")
            << QStringList{"--lang", "xx"} << "--lang: \"xx\" names no language (try en, de)";
    }
    void badInputExitsTwoAndWritesNothing() {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const QString shot = dir.filePath("never.png");
        const Result r = runQnav(arguments + QStringList{"--screenshot", shot});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.errors.contains(message), qPrintable(r.errors));
        QVERIFY(!QFileInfo::exists(shot));
    }
};

// Placed here rather than in the table: the screenshot's own file is what is wrong.
void GuiCommandLineTest::aScreenshotIntoAReadOnlyFileLeavesItWhole() {
    QTemporaryDir dir;
    const QString shot = dir.filePath("slide.png");
    {
        QFile file(shot);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("the teacher's slide");
    }
    QVERIFY(QFile::setPermissions(shot, QFile::ReadOwner | QFile::ReadGroup));
    const Result r = runQnav({"--screenshot", shot});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(
        r.errors.contains(shot + ": cannot write the screenshot") && r.errors.contains("read-only"),
        qPrintable(r.errors));
    QFile file(shot);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(file.readAll(), QByteArray("the teacher's slide"));
    const Result empty = runQnav({"--screenshot="});
    QCOMPARE(empty.exitCode, 2);
    QVERIFY2(empty.errors.contains("--screenshot: expected the name"), qPrintable(empty.errors));
}

QTEST_MAIN(GuiCommandLineTest)
#include "GuiCommandLineTest.moc"
