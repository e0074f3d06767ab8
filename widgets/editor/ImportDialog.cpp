#include "widgets/editor/ImportDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>

namespace qnav {

namespace {
constexpr MazeFileFormat kImportable[] = {MazeFileFormat::MicromouseText, MazeFileFormat::MazBinary,
                                          MazeFileFormat::AriaMap, MazeFileFormat::QnavJson};

QString formatTitle(MazeFileFormat format) {
    switch (format) {
        case MazeFileFormat::MicromouseText:
            return ImportDialog::tr("Micromouse text maze (.txt)");
        case MazeFileFormat::MazBinary:
            return ImportDialog::tr("256-byte binary maze (.maz)");
        case MazeFileFormat::AriaMap:
            return ImportDialog::tr("ARIA map, LINES section (.map)");
        case MazeFileFormat::QnavJson:
            return ImportDialog::tr("QNav maze (.json)");
    }
    return {};
}
}  // namespace

ImportDialog::ImportDialog(const QString& path, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Import maze"));
    auto* form = new QFormLayout(this);
    auto* file = new QLabel(QFileInfo(path).fileName());
    file->setToolTip(path);
    form->addRow(tr("File:"), file);

    format_ = new QComboBox;
    const auto guessed = mazeFileFormatFromExtension(path.toStdString());
    for (MazeFileFormat f : kImportable) {
        format_->addItem(formatTitle(f), static_cast<int>(f));
        if (guessed && *guessed == f)
            format_->setCurrentIndex(format_->count() - 1);
    }
    form->addRow(tr("Format:"), format_);

    cellMm_ = new QDoubleSpinBox;
    cellMm_->setRange(1.0, kMaxImportCellMm);
    cellMm_->setDecimals(0);
    cellMm_->setSingleStep(50.0);
    cellMm_->setSuffix(tr(" mm"));
    cellMm_->setValue(kDefaultImportCellMm);
    cellMm_->setToolTip(
        tr("Side of one grid cell. Micromouse cells are 180 mm; 900 mm gives the "
           "330 x 279 mm AmigoBot room to turn between the walls."));
    cellLabel_ = new QLabel(tr("Cell size:"));
    form->addRow(cellLabel_, cellMm_);

    scale_ = new QDoubleSpinBox;
    scale_->setRange(0.001, 1000.0);
    scale_->setDecimals(3);
    scale_->setValue(1.0);
    scale_->setToolTip(tr("Multiplies the map's millimetres (1: the map's own size)."));
    scaleLabel_ = new QLabel(tr("Scale:"));
    form->addRow(scaleLabel_, scale_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(format_, &QComboBox::currentIndexChanged, this, &ImportDialog::updateFields);
    updateFields();
}

MazeImportOptions ImportDialog::options() const {
    MazeImportOptions options;
    options.format = static_cast<MazeFileFormat>(format_->currentData().toInt());
    options.cellMm = cellMm_->value();
    options.scale = scale_->value();
    return options;
}

void ImportDialog::updateFields() {
    const auto format = static_cast<MazeFileFormat>(format_->currentData().toInt());
    const bool grid =
        format == MazeFileFormat::MicromouseText || format == MazeFileFormat::MazBinary;
    cellLabel_->setVisible(grid);
    cellMm_->setVisible(grid);
    const bool aria = format == MazeFileFormat::AriaMap;
    scaleLabel_->setVisible(aria);
    scale_->setVisible(aria);
}

}  // namespace qnav
