#pragma once
// Answering the modal dialogs a user action opens, as the user would: a message box with one of
// its buttons, a file dialog with a typed file name (or cancelled). Shared by the widget tests
// that drive the window's menus and keys.
#include <QAbstractButton>
#include <QApplication>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QTimer>
#include <QtTest>

#include <deque>
#include <initializer_list>
#include <variant>

namespace qnav::testing {

/// Answers the modal dialogs that come, in order: a message box with a button, a file dialog
/// with a file (or rejected, for an empty one). Keeps each message box's text and each answered
/// dialog's title.
class DialogAnswers : public QObject {
  public:
    using Answer = std::variant<QMessageBox::StandardButton, QString>;
    explicit DialogAnswers(std::initializer_list<Answer> answers) : answers_(answers) {
        connect(&poll_, &QTimer::timeout, this, [this] { answerOne(); });
        poll_.start(30);
    }
    QStringList questions;  ///< the message boxes' texts, in order
    QStringList titles;     ///< the window titles of every dialog answered, in order
    bool allAnswered() const { return answers_.empty(); }

  private:
    void answerOne() {
        QWidget* modal = QApplication::activeModalWidget();
        if (!modal || modal == accepting_ || answers_.empty())
            return;
        const Answer answer = answers_.front();
        if (auto* box = qobject_cast<QMessageBox*>(modal)) {
            QVERIFY2(std::holds_alternative<QMessageBox::StandardButton>(answer),
                     qPrintable("a question where a file dialog was expected: " + box->text()));
            answers_.pop_front();
            questions << box->text();
            titles << box->windowTitle();
            box->button(std::get<QMessageBox::StandardButton>(answer))->click();
        } else if (auto* files = qobject_cast<QFileDialog*>(modal)) {
            QVERIFY2(std::holds_alternative<QString>(answer),
                     "a file dialog where a question was expected");
            answers_.pop_front();
            titles << files->windowTitle();
            const QString path = std::get<QString>(answer);
            if (path.isEmpty()) {
                files->reject();
                return;
            }
            // Typed, as a user does: selectFile waits for the folder's listing, which comes later.
            auto* name = files->findChild<QLineEdit*>("fileNameEdit");
            QVERIFY(name);
            name->setText(path);
            // Accepted from the event loop, not from this timer's call: a dialog that accept()
            // opens (the question before replacing a file) is then answered by the next poll,
            // which a timer does not deliver while its own call is still running.
            accepting_ = files;
            QTimer::singleShot(0, files, [files] { static_cast<QDialog*>(files)->accept(); });
        }
    }
    std::deque<Answer> answers_;
    QPointer<QWidget> accepting_;  ///< a file dialog answered, about to accept
    QTimer poll_;
};

}  // namespace qnav::testing
