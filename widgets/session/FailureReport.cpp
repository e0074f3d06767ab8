#include "widgets/session/FailureReport.h"

#include <QMessageBox>

namespace qnav {

void showFailure(QWidget* parent, const QString& title, const QString& locatedMessage) {
    // Plain text: a file name or a message may hold "<" (a JSON pointer, an XML maze) that rich
    // text would swallow.
    QMessageBox box(QMessageBox::Warning, title, locatedMessage, QMessageBox::Ok, parent);
    box.setTextFormat(Qt::PlainText);
    box.exec();
}

bool reportFailure(QWidget* parent, const QString& title, const QString& locatedMessage,
                   QString* error, OnFailure onFailure) {
    if (error)
        *error = locatedMessage;
    if (onFailure == OnFailure::ShowDialog)
        showFailure(parent, title, locatedMessage);
    return false;
}

}  // namespace qnav
