#include "widgets/editor/TemplateDialog.h"

#include "core/maze/MazeGenerators.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace qnav {

namespace {
QDoubleSpinBox* millimetres(const QString& name, double valueMm, double minMm, double maxMm) {
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(name);
    spin->setRange(minMm, maxMm);
    spin->setDecimals(0);
    spin->setSingleStep(50);
    spin->setSuffix(QStringLiteral(" mm"));
    spin->setValue(valueMm);
    return spin;
}
QSpinBox* count(const QString& name, int value, int min, int max) {
    auto* spin = new QSpinBox;
    spin->setObjectName(name);
    spin->setRange(min, max);
    spin->setValue(value);
    return spin;
}
}  // namespace

TemplateDialog::TemplateDialog(QWidget* parent)
    : QDialog(parent), kind_(new QComboBox), pages_(new QStackedWidget) {
    setWindowTitle(tr("New maze from template"));
    kind_->setObjectName("templateKind");
    kind_->addItems(
        {tr("Empty room"), tr("Spiral"), tr("Corridor with turns"), tr("Random grid maze")});
    auto* room = new QWidget;
    auto* roomForm = new QFormLayout(room);
    room_.width = millimetres("roomWidth", 6000, 1000, 50000);
    room_.height = millimetres("roomHeight", 4000, 1000, 50000);
    room_.door = millimetres("roomDoor", 800, 400, 5000);
    roomForm->addRow(tr("Width"), room_.width);
    roomForm->addRow(tr("Height"), room_.height);
    roomForm->addRow(tr("Doorway"), room_.door);
    auto* spiral = new QWidget;
    auto* spiralForm = new QFormLayout(spiral);
    // A turn is four segments: the turns whose segments the generator makes.
    spiral_.turns =
        count("spiralTurns", 2, (kSpiralFewestSegments + 3) / 4, kSpiralMostSegments / 4);
    spiralForm->addRow(tr("Turns"), spiral_.turns);
    spiral_.width =
        millimetres("spiralWidth", 1100, kSpiralNarrowestCorridorMm, kSpiralWidestCorridorMm);
    spiralForm->addRow(tr("Corridor width"), spiral_.width);
    spiral_.clockwise = new QCheckBox(tr("Clockwise"));
    spiral_.clockwise->setObjectName("spiralClockwise");
    spiralForm->addRow(QString(), spiral_.clockwise);
    spiral_.style = new QComboBox;
    spiral_.style->setObjectName("spiralStyle");
    spiral_.style->addItems({tr("Walls"), tr("Cones inside, boxes outside (Fig. 7)")});
    spiralForm->addRow(tr("Made of"), spiral_.style);
    auto* corridor = new QWidget;
    auto* corridorForm = new QFormLayout(corridor);
    corridor_.turns = count("corridorTurns", 3, 0, 12);
    corridor_.leg = millimetres("corridorLeg", 2500, 500, 20000);
    corridor_.width = millimetres("corridorWidth", 1000, 450, 5000);
    corridorForm->addRow(tr("Turns"), corridor_.turns);
    corridorForm->addRow(tr("Leg length"), corridor_.leg);
    corridorForm->addRow(tr("Width"), corridor_.width);
    auto* grid = new QWidget;
    auto* gridForm = new QFormLayout(grid);
    grid_.seed = count("gridSeed", 1, 0, 1000000);
    grid_.rows = count("gridRows", 4, 1, 30);
    grid_.columns = count("gridColumns", 5, 1, 30);
    grid_.cell = millimetres("gridCell", 1000, 600, 5000);
    gridForm->addRow(tr("Seed"), grid_.seed);
    gridForm->addRow(tr("Rows"), grid_.rows);
    gridForm->addRow(tr("Columns"), grid_.columns);
    gridForm->addRow(tr("Cell size"), grid_.cell);
    for (QWidget* page : {room, spiral, corridor, grid})
        pages_->addWidget(page);
    connect(kind_, &QComboBox::currentIndexChanged, pages_, &QStackedWidget::setCurrentIndex);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(kind_);
    layout->addWidget(pages_);
    layout->addWidget(buttons);
}

QString TemplateDialog::templateName() const {
    return kind_->currentText();
}

Maze TemplateDialog::maze() const {
    auto m = [](const QDoubleSpinBox* millimetres) { return millimetres->value() / 1000.0; };
    switch (kind_->currentIndex()) {
        case 0: {
            // An open room with no obstacles: the generator's room, emptied.
            Maze maze = makeOpenRoom({m(room_.width), m(room_.height)}, m(room_.door), 1);
            maze.boxes.clear();
            maze.cones.clear();
            maze.name = tr("Empty room").toStdString();
            maze.extraKeys = nlohmann::json::object();
            return maze;
        }
        case 1: {
            SpiralSpec spec;
            spec.segments = 4 * spiral_.turns->value();
            spec.corridorWidthM = m(spiral_.width);
            spec.clockwise = spiral_.clockwise->isChecked();
            spec.style = spiral_.style->currentIndex() == 0 ? SpiralSpec::Style::Walls
                                                            : SpiralSpec::Style::ConesAndBoxes;
            return makeSpiral(spec);
        }
        case 2: {
            // Legs alternate left and right turns, so the corridor zigzags and never crosses
            // itself.
            std::vector<Vec2> path{{0, 0}};
            Vec2 direction{1, 0};
            const double leg = m(corridor_.leg);
            for (int k = 0; k <= corridor_.turns->value(); ++k) {
                path.push_back(path.back() + direction * leg);
                direction = k % 2 == 0 ? Vec2{-direction.y(), direction.x()}
                                       : Vec2{direction.y(), -direction.x()};
            }
            return makeCorridor(path, m(corridor_.width), tr("Corridor with turns").toStdString());
        }
        default: {
            GridMazeSpec spec;
            spec.seed = static_cast<std::uint64_t>(grid_.seed->value());
            spec.rows = grid_.rows->value();
            spec.columns = grid_.columns->value();
            spec.cellSizeM = m(grid_.cell);
            return makeGridMaze(spec);
        }
    }
}

}  // namespace qnav
