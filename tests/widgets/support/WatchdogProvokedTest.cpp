// Not a test of its own: test_widgets_support_watchdog runs this program and checks that each
// dialog nobody closes fails its test function within seconds, with the dialog's text, while a
// non-modal note and a dialog the test closes itself pass.
#include <QFileDialog>
#include <QMessageBox>
#include <QTimer>
#include <QtTest>

class WatchdogProvokedTest : public QObject {
    Q_OBJECT
  private slots:
    void aWarningNobodyExpects() {
        QMessageBox::warning(nullptr, "Cannot open the maze",
                             "spiral.json: line 3, column 7: expected a number");
    }
    void aQuestionOverAWindow() {
        QWidget window;
        window.show();
        const auto answer =
            QMessageBox::question(&window, "Unsaved maze", "Save the changes to the maze?",
                                  QMessageBox::Save | QMessageBox::Discard);
        Q_UNUSED(answer);
    }
    void aFileDialogNobodyExpects() {
        const QString path = QFileDialog::getOpenFileName(nullptr, "Open maze", "/");
        QVERIFY(path.isEmpty());  // rejected by the watchdog
    }
    void aNonModalNoteIsNoFailure() {
        QMessageBox note(QMessageBox::Information, "Scenario", "Press Run to start.");
        note.setModal(false);
        note.show();
        QTest::qWait(1500);
        QVERIFY(note.isVisible());
    }
    void aDialogTheTestClosesIsNoFailure() {
        QTimer::singleShot(300, [] {
            if (QWidget* modal = QApplication::activeModalWidget())
                modal->close();
        });
        QMessageBox::information(nullptr, "Expected", "The test closes this one itself.");
    }
};

QTEST_MAIN(WatchdogProvokedTest)
#include "WatchdogProvokedTest.moc"
