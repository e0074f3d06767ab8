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
    roomForm->addRow(tr("Width"), millimetres("roomWidth", 6000, 1000, 50000));
    roomForm->addRow(tr("Height"), millimetres("roomHeight", 4000, 1000, 50000));
    roomForm->addRow(tr("Doorway"), millimetres("roomDoor", 800, 400, 5000));
    auto* spiral = new QWidget;
    auto* spiralForm = new QFormLayout(spiral);
    spiralForm->addRow(tr("Turns"), count("spiralTurns", 2, 2, 8));
    spiralForm->addRow(tr("Corridor width"), millimetres("spiralWidth", 1100, 450, 5000));
    auto* clockwise = new QCheckBox(tr("Clockwise"));
    clockwise->setObjectName("spiralClockwise");
    spiralForm->addRow(QString(), clockwise);
    auto* style = new QComboBox;
    style->setObjectName("spiralStyle");
    style->addItems({tr("Walls"), tr("Cones inside, boxes outside (Fig. 7)")});
    spiralForm->addRow(tr("Made of"), style);
    auto* corridor = new QWidget;
    auto* corridorForm = new QFormLayout(corridor);
    corridorForm->addRow(tr("Turns"), count("corridorTurns", 3, 0, 12));
    corridorForm->addRow(tr("Leg length"), millimetres("corridorLeg", 2500, 500, 20000));
    corridorForm->addRow(tr("Width"), millimetres("corridorWidth", 1000, 450, 5000));
    auto* grid = new QWidget;
    auto* gridForm = new QFormLayout(grid);
    gridForm->addRow(tr("Seed"), count("gridSeed", 1, 0, 1000000));
    gridForm->addRow(tr("Rows"), count("gridRows", 4, 1, 30));
    gridForm->addRow(tr("Columns"), count("gridColumns", 5, 1, 30));
    gridForm->addRow(tr("Cell size"), millimetres("gridCell", 1000, 600, 5000));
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
    auto mm = [this](const char* name) {
        return findChild<QDoubleSpinBox*>(name)->value() / 1000.0;
    };
    auto number = [this](const char* name) { return findChild<QSpinBox*>(name)->value(); };
    switch (kind_->currentIndex()) {
        case 0: {
            // An open room with no obstacles: the generator's room, emptied.
            Maze maze = makeOpenRoom({mm("roomWidth"), mm("roomHeight")}, mm("roomDoor"), 1);
            maze.boxes.clear();
            maze.cones.clear();
            maze.name = "Empty room";
            maze.extraKeys = nlohmann::json::object();
            return maze;
        }
        case 1: {
            SpiralSpec spec;
            spec.segments = 4 * number("spiralTurns");
            spec.corridorWidthM = mm("spiralWidth");
            spec.clockwise = findChild<QCheckBox*>("spiralClockwise")->isChecked();
            spec.style = findChild<QComboBox*>("spiralStyle")->currentIndex() == 0
                             ? SpiralSpec::Style::Walls
                             : SpiralSpec::Style::ConesAndBoxes;
            return makeSpiral(spec);
        }
        case 2: {
            // Legs alternate left and right turns, so the corridor zigzags and never crosses
            // itself.
            std::vector<Vec2> path{{0, 0}};
            Vec2 direction{1, 0};
            const double leg = mm("corridorLeg");
            for (int k = 0; k <= number("corridorTurns"); ++k) {
                path.push_back(path.back() + direction * leg);
                direction = k % 2 == 0 ? Vec2{-direction.y(), direction.x()}
                                       : Vec2{direction.y(), -direction.x()};
            }
            return makeCorridor(path, mm("corridorWidth"), "Corridor with turns");
        }
        default: {
            GridMazeSpec spec;
            spec.seed = static_cast<std::uint64_t>(number("gridSeed"));
            spec.rows = number("gridRows");
            spec.columns = number("gridColumns");
            spec.cellSizeM = mm("gridCell");
            return makeGridMaze(spec);
        }
    }
}

}  // namespace qnav
