// The modal-dialog watchdog every widget test has: a program whose test functions open dialogs
// nobody closes (WatchdogProvokedTest) fails fast, naming each test function and each dialog's
// title and text, instead of hanging until CTest's time limit; a non-modal note and a dialog the
// test closes itself are no failure. The program runs as a child process so this suite stays green.
#include <QElapsedTimer>
#include <QProcess>
#include <QtTest>

class ModalDialogWatchdogTest : public QObject {
    Q_OBJECT
  private slots:
    void unexpectedDialogsFailFastWithTheirText() {
        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.remove("QTEST_FUNCTION_TIMEOUT");  // the watchdog, not Qt Test's limit, must stop it
        child.setProcessEnvironment(env);
        child.setProcessChannelMode(QProcess::MergedChannels);
        QElapsedTimer clock;
        clock.start();
        child.start(QStringLiteral(QNAV_PROVOKED_PATH), QStringList{});
        const bool finished = child.waitForFinished(30'000);
        const qint64 elapsedMs = clock.elapsed();
        if (!finished)
            child.kill();
        const QString output = QString::fromUtf8(child.readAll());
        QVERIFY2(finished, qPrintable("the provoked test hung:\n" + output));
        QCOMPARE(child.exitStatus(), QProcess::NormalExit);
        QCOMPARE(child.exitCode(), 3);  // Qt Test's exit code: the number of failed functions
        // Three dialogs of about a second each, a 1.5 s note and the start-up: well under 15 s.
        QVERIFY2(elapsedMs < 15'000, qPrintable(QString::number(elapsedMs) + " ms"));

        const auto expectFailure = [&](const char* function, const QString& dialog) {
            const QString line = QString(
                                     "FAIL!  : WatchdogProvokedTest::%1() unexpected modal "
                                     "dialog, closed by the watchdog after 1000 ms: %2")
                                     .arg(QString::fromLatin1(function), dialog);
            QVERIFY2(output.contains(line), qPrintable("no\n  " + line + "\nin\n" + output));
        };
        expectFailure("aWarningNobodyExpects",
                      "QMessageBox \"Cannot open the maze\": spiral.json: line 3, column 7: "
                      "expected a number");
        expectFailure("aQuestionOverAWindow",
                      "QMessageBox \"Unsaved maze\": Save the changes to the maze?");
        expectFailure("aFileDialogNobodyExpects", "QFileDialog \"Open maze\": a file dialog in /");
        QVERIFY2(output.contains("PASS   : WatchdogProvokedTest::aNonModalNoteIsNoFailure()"),
                 qPrintable(output));
        QVERIFY2(
            output.contains("PASS   : WatchdogProvokedTest::aDialogTheTestClosesIsNoFailure()"),
            qPrintable(output));
        QVERIFY2(output.contains("Totals: 4 passed, 3 failed"), qPrintable(output));
    }
};

QTEST_MAIN(ModalDialogWatchdogTest)
#include "ModalDialogWatchdogTest.moc"
