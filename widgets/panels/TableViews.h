#pragma once
// The table views of the window's panels, set up alike: never smaller than their contents, so
// that on any screen and at any font size (presentation mode) every row shows and no number is
// wrapped or elided ("0.\n000"); the docks holding them are sized, or tabbed, around that.

#include <QtCore/qnamespace.h>

class QAbstractItemModel;
class QTableView;
class QSize;

namespace qnav {

/// A model's header brush for a section that stands out (the Q-table's current state), asked
/// for instead of Qt::BackgroundRole. With Qt::BackgroundRole QHeaderView gives the section a
/// palette of its own at every paint, and the Fusion style caches the section's pixmap under a key
/// made from the palette's serial number: a new key at each paint, whose text Qt's pixmap cache
/// keeps after the pixmap is gone (found with heaptrack: ~100,000 keys, 2 MB, after 5 minutes
/// of a run at full speed, growing without end). The headers of makeTableView give such a section
/// this brush as its button colour, through one palette made once.
inline constexpr int kHeaderHighlightRole = Qt::UserRole + 40;

/// Rows a table view's minimum height holds whole; a longer table (the binned encoding's 60
/// states) scrolls, since its whole height would push the window past a 1024x768 screen.
inline constexpr int kRowsShownWhole = 12;
/// Columns such a long table's minimum width holds whole (the Q-table's three values); the rest
/// scroll into view when the window is narrow (presentation mode's large font at 1024x768).
inline constexpr int kColumnsShownWholeInLongTables = 3;

/// A view of `model` (not owned) whose columns share the width and whose rows fit their
/// contents, one cell selected at a time, and whose minimum size holds every column and up to
/// kRowsShownWhole rows whole (a longer table: see minimumContentsSize) (kept so as the contents
/// and the font change). The caller owns the view (Qt parent).
QTableView* makeTableView(QAbstractItemModel* model);

/// The smallest size of `view` that shows all its rows and columns whole: the widest cell (or
/// header) times the column count, since the columns share the width equally.
QSize wholeContentsSize(const QTableView& view);
/// The view's minimum size: wholeContentsSize(), or with more than kRowsShownWhole rows, the
/// header and that many rows, kColumnsShownWholeInLongTables columns and the vertical scroll bar.
QSize minimumContentsSize(const QTableView& view);

}  // namespace qnav
