#pragma once
// Edits the numbers of the one selected item in millimetres and degrees; every change pushes an
// EditItemCommand (successive changes of one field merge into one undo entry).

#include <QWidget>

class QFormLayout;
class QLabel;

namespace qnav {

class MazeDocument;

class PropertyPanel : public QWidget {
    Q_OBJECT
  public:
    explicit PropertyPanel(MazeDocument* document, QWidget* parent = nullptr);

  private:
    void rebuild();
    void refreshValues();
    MazeDocument* document_;
    QLabel* title_;
    QFormLayout* form_;
};

}  // namespace qnav
