#pragma once
// The table views of the window's panels, set up alike: never smaller than their contents, so
// that on any screen and at any font size (presentation mode) every row shows and no number is
// wrapped or elided ("0.\n000"); the docks holding them are sized, or tabbed, around that.

class QAbstractItemModel;
class QTableView;
class QSize;

namespace qnav {

/// A view of `model` (not owned) whose columns share the width and whose rows fit their
/// contents, one cell selected at a time, and whose minimum size holds every row and column
/// whole (kept so as the contents and the font change). The caller owns the view (Qt parent).
QTableView* makeTableView(QAbstractItemModel* model);

/// The smallest size of `view` that shows all its rows and columns whole: the widest cell (or
/// header) times the column count, since the columns share the width equally.
QSize wholeContentsSize(const QTableView& view);

}  // namespace qnav
