#include "widgets/editor/ValidationPanel.h"

#include "core/maze/MazeValidator.h"
#include "widgets/editor/MazeDocument.h"
#include "widgets/editor/MazeItemRef.h"
#include "widgets/panels/CoreText.h"

#include <QListWidget>
#include <QLocale>
#include <QRegularExpression>
#include <QVBoxLayout>

namespace qnav {

namespace {
/// Every item an issue names (a QStringList of JSON pointers); Qt::UserRole holds the first.
constexpr int kItemsRole = Qt::UserRole + 1;
}  // namespace

ValidationPanel::ValidationPanel(MazeDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), list_(new QListWidget) {
    list_->setObjectName("validationList");
    list_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(list_);
    connect(document_, &MazeDocument::changed, this, &ValidationPanel::revalidate);
    connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        MazeSelection selection;
        for (const QString& place : item->data(kItemsRole).toStringList()) {
            const auto ref = MazeItemRef::fromPointer(place.toStdString());
            if (ref && ref->existsIn(document_->maze()))
                selection.push_back(*ref);
        }
        if (!selection.empty())
            document_->setSelection(selection);
    });
    revalidate();
}

void ValidationPanel::setProtectMm(double protectMm) {
    if (protectMm == protectMm_)
        return;
    protectMm_ = protectMm;
    revalidate();
}

QString problemText(const Issue& issue) {
    if (issue.messageTemplate.empty())
        return coreText("MazeProblems", issue.message);
    QString text = coreText("MazeProblems", issue.messageTemplate);
    // From %9 down, so that %1 does not match the start of %10 (there are at most 9).
    for (std::size_t i = std::min<std::size_t>(issue.arguments.size(), 9); i-- > 0;) {
        const std::string& argument = issue.arguments[i];
        bool isNumber = false;
        const double number = QString::fromStdString(argument).toDouble(&isNumber);
        const auto point = argument.find('.');
        const int decimals =
            point == std::string::npos ? 0 : static_cast<int>(argument.size() - point - 1);
        const QString shown = argument.starts_with('/') ? describePlace(argument)
                              : isNumber                ? QLocale().toString(number, 'f', decimals)
                                                        : QString::fromStdString(argument);
        text.replace(QStringLiteral("%") + QString::number(i + 1), shown);
    }
    return text;
}

void ValidationPanel::revalidate() {
    issues_ = validateMaze(document_->maze(), protectMm_);
    list_->clear();
    for (const auto& issue : issues_) {
        const bool error = issue.severity == Issue::Severity::Error;
        const QString place = QString::fromStdString(issue.place);
        auto* item = new QListWidgetItem(QStringLiteral("%1 %2%3").arg(
            error ? tr("Error:") : tr("Warning:"),
            place.isEmpty() ? QString() : describePlace(issue.place) + QStringLiteral(": "),
            problemText(issue)));
        item->setForeground(error ? QColor(180, 20, 20) : QColor(150, 100, 0));
        // "The start overlaps the obstacle /walls/3": the obstacle is what needs moving; "the
        // passage between /walls/2 and /cones/0": both obstacles make it narrow.
        static const QRegularExpression obstacle(QStringLiteral("/(walls|boxes|cones)/\\d+"));
        QStringList named;
        for (const auto& match : obstacle.globalMatch(QString::fromStdString(issue.message)))
            named.push_back(match.captured(0));
        if (named.isEmpty())
            named.push_back(place);
        item->setData(Qt::UserRole, named.front());
        item->setData(kItemsRole, named);
        item->setToolTip(named.size() > 1 ? tr("Click to select the items")
                                          : tr("Click to select the item"));
        list_->addItem(item);
    }
    if (issues_.empty())
        list_->addItem(tr("No problems: the maze is ready to run."));
    emit issuesChanged(issues_);
}

}  // namespace qnav
