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

/// The widest cell or header of any column: every column's width, since they share it equally.
int widestColumn(const QTableView& view) {
    const QAbstractItemView& items = view;  // the size hints are public there
    int widest = 0;
    for (int c = 0; c < view.model()->columnCount(); ++c)
        widest = std::max(
            {widest, items.sizeHintForColumn(c), view.horizontalHeader()->sectionSizeHint(c)});
    return widest;
}

/// The size that shows the first `columns` columns and the first `rows` rows whole.
QSize contentsSize(const QTableView& view, int rows, int columns) {
    const QHeaderView* top = view.horizontalHeader();
    const QHeaderView* side = view.verticalHeader();
    const QAbstractItemView& items = view;
    int rowsHeight = 0;
    for (int r = 0; r < rows; ++r)
        rowsHeight += std::max(items.sizeHintForRow(r), side->sectionSizeHint(r));
    const int frame = 2 * view.frameWidth();
    const int sideWidth = side->isHidden() ? 0 : side->sizeHint().width();
    const int topHeight = top->isHidden() ? 0 : top->sizeHint().height();
    return {frame + sideWidth + widestColumn(view) * columns + 2,
            frame + topHeight + rowsHeight + 2};
}

/// Keeps a view's minimum size at minimumContentsSize() as the contents and the font change.
class WholeContentsKeeper : public QObject {
  public:
    explicit WholeContentsKeeper(QTableView* view)
        : QObject(view),
          view_(view),
          plainSectionMinimum_(view->horizontalHeader()->minimumSectionSize()) {
        view->installEventFilter(this);
    }
    void refit() const {
        const QSize minimum = minimumContentsSize(*view_);
        if (view_->minimumSize() != minimum)
            view_->setMinimumSize(minimum);
        // A long table narrower than all its columns scrolls sideways, no column narrower than
        // its numbers (the columns share the width); a short one is always wide enough.
        const bool longTable = view_->model() && view_->model()->rowCount() > kRowsShownWhole;
        const int sectionMinimum = longTable ? widestColumn(*view_) : plainSectionMinimum_;
        if (view_->horizontalHeader()->minimumSectionSize() != sectionMinimum)
            view_->horizontalHeader()->setMinimumSectionSize(sectionMinimum);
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
    int plainSectionMinimum_;  ///< the style's, for a table that is not long
};

}  // namespace

QSize wholeContentsSize(const QTableView& view) {
    const QAbstractItemModel* model = view.model();
    return model ? contentsSize(view, model->rowCount(), model->columnCount()) : QSize(0, 0);
}

QSize minimumContentsSize(const QTableView& view) {
    const QAbstractItemModel* model = view.model();
    if (!model || model->rowCount() <= kRowsShownWhole)
        return wholeContentsSize(view);
    const int scrollBar = view.style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, &view);
    return contentsSize(view, kRowsShownWhole,
                        std::min(model->columnCount(), kColumnsShownWholeInLongTables)) +
           QSize(scrollBar, 0);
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
