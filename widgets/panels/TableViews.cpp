#include "widgets/panels/TableViews.h"

#include <QBrush>
#include <QEvent>
#include <QHeaderView>
#include <QPalette>
#include <QStyle>
#include <QStyleOptionHeader>
#include <QTableView>

#include <algorithm>

namespace qnav {

namespace {

/// A header that gives the sections its model highlights (kHeaderHighlightRole) one palette,
/// made once per brush and header palette: the same palette, the same cache key in the style.
class HighlightingHeader : public QHeaderView {
  public:
    using QHeaderView::QHeaderView;

  protected:
    void initStyleOptionForIndex(QStyleOptionHeader* option, int logicalIndex) const override {
        QHeaderView::initStyleOptionForIndex(option, logicalIndex);
        if (!model())
            return;
        const QVariant highlight =
            model()->headerData(logicalIndex, orientation(), kHeaderHighlightRole);
        if (!highlight.canConvert<QBrush>())
            return;
        const QBrush brush = highlight.value<QBrush>();
        if (brush != highlightBrush_ || option->palette != plainPalette_) {
            highlightBrush_ = brush;
            plainPalette_ = option->palette;
            highlighted_ = option->palette;
            highlighted_.setBrush(QPalette::Button, brush);
            highlighted_.setBrush(QPalette::Window, brush);
        }
        option->palette = highlighted_;
    }

  private:
    mutable QBrush highlightBrush_;
    mutable QPalette plainPalette_, highlighted_;
};

/// Keeps a view's minimum size at wholeContentsSize() when the font changes.
class WholeContentsKeeper : public QObject {
  public:
    explicit WholeContentsKeeper(QTableView* view) : QObject(view), view_(view) {
        view->installEventFilter(this);
    }
    void refit() const {
        const QSize whole = minimumContentsSize(*view_);
        if (view_->minimumSize() != whole)
            view_->setMinimumSize(whole);
    }

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (watched == view_ &&
            (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange ||
             event->type() == QEvent::Polish))
            refit();
        return QObject::eventFilter(watched, event);
    }

  private:
    QTableView* view_;
};

}  // namespace

namespace {

/// The size that shows every column and the first `rows` rows whole.
QSize contentsSize(const QTableView& view, int rows) {
    const QAbstractItemModel* model = view.model();
    const QHeaderView* top = view.horizontalHeader();
    const QHeaderView* side = view.verticalHeader();
    const QAbstractItemView& items = view;  // the size hints are public there
    int widest = 0;
    for (int c = 0; c < model->columnCount(); ++c)
        widest = std::max({widest, items.sizeHintForColumn(c), top->sectionSizeHint(c)});
    int rowsHeight = 0;
    for (int r = 0; r < rows; ++r)
        rowsHeight += std::max(items.sizeHintForRow(r), side->sectionSizeHint(r));
    const int frame = 2 * view.frameWidth();
    const int sideWidth = side->isHidden() ? 0 : side->sizeHint().width();
    const int topHeight = top->isHidden() ? 0 : top->sizeHint().height();
    return {frame + sideWidth + widest * model->columnCount() + 2,
            frame + topHeight + rowsHeight + 2};
}

}  // namespace

QSize wholeContentsSize(const QTableView& view) {
    return view.model() ? contentsSize(view, view.model()->rowCount()) : QSize(0, 0);
}

QSize minimumContentsSize(const QTableView& view) {
    if (!view.model() || view.model()->rowCount() <= kRowsShownWhole)
        return wholeContentsSize(view);
    const int scrollBar = view.style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, &view);
    return contentsSize(view, kRowsShownWhole) + QSize(scrollBar, 0);
}

QTableView* makeTableView(QAbstractItemModel* model) {
    auto* view = new QTableView;
    // As QTableView's own headers, but tinting the highlighted sections (kHeaderHighlightRole).
    for (Qt::Orientation orientation : {Qt::Horizontal, Qt::Vertical}) {
        auto* header = new HighlightingHeader(orientation, view);
        header->setSectionsClickable(true);
        header->setHighlightSections(true);
        if (orientation == Qt::Horizontal)
            view->setHorizontalHeader(header);
        else
            view->setVerticalHeader(header);
    }
    view->setModel(model);
    view->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    view->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view->setSelectionMode(QAbstractItemView::SingleSelection);
    view->setWordWrap(false);
    view->setTextElideMode(Qt::ElideNone);
    auto* keeper = new WholeContentsKeeper(view);
    auto refit = [keeper] { keeper->refit(); };
    QObject::connect(model, &QAbstractItemModel::modelReset, keeper, refit);
    QObject::connect(model, &QAbstractItemModel::dataChanged, keeper, refit);
    QObject::connect(model, &QAbstractItemModel::headerDataChanged, keeper, refit);
    QObject::connect(model, &QAbstractItemModel::layoutChanged, keeper, refit);
    keeper->refit();
    return view;
}

}  // namespace qnav
