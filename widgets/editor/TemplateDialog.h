#pragma once
// File > New from template: an empty room, a spiral (loops, corridor width, handedness, walls or
// cones in boxes), a corridor with turns, or a random grid maze, each with its parameters.

#include "core/maze/Maze.h"

#include <QDialog>

class QComboBox;
class QStackedWidget;

namespace qnav {

class TemplateDialog : public QDialog {
    Q_OBJECT
  public:
    explicit TemplateDialog(QWidget* parent = nullptr);
    /// The maze the chosen template and parameters make. Throws std::invalid_argument.
    Maze maze() const;
    QString templateName() const;

  private:
    QComboBox* kind_;
    QStackedWidget* pages_;
};

}  // namespace qnav
