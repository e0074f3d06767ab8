#include "widgets/editor/ValidationPanel.h"

#include "core/maze/MazeValidator.h"
#include "widgets/editor/MazeDocument.h"

#include <QListWidget>
#include <QRegularExpression>
#include <QVBoxLayout>

namespace qnav {

ValidationPanel::ValidationPanel(MazeDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), list_(new QListWidget) {
    list_->setObjectName("validationList");
    list_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(list_);
    connect(document_, &MazeDocument::changed, this, &ValidationPanel::revalidate);
    connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        const auto ref =
            MazeItemRef::fromPointer(item->data(Qt::UserRole).toString().toStdString());
        if (ref && ref->existsIn(document_->maze()))
            document_->setSelection({*ref});
    });
    revalidate();
}

void ValidationPanel::revalidate() {
    issues_ = validateMaze(document_->maze());
    list_->clear();
    for (const auto& issue : issues_) {
        const bool error = issue.severity == MazeIssue::Severity::Error;
        const QString place = QString::fromStdString(issue.place);
        auto* item = new QListWidgetItem(QStringLiteral("%1 %2%3").arg(
            error ? tr("Error:") : tr("Warning:"),
            place.isEmpty() ? QString() : place + QStringLiteral(": "),
            QString::fromStdString(issue.message)));
        item->setForeground(error ? QColor(180, 20, 20) : QColor(150, 100, 0));
        // "The start overlaps the obstacle /walls/3": the obstacle is what needs moving.
        static const QRegularExpression obstacle(QStringLiteral("/(walls|boxes|cones)/\\d+"));
        const auto named = obstacle.match(QString::fromStdString(issue.message));
        item->setData(Qt::UserRole, named.hasMatch() ? named.captured(0) : place);
        item->setToolTip(tr("Click to select the item"));
        list_->addItem(item);
    }
    if (issues_.empty())
        list_->addItem(tr("No problems: the maze is ready to run."));
    emit issuesChanged(issues_);
}

}  // namespace qnav
