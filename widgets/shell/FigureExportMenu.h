#pragma once
// File > Save view as image: the maze view or one of the charts as PNG or SVG, chosen in a file
// dialog; a failure says why in a message box, a success on the status bar.

#include <QMenu>

class QMainWindow;

namespace qnav {

class ChartsPanel;

class FigureExportMenu : public QMenu {
    Q_OBJECT
  public:
    /// Exports what `mazeView` (the maze view's viewport) and the views of `charts` show, with
    /// `window`'s dialogs and status bar; none is owned, all must outlive the menu.
    FigureExportMenu(QWidget* mazeView, ChartsPanel* charts, QMainWindow* window,
                     QWidget* parent = nullptr);

  private:
    /// Asks for a file (`baseName`.png offered) and saves `source` there.
    void exportFigure(QWidget* source, const QString& baseName);

    QMainWindow* window_;
};

}  // namespace qnav
