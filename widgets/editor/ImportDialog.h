#pragma once
// File > Import maze: the size choice for a maze in another format, the same as `qnav-cli convert`
// takes: the side of one grid cell for micromouse text and .maz mazes (default 900 mm), or the
// factor on an ARIA map's millimetres. The format comes from the file's extension unless chosen.

#include "core/maze/MazeImporters.h"

#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace qnav {

class ImportDialog : public QDialog {
    Q_OBJECT
  public:
    /// For importing `path` (shown, and its extension picks the initial format).
    explicit ImportDialog(const QString& path, QWidget* parent = nullptr);
    MazeImportOptions options() const;

  private:
    void updateFields();

    QComboBox* format_;
    QDoubleSpinBox* cellMm_;
    QDoubleSpinBox* scale_;
    QLabel* cellLabel_;
    QLabel* scaleLabel_;
};

}  // namespace qnav
