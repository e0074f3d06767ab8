#include "widgets/editor/PropertyPanel.h"

#include "widgets/editor/MazeCommands.h"
#include "widgets/editor/MazeDocument.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <functional>

namespace qnav {

namespace {
/// One number of an item: its label, where it lives in the maze, and metres-to-shown scale.
struct ItemField {
    QString label;
    std::function<double&(Maze&)> value;
    double scale;  ///< 1000 for millimetres, 1 for degrees
    QString suffix;
};

std::vector<ItemField> fieldsOf(const MazeItemRef& item) {
    const auto i = static_cast<std::size_t>(item.index);
    const QString mm = QStringLiteral(" mm"), deg = QStringLiteral(" \u00B0");
    switch (item.kind) {
        case MazeItemRef::Kind::Wall:
            return {{PropertyPanel::tr("from x"),
                     [i](Maze& m) -> double& { return m.walls[i].fromM.x(); }, 1000, mm},
                    {PropertyPanel::tr("from y"),
                     [i](Maze& m) -> double& { return m.walls[i].fromM.y(); }, 1000, mm},
                    {PropertyPanel::tr("to x"),
                     [i](Maze& m) -> double& { return m.walls[i].toM.x(); }, 1000, mm},
                    {PropertyPanel::tr("to y"),
                     [i](Maze& m) -> double& { return m.walls[i].toM.y(); }, 1000, mm}};
        case MazeItemRef::Kind::Box:
            return {{PropertyPanel::tr("centre x"),
                     [i](Maze& m) -> double& { return m.boxes[i].centerM.x(); }, 1000, mm},
                    {PropertyPanel::tr("centre y"),
                     [i](Maze& m) -> double& { return m.boxes[i].centerM.y(); }, 1000, mm},
                    {PropertyPanel::tr("width"),
                     [i](Maze& m) -> double& { return m.boxes[i].sizeM.x(); }, 1000, mm},
                    {PropertyPanel::tr("height"),
                     [i](Maze& m) -> double& { return m.boxes[i].sizeM.y(); }, 1000, mm},
                    {PropertyPanel::tr("angle"),
                     [i](Maze& m) -> double& { return m.boxes[i].angleDeg; }, 1, deg}};
        case MazeItemRef::Kind::Cone:
            return {{PropertyPanel::tr("centre x"),
                     [i](Maze& m) -> double& { return m.cones[i].centerM.x(); }, 1000, mm},
                    {PropertyPanel::tr("centre y"),
                     [i](Maze& m) -> double& { return m.cones[i].centerM.y(); }, 1000, mm},
                    {PropertyPanel::tr("radius"),
                     [i](Maze& m) -> double& { return m.cones[i].radiusM; }, 1000, mm}};
        case MazeItemRef::Kind::Start:
            return {{PropertyPanel::tr("x"),
                     [](Maze& m) -> double& { return m.start.positionM.x(); }, 1000, mm},
                    {PropertyPanel::tr("y"),
                     [](Maze& m) -> double& { return m.start.positionM.y(); }, 1000, mm},
                    {PropertyPanel::tr("heading"),
                     [](Maze& m) -> double& { return m.start.headingDeg; }, 1, deg}};
        case MazeItemRef::Kind::Exit:
            return {{PropertyPanel::tr("min x"), [](Maze& m) -> double& { return m.exit.minM.x(); },
                     1000, mm},
                    {PropertyPanel::tr("min y"), [](Maze& m) -> double& { return m.exit.minM.y(); },
                     1000, mm},
                    {PropertyPanel::tr("max x"), [](Maze& m) -> double& { return m.exit.maxM.x(); },
                     1000, mm},
                    {PropertyPanel::tr("max y"), [](Maze& m) -> double& { return m.exit.maxM.y(); },
                     1000, mm}};
    }
    return {};
}
}  // namespace

PropertyPanel::PropertyPanel(MazeDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), title_(new QLabel), form_(new QFormLayout) {
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(title_);
    layout->addLayout(form_);
    layout->addStretch(1);
    connect(document_, &MazeDocument::selectionChanged, this, &PropertyPanel::rebuild);
    connect(document_, &MazeDocument::changed, this, &PropertyPanel::refreshValues);
    rebuild();
}

void PropertyPanel::rebuild() {
    while (form_->rowCount() > 0)
        form_->removeRow(0);
    const auto& selection = document_->selection();
    if (selection.size() != 1) {
        title_->setText(selection.empty() ? tr("Select one item to edit its numbers.")
                                          : tr("%1 selected").arg(describeItems(selection)));
        return;
    }
    const MazeItemRef item = selection.front();
    title_->setText(QStringLiteral("<b>%1</b> %2")
                        .arg(describeItems({item}), QString::fromStdString(item.pointer())));
    for (const auto& field : fieldsOf(item)) {
        auto* spin = new QDoubleSpinBox;
        spin->setObjectName("property_" + QString(field.label).replace(' ', '_'));
        spin->setRange(-1e6, 1e6);
        spin->setDecimals(field.scale == 1 ? 1 : 0);
        spin->setSingleStep(field.scale == 1 ? 15 : 10);
        spin->setSuffix(field.suffix);
        spin->setKeyboardTracking(false);
        Maze copy = document_->maze();
        spin->setValue(field.value(copy) * field.scale);
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, item, field](double shown) {
            if (!item.existsIn(document_->maze()))
                return;
            Maze after = document_->maze();
            const double value = shown / field.scale;
            // The spin box rounds to what it shows; an unchanged number is no edit.
            if (std::abs(field.value(after) * field.scale - shown) < 1e-9)
                return;
            field.value(after) = value;
            document_->undoStack()->push(new EditItemCommand(document_, item, after, field.label));
        });
        form_->addRow(field.label, spin);
    }
}

void PropertyPanel::refreshValues() {
    const auto& selection = document_->selection();
    if (selection.size() != 1 || !selection.front().existsIn(document_->maze()))
        return;
    const auto fields = fieldsOf(selection.front());
    if (form_->rowCount() != static_cast<int>(fields.size()))
        return;
    Maze copy = document_->maze();
    for (int row = 0; row < form_->rowCount(); ++row) {
        auto* spin =
            qobject_cast<QDoubleSpinBox*>(form_->itemAt(row, QFormLayout::FieldRole)->widget());
        if (!spin)
            continue;
        const QSignalBlocker block(spin);
        spin->setValue(fields[static_cast<std::size_t>(row)].value(copy) *
                       fields[static_cast<std::size_t>(row)].scale);
    }
}

}  // namespace qnav
