// The maze editor: tools driven by real mouse and key events on the maze view and the undo
// entries they make, files, templates, validation and the hand-over to the simulation. The undo
// commands on the document alone: MazeDocumentUndoTest.
#include "core/maze/MazeGenerators.h"
#include "core/maze/MazeImporters.h"
#include "core/maze/MazeJson.h"
#include "core/maze/MazeValidator.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/editor/EditorTools.h"
#include "widgets/editor/ImportDialog.h"
#include "widgets/editor/MazeCommands.h"
#include "widgets/editor/MazeDocument.h"
#include "widgets/editor/MazeEditor.h"
#include "widgets/editor/PropertyPanel.h"
#include "widgets/editor/TemplateDialog.h"
#include "widgets/editor/ValidationPanel.h"
#include "widgets/scene/MazeView.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMimeData>
#include <QScrollBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <fstream>
#include <sstream>

using namespace qnav;

namespace {
/// A maze with nothing but a valid start and exit, far from where the tests draw.
Maze blankMaze() {
    Maze maze;
    maze.name = "Test";
    maze.start = {{-3.0, -3.0}, 90.0};
    maze.exit = {{3.0, 3.0}, {3.5, 3.5}};
    return maze;
}
bool near(const Vec2& a, const Vec2& b) {
    return (a - b).norm() < 1e-9;
}
Vec2 size(const Maze& maze) {
    Vec2 low, high;
    maze.bounds(low, high);
    return high - low;
}
/// Types `text` into a spin box as a user does: the number selected, the digits, Enter.
void typeInto(QAbstractSpinBox* spin, const QString& text) {
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, text);
    QTest::keyClick(spin, Qt::Key_Return);
}
}  // namespace

class MazeEditorTest : public QObject {
    Q_OBJECT
  private:
    std::unique_ptr<MainWindow> window_;
    MazeEditor* editor_ = nullptr;
    MazeView* view_ = nullptr;
    MazeDocument* doc_ = nullptr;

    /// The viewport pixel of a world point, mapped at the moment of use.
    QPoint at(double xM, double yM) const { return view_->mapFromScene(QPointF(xM, yM)); }
    QWidget* viewport() const { return view_->viewport(); }
    void press(double x, double y, Qt::KeyboardModifiers m = {}) {
        QTest::mousePress(viewport(), Qt::LeftButton, m, at(x, y));
    }
    void move(double x, double y) { QTest::mouseMove(viewport(), at(x, y)); }
    void release(double x, double y, Qt::KeyboardModifiers m = {}) {
        QTest::mouseRelease(viewport(), Qt::LeftButton, m, at(x, y));
    }
    void click(double x, double y, Qt::KeyboardModifiers m = {}) {
        QTest::mouseClick(viewport(), Qt::LeftButton, m, at(x, y));
    }
    void drag(double x0, double y0, double x1, double y1) {
        press(x0, y0);
        move((x0 + x1) / 2, (y0 + y1) / 2);
        move(x1, y1);
        release(x1, y1);
    }
    void startWith(const Maze& maze, EditorTools::Tool tool) {
        doc_->resetTo(maze, QString());
        editor_->tools()->setTool(tool);
    }

    /// The File > Open recent entry for `path`, or null.
    QAction* recentEntry(const QString& path) const {
        for (QMenu* menu : window_->menuBar()->findChildren<QMenu*>())
            if (menu->title() == "Open &recent")
                for (QAction* action : menu->actions())
                    if (action->toolTip() == QFileInfo(path).absoluteFilePath())
                        return action;
        return nullptr;
    }
    /// Drops `path` onto the maze view as a file manager would: the window system hands the
    /// drag to the innermost widget under the cursor that accepts drops, enter first.
    void dropFile(const QString& path) {
        const QPoint overMaze = viewport()->mapTo(window_.get(), viewport()->rect().center());
        QWidget* target = window_->childAt(overMaze);
        while (target && !target->isWindow() && !target->acceptDrops())
            target = target->parentWidget();
        QCOMPARE(target, static_cast<QWidget*>(window_.get()));  // the view lets it through
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(path)});
        QDragEnterEvent enter(overMaze, Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(target, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(overMaze, Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(target, &drop);
        QVERIFY(drop.isAccepted());
        QCoreApplication::processEvents();  // the file opens after the drop
    }

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);  // recent files go to a test settings file
        QSettings().clear();
    }
    void init() {
        window_ = std::make_unique<MainWindow>();
        window_->resize(1400, 900);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        editor_ = window_->findChild<MazeEditor*>("mazeEditor");
        QVERIFY(editor_);
        doc_ = editor_->document();
        view_ = window_->mazeView();
        doc_->resetTo(blankMaze(), QString());
        editor_->setEditMode(true);
        // A fixed scale, so that picking tolerances are predictable: 100 px per metre.
        view_->resetTransform();
        view_->scale(100, -100);
        view_->centerOn(0, 0);
    }
    void cleanup() {
        editor_->document()->undoStack()->setClean();  // no "unsaved changes" prompt on close
        window_.reset();
    }

    void wallDragMakesOneSegment() {
        startWith(blankMaze(), EditorTools::Tool::Wall);
        drag(0, 0, 1, 0);
        QCOMPARE(doc_->maze().walls.size(), std::size_t(1));
        QVERIFY(near(doc_->maze().walls[0].fromM, {0, 0}));
        QVERIFY(near(doc_->maze().walls[0].toM, {1, 0}));
        QCOMPARE(doc_->undoStack()->count(), 1);
        QCOMPARE(doc_->undoStack()->text(0), QString("Add wall"));
    }

    void clicksMakeAPolylineThatEscEnds() {
        startWith(blankMaze(), EditorTools::Tool::Wall);
        click(0, 0);
        click(1, 0);
        click(1, 1);
        QTest::keyClick(viewport(), Qt::Key_Escape);
        click(2, 2);  // a new polyline starts: no wall yet
        QCOMPARE(doc_->maze().walls.size(), std::size_t(2));
        QVERIFY(near(doc_->maze().walls[1].fromM, {1, 0}));
        QVERIFY(near(doc_->maze().walls[1].toM, {1, 1}));
        // Double-click ends the polyline too.
        click(2, 1);
        QTest::mouseDClick(viewport(), Qt::LeftButton, {}, at(2, 1));
        click(0, 2);
        QCOMPARE(doc_->maze().walls.size(), std::size_t(3));
    }

    void shiftSnapsTheAngleAndPointsSnapToTheGrid() {
        startWith(blankMaze(), EditorTools::Tool::Wall);
        click(0.01, -0.02);  // snaps to (0, 0)
        click(1.0, 0.12, Qt::ShiftModifier);
        const Wall& wall = doc_->maze().walls.at(0);
        QVERIFY(near(wall.fromM, {0, 0}));
        const Vec2 d = wall.toM - wall.fromM;
        const double angleDeg = radToDeg(std::atan2(d.y(), d.x()));
        QVERIFY2(std::abs(angleDeg - 15.0 * std::round(angleDeg / 15.0)) < 1e-9,
                 qPrintable(QString::number(angleDeg)));
    }

    void boxConeStartAndExitTools() {
        startWith(blankMaze(), EditorTools::Tool::Box);
        drag(0, 0, 0.4, 0.3);
        QCOMPARE(doc_->maze().boxes.size(), std::size_t(1));
        QVERIFY(near(doc_->maze().boxes[0].centerM, {0.2, 0.15}));
        QVERIFY(near(doc_->maze().boxes[0].sizeM, {0.4, 0.3}));
        QCOMPARE(doc_->undoStack()->text(0), QString("Add box"));

        editor_->tools()->setTool(EditorTools::Tool::Cone);
        click(1, 1);
        editor_->tools()->setConeRadiusM(0.2);
        click(1.5, 1);
        QCOMPARE(doc_->maze().cones.size(), std::size_t(2));
        QCOMPARE(doc_->maze().cones[0].radiusM, 0.12);
        QCOMPARE(doc_->maze().cones[1].radiusM, 0.2);

        editor_->tools()->setTool(EditorTools::Tool::Start);
        drag(-1, -1, -1, 0);
        QVERIFY(near(doc_->maze().start.positionM, {-1, -1}));
        QCOMPARE(doc_->maze().start.headingDeg, 90.0);
        QCOMPARE(doc_->undoStack()->text(doc_->undoStack()->count() - 1),
                 QString("Set start pose"));

        editor_->tools()->setTool(EditorTools::Tool::Exit);
        drag(2, 0, 1.5, 1);
        QVERIFY(near(doc_->maze().exit.minM, {1.5, 0}));
        QVERIFY(near(doc_->maze().exit.maxM, {2, 1}));
        QCOMPARE(doc_->undoStack()->count(), 5);
    }

    void aDragIsOneUndoEntryAndADragBackIsNone() {
        Maze maze = blankMaze();
        maze.cones.push_back({{0, 0}, 0.12});
        startWith(maze, EditorTools::Tool::Select);
        press(0, 0);
        move(0.2, 0);
        move(0.35, 0.1);
        move(0.5, 0);
        release(0.5, 0);
        QVERIFY(near(doc_->maze().cones[0].centerM, {0.5, 0}));
        QCOMPARE(doc_->undoStack()->count(), 1);
        QCOMPARE(doc_->undoStack()->text(0), QString("Move cone"));
        doc_->undoStack()->undo();
        QVERIFY(near(doc_->maze().cones[0].centerM, {0, 0}));
        doc_->undoStack()->redo();
        // Dragged away and back: no entry.
        press(0.5, 0);
        move(0.8, 0.2);
        move(0.5, 0);
        release(0.5, 0);
        QCOMPARE(doc_->undoStack()->count(), 1);
    }

    void rubberBandShiftClickDeleteDuplicateNudge() {
        Maze maze = blankMaze();
        for (int i = 0; i < 3; ++i)
            maze.cones.push_back({{0.5 * i, 0}, 0.12});
        maze.walls.push_back({{0, 1}, {1, 1}});
        startWith(maze, EditorTools::Tool::Select);
        drag(-0.4, -0.4, 1.4, 0.4);  // rubber band over the cones only
        QCOMPARE(doc_->selection().size(), std::size_t(3));
        QTest::keyClick(viewport(), Qt::Key_Right);
        QVERIFY(near(doc_->maze().cones[2].centerM, {1.05, 0}));
        QCOMPARE(doc_->undoStack()->text(0), QString("Move 3 cones"));
        QTest::keyClick(viewport(), Qt::Key_D, Qt::ControlModifier);
        QCOMPARE(doc_->maze().cones.size(), std::size_t(6));
        QCOMPARE(doc_->undoStack()->text(1), QString("Duplicate 3 cones"));
        doc_->undoStack()->undo();
        // Click one cone, Shift-click another: two cones.
        click(0.05, 0);
        QCOMPARE(doc_->selection(), (MazeSelection{{MazeItemRef::Kind::Cone, 0}}));
        click(1.05, 0, Qt::ShiftModifier);
        QCOMPARE(doc_->selection().size(), std::size_t(2));
        QTest::keyClick(viewport(), Qt::Key_Delete);
        QCOMPARE(doc_->undoStack()->text(1), QString("Delete 2 cones"));
        QCOMPARE(doc_->maze().cones.size(), std::size_t(1));
        doc_->undoStack()->undo();
        Maze moved = maze;
        for (auto& c : moved.cones)
            c.centerM.x() += 0.05;
        QCOMPARE(doc_->maze(), moved);
    }

    void saveLoadRoundTripAndDirtyTitle() {
        QTemporaryDir dir;
        startWith(blankMaze(), EditorTools::Tool::Cone);
        QVERIFY(!window_->isWindowModified());
        click(0, 0);
        QVERIFY(doc_->isDirty());
        QVERIFY(window_->isWindowModified());
        QVERIFY(window_->windowTitle().contains("[*]"));
        const QString path = dir.filePath("edited.json");
        QString error;
        QVERIFY2(editor_->saveMazeAs(path, &error), qPrintable(error));
        QVERIFY(!doc_->isDirty());
        QVERIFY(!window_->isWindowModified());
        const Maze saved = doc_->maze();
        MazeDocument other;
        QVERIFY(other.load(path, &error));
        QCOMPARE(other.maze(), saved);
        QCOMPARE(other.path(), path);
        QVERIFY(!other.load(dir.filePath("missing.json"), &error));
        QVERIFY(!error.isEmpty());
    }

    void bundledMazesAreTemplatesAndCtrlSSavesTheMazeInEditMode() {
        const QString bundled = QString(QNAV_MAZE_DIR) + "/spiral.json";
        const QByteArray original = testing::fileBytes(bundled);
        QVERIFY(window_->files()->openMaze(bundled, nullptr, OnFailure::Quiet));
        editor_->setEditMode(true);
        QCOMPARE(doc_->path(), bundled);
        // Save as starts in the user's documents (home when there are none), named after the
        // maze, never over the template.
        const QString proposed = editor_->proposedSavePath();
        QVERIFY2(!proposed.startsWith(QString(QNAV_MAZE_DIR)), qPrintable(proposed));
        QVERIFY2(proposed.startsWith(SessionFiles::saveFolder() + "/"), qPrintable(proposed));
        QVERIFY(proposed.endsWith(".json"));
        editor_->tools()->setTool(EditorTools::Tool::Cone);
        click(0.5, 0.5);
        QString error;
        QVERIFY(!editor_->saveMazeAs(bundled, &error));
        QVERIFY2(error.contains("template"), qPrintable(error));
        QCOMPARE(testing::fileBytes(bundled), original);

        // Ctrl+S in edit mode is Save maze (which for a template asks where: the dialog is
        // answered with a path of the test's); in run mode it is Save experiment.
        QTemporaryDir dir;
        const QString copy = dir.filePath("Spiral paper Fig 1.json");  // the maze's name
        bool asked = false;
        QTimer answer;
        QObject::connect(&answer, &QTimer::timeout, [&] {
            if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
                asked = true;
                answer.stop();
                QVERIFY(dialog->selectedFiles().value(0).endsWith("Spiral paper Fig 1.json"));
                dialog->setDirectory(QFileInfo(copy).absolutePath());  // not the real documents
                static_cast<QDialog*>(dialog)->accept();
            }
        });
        answer.start(50);
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get()));
        QVERIFY(editor_->saveMazeAction()->shortcuts().contains(QKeySequence::Save));
        QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
        QVERIFY2(asked, "Ctrl+S in edit mode did not ask where to save the template's copy");
        QVERIFY2(QFileInfo::exists(copy),
                 qPrintable("Ctrl+S in edit mode did not save the maze: " + doc_->path()));
        QCOMPARE(doc_->path(), copy);
        QVERIFY(!doc_->isDirty());
        QCOMPARE(testing::fileBytes(bundled), original);
    }

    void theMazeHasANameThatFollowsImportsAndRenames() {
        auto* name = window_->findChild<QLineEdit*>("mazeName");
        QVERIFY(name);
        editor_->setEditMode(true);
        QString error;
        QVERIFY2(editor_->importMaze(QString(QNAV_TEST_DATA_DIR) + "/micromouse/odd-7x5.txt",
                                     MazeImportOptions{}, &error),
                 qPrintable(error));
        QCOMPARE(name->text(), QString("odd-7x5"));
        QVERIFY(window_->windowTitle().contains("odd-7x5"));
        name->setText("Lesson 3 maze");
        emit name->editingFinished();
        QCOMPARE(doc_->maze().name, std::string("Lesson 3 maze"));
        QVERIFY(window_->windowTitle().contains("Lesson 3 maze"));
        doc_->undoStack()->undo();  // a rename is an edit like any other
        QCOMPARE(name->text(), QString("odd-7x5"));
        doc_->undoStack()->redo();
        editor_->setEditMode(false);  // the run takes the renamed maze and its title
        QCOMPARE(window_->controller()->maze().name, std::string("Lesson 3 maze"));
        QVERIFY(window_->windowTitle().contains("Lesson 3 maze"));
    }

    void handDrawnSpiralUndoesToEmptyAndRedoesToTheSameBytes() {
        QTemporaryDir dir;
        Maze empty;
        empty.name = "Hand-drawn spiral";
        startWith(empty, EditorTools::Tool::Wall);
        // Two polylines: the inner spiral arm and the outer loop.
        for (auto [x, y] : std::vector<std::pair<double, double>>{
                 {-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-1.5, 0.5}, {-1.5, -1.5}, {1.5, -1.5}})
            click(x, y);
        QTest::keyClick(viewport(), Qt::Key_Escape);
        for (auto [x, y] : std::vector<std::pair<double, double>>{{-0.5, -0.5}, {-0.5, 0}})
            click(x, y);
        QTest::mouseDClick(viewport(), Qt::LeftButton, {}, at(-0.5, 0));
        editor_->tools()->setTool(EditorTools::Tool::Start);
        drag(0, 0, 0.4, 0);
        editor_->tools()->setTool(EditorTools::Tool::Exit);
        drag(1.5, -1.5, 2.0, -0.5);
        QCOMPARE(doc_->maze().walls.size(), std::size_t(6));
        const QString path = dir.filePath("spiral.json");
        QVERIFY(editor_->saveMazeAs(path));
        std::ifstream in(path.toStdString());
        std::stringstream bytes;
        bytes << in.rdbuf();
        QCOMPARE(bytes.str(), mazeToJson(doc_->maze()));

        // Reopened in another window, the saved maze is the drawn one, and it runs.
        {
            MainWindow other;
            QString error;
            QVERIFY2(other.files()->openMaze(path, &error, OnFailure::Quiet), qPrintable(error));
            QCOMPARE(other.controller()->simulation().maze(), doc_->maze());
            const Vec2 startM = other.controller()->simulation().robotPose().positionM;
            other.controller()->runSteps(40);
            QCOMPARE(other.controller()->simulation().history().size(), std::size_t(40));
            QVERIFY((other.controller()->simulation().robotPose().positionM - startM).norm() >
                    0.05);
        }

        QUndoStack* stack = doc_->undoStack();
        QCOMPARE(stack->count(), 8);
        while (stack->canUndo())
            stack->undo();
        QCOMPARE(doc_->maze(), empty);
        while (stack->canRedo())
            stack->redo();
        QCOMPARE(mazeToJson(doc_->maze()), bytes.str());
        QVERIFY(!doc_->isDirty());
        // Saved again after the round trip: the same bytes on disk.
        const QString again = dir.filePath("spiral-again.json");
        QVERIFY(editor_->saveMazeAs(again));
        std::ifstream inAgain(again.toStdString());
        std::stringstream bytesAgain;
        bytesAgain << inAgain.rdbuf();
        QCOMPARE(bytesAgain.str(), bytes.str());
    }

    void importingASampleIsOneUndoableReplacementWithNoFileName() {
        const QString sample =
            QStringLiteral(QNAV_TEST_DATA_DIR "/micromouse/training-no-marks-16x16.txt");
        const Maze before = doc_->maze();
        const int entries = doc_->undoStack()->count();
        MazeImportOptions options;
        options.cellMm = 450.0;
        QString error;
        QVERIFY2(editor_->importMaze(sample, options, &error), qPrintable(error));
        QVERIFY(editor_->isEditing());
        QVERIFY(doc_->path().isEmpty());  // Save asks where: never over the source file
        QVERIFY(doc_->isDirty());
        QCOMPARE(doc_->undoStack()->count(), entries + 1);
        QVERIFY(doc_->undoStack()->text(entries).contains("training-no-marks-16x16.txt"));
        // The same maze as `qnav-cli convert --cell-mm 450` makes: the core importer's.
        const Result<Maze> direct = importMazeFile(sample.toStdString(), options);
        QVERIFY(direct.ok());
        QCOMPARE(doc_->maze(), *direct.value);
        QCOMPARE(size(doc_->maze()).x(), 16 * 0.45);  // a 16 x 16 field around its 8 x 8 maze
        doc_->undoStack()->undo();
        QCOMPARE(doc_->maze(), before);
    }

    void droppingAMicromouseFileImportsItWithTheChosenCellSize() {
        const QString sample =
            QStringLiteral(QNAV_TEST_DATA_DIR "/micromouse/closed-corner-no-marks-16x16.txt");
        QString asked;
        editor_->setImportOptionsPrompt([&asked](const QString& path) {
            asked = path;
            MazeImportOptions options;
            options.cellMm = 700.0;
            return std::optional<MazeImportOptions>(options);
        });
        const int entries = doc_->undoStack()->count();
        dropFile(sample);
        QCOMPARE(asked, sample);
        QCOMPARE(doc_->undoStack()->count(), entries + 1);
        MazeImportOptions options;
        options.cellMm = 700.0;
        QCOMPARE(doc_->maze(), *importMazeFile(sample.toStdString(), options).value);
        // Cancelling the size choice imports nothing.
        editor_->setImportOptionsPrompt(
            [](const QString&) { return std::optional<MazeImportOptions>(); });
        dropFile(QStringLiteral(QNAV_TEST_DATA_DIR "/micromouse/half-size-32x32.txt"));
        QCOMPARE(doc_->undoStack()->count(), entries + 1);
    }

    void aFileThatDoesNotImportChangesNothing() {
        QTemporaryDir dir;
        const QString bad = dir.filePath("short.maz");
        {
            QFile file(bad);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("not 256 bytes");
        }
        const Maze before = doc_->maze();
        const int entries = doc_->undoStack()->count();
        QString error;
        QVERIFY(!editor_->importMaze(bad, MazeImportOptions{}, &error));
        QVERIFY2(error.contains(bad), qPrintable(error));
        QVERIFY2(error.contains("256"), qPrintable(error));
        QCOMPARE(doc_->maze(), before);
        QCOMPARE(doc_->undoStack()->count(), entries);
    }

    void theImportDialogOffersTheSizeChoiceOfTheFormat() {
        {
            ImportDialog dialog("/some/where/maze.txt");
            auto* cell = dialog.findChild<QDoubleSpinBox*>();
            QVERIFY(cell);
            QCOMPARE(cell->value(), kDefaultImportCellMm);
            cell->setValue(600.0);
            const MazeImportOptions options = dialog.options();
            QCOMPARE(options.format, std::optional<MazeFileFormat>(MazeFileFormat::MicromouseText));
            QCOMPARE(options.cellMm, 600.0);
        }
        {
            ImportDialog dialog("/some/where/office.map");
            dialog.show();
            const MazeImportOptions options = dialog.options();
            QCOMPARE(options.format, std::optional<MazeFileFormat>(MazeFileFormat::AriaMap));
            QCOMPARE(options.scale, 1.0);
            // The ARIA scale shows, the grid cell size does not.
            const auto spins = dialog.findChildren<QDoubleSpinBox*>();
            QCOMPARE(spins.size(), 2);
            QVERIFY(!spins[0]->isVisible());
            QVERIFY(spins[1]->isVisible());
        }
    }

    void gridMazesValidateWithAReachableExit() {
        for (std::uint64_t seed : {1, 2, 3, 7, 42, 1234}) {
            GridMazeSpec spec;
            spec.seed = seed;
            spec.rows = 3 + static_cast<int>(seed % 3);
            spec.columns = 4;
            const Maze maze = makeGridMaze(spec);
            const auto issues = validateMaze(maze);
            QVERIFY2(issues.empty(),
                     qPrintable(QString::fromStdString(formatIssues("grid", issues))));
        }
        GridMazeSpec a, b;
        b.seed = 2;
        QVERIFY(!(makeGridMaze(a).walls == makeGridMaze(b).walls));
    }

    void validationListsAStartInAWallAndClickSelectsIt() {
        Maze maze = blankMaze();
        maze.walls.push_back({{5, 5}, {6, 5}});
        maze.walls.push_back({{-4, -3}, {-2, -3}});  // through the start
        startWith(maze, EditorTools::Tool::Select);
        QListWidget* list = editor_->validationPanel()->list();
        QListWidgetItem* wallIssue = nullptr;
        for (int row = 0; row < list->count(); ++row)
            if (list->item(row)->text().startsWith("Error") &&
                list->item(row)->data(Qt::UserRole).toString() == "/walls/1")
                wallIssue = list->item(row);
        QVERIFY(wallIssue);
        QVERIFY(window_->controller()->runBlocker().startsWith("the maze has"));
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                          list->visualItemRect(wallIssue).center());
        QCOMPARE(doc_->selection(), (MazeSelection{{MazeItemRef::Kind::Wall, 1}}));
        doc_->undoStack()->push(new DeleteItemsCommand(doc_, doc_->selection()));
        QVERIFY(window_->controller()->runBlocker().isEmpty());
    }

    void validationListsANeededNarrowPassageAndClickSelectsBothWalls() {
        // A closed room split by a wall whose 500 mm doorway is the only way to the exit.
        Maze maze = blankMaze();
        maze.start = {{0.0, 0.0}, 90.0};
        maze.exit = {{1.0, 1.0}, {1.8, 1.8}};
        maze.walls = {{{-2, -2}, {2, -2}}, {{2, -2}, {2, 2}},         {{2, 2}, {-2, 2}},
                      {{-2, 2}, {-2, -2}}, {{0.8, -2}, {0.8, -0.25}}, {{0.8, 0.25}, {0.8, 2}}};
        startWith(maze, EditorTools::Tool::Select);
        QListWidget* list = editor_->validationPanel()->list();
        auto passageItem = [list]() -> QListWidgetItem* {
            for (int row = 0; row < list->count(); ++row)
                if (list->item(row)->text().startsWith("Warning: wall 5: the passage between "
                                                       "wall 5 and wall 6"))
                    return list->item(row);
            return nullptr;
        };
        QListWidgetItem* passage = passageItem();
        QVERIFY(passage);
        QVERIFY(passage->text().contains("500 mm wide"));
        QVERIFY(window_->controller()->runBlocker().isEmpty());  // a warning does not block
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                          list->visualItemRect(passage).center());
        QCOMPARE(doc_->selection(),
                 (MazeSelection{{MazeItemRef::Kind::Wall, 4}, {MazeItemRef::Kind::Wall, 5}}));
        // It follows the protection distance of the run: none without the protective move.
        SimulationParams params = window_->controller()->params();
        params.protection = false;
        window_->controller()->setParams(params);
        QVERIFY(!passageItem());
        params.protection = true;
        window_->controller()->setParams(params);
        QVERIFY(passageItem());
    }

    void leavingEditModeKeepsTheQTable() {
        SimulationController* controller = window_->controller();
        editor_->setEditMode(false);
        controller->setMaze(testing::bundledMaze(), "spiral.json");
        controller->runSteps(200);
        const QTable learned = controller->simulation().qTable();
        const double tau = controller->simulation().tau();
        editor_->setEditMode(true);
        QCOMPARE(doc_->maze(), controller->maze());
        editor_->tools()->setTool(EditorTools::Tool::Cone);
        click(3, 3);
        editor_->setEditMode(false);
        QCOMPARE(controller->maze(), doc_->maze());
        QCOMPARE(controller->simulation().qTable().values(), learned.values());
        QCOMPARE(controller->simulation().tau(), tau);
        // Undo history survives the hand-over.
        QCOMPARE(doc_->undoStack()->count(), 1);
    }

    void openingOverUnsavedEditsAsksAndCancelKeepsThem() {
        QTemporaryDir dir;
        const QString otherPath = dir.filePath("other.json");
        const QString droppedPath = dir.filePath("dropped.json");
        Maze other = blankMaze();
        other.name = "Other";
        other.cones.push_back({{1.0, 1.0}, 0.12});
        saveMazeFile(other, otherPath.toStdString());
        Maze dropped = other;
        dropped.name = "Dropped";
        saveMazeFile(dropped, droppedPath.toStdString());
        int asked = 0;
        QMessageBox::StandardButton answer = QMessageBox::Cancel;
        editor_->setUnsavedChangesPrompt([&] {
            ++asked;
            return answer;
        });
        // A clean document opens without a question; the file joins Open recent.
        QVERIFY(window_->files()->openMaze(otherPath, nullptr, OnFailure::Quiet));
        QCOMPARE(asked, 0);
        QCOMPARE(doc_->maze(), other);
        QAction* recent = recentEntry(otherPath);
        QVERIFY(recent);

        startWith(blankMaze(), EditorTools::Tool::Cone);
        click(-1, -1);
        QVERIFY(doc_->isDirty());
        const Maze edited = doc_->maze();
        const Maze running = window_->controller()->maze();
        auto expectNothingLost = [&] {
            QCOMPARE(doc_->maze(), edited);
            QVERIFY(doc_->isDirty());
            QCOMPARE(doc_->undoStack()->count(), 1);
            QCOMPARE(window_->controller()->maze(), running);
        };
        recent->trigger();
        QCOMPARE(asked, 1);
        expectNothingLost();
        dropFile(droppedPath);
        QCOMPARE(asked, 2);
        expectNothingLost();
        QVERIFY(!window_->files()->confirmReplaceMaze());  // what experiments and scenarios ask
        QCOMPARE(asked, 3);
        expectNothingLost();

        // Discard with a file that cannot be opened: still nothing lost, and a message says why.
        answer = QMessageBox::Discard;
        QString error;
        QVERIFY(
            !window_->files()->openMaze(dir.filePath("missing.json"), &error, OnFailure::Quiet));
        QVERIFY(error.contains("missing.json"));
        expectNothingLost();

        dropFile(droppedPath);
        QCOMPARE(asked, 4);
        QCOMPARE(doc_->maze(), dropped);
        QVERIFY(!doc_->isDirty());
        QCOMPARE(doc_->undoStack()->count(), 0);
        QCOMPARE(window_->controller()->maze(), dropped);
        click(-1, -1);
        recentEntry(otherPath)->trigger();
        QCOMPARE(asked, 5);
        QCOMPARE(doc_->maze(), other);
        QCOMPARE(doc_->undoStack()->count(), 0);
    }

    void middleButtonPansWithEveryToolAndEditsNothing() {
        Maze maze = blankMaze();
        maze.walls.push_back({{0, 0}, {1, 0}});
        maze.cones.push_back({{0.5, 1.0}, 0.12});
        using Tool = EditorTools::Tool;
        for (const Tool tool :
             {Tool::Select, Tool::Wall, Tool::Box, Tool::Cone, Tool::Start, Tool::Exit}) {
            startWith(maze, tool);
            view_->centerOn(0, 0);
            const QPoint h0(view_->horizontalScrollBar()->value(),
                            view_->verticalScrollBar()->value());
            // Pressed on the wall: a left drag there would move it (Select) or draw (the others).
            const QPoint from = at(0.5, 0);
            const QPoint to = from + QPoint(-180, 120);
            QTest::mousePress(viewport(), Qt::MiddleButton, {}, from);
            for (int step = 1; step <= 4; ++step) {
                const QPoint p = from + (to - from) * step / 4;
                QMouseEvent moved(QEvent::MouseMove, p, viewport()->mapToGlobal(p), Qt::NoButton,
                                  Qt::MiddleButton, {});
                QApplication::sendEvent(viewport(), &moved);
            }
            QTest::mouseRelease(viewport(), Qt::MiddleButton, {}, to);
            const QPoint h1(view_->horizontalScrollBar()->value(),
                            view_->verticalScrollBar()->value());
            QCOMPARE(h1 - h0, QPoint(180, -120));  // the scene followed the cursor
            const QPointF grabbed = view_->mapToScene(to);
            QVERIFY2(std::abs(grabbed.x() - 0.5) < 0.02 && std::abs(grabbed.y()) < 0.02,
                     qPrintable(QString("%1, %2").arg(grabbed.x()).arg(grabbed.y())));
            QCOMPARE(doc_->maze(), maze);
            QCOMPARE(doc_->undoStack()->count(), 0);
            QVERIFY(doc_->selection().empty());
            // The left button still edits afterwards.
            if (tool == Tool::Cone) {
                click(-1, -1);
                QCOMPARE(doc_->maze().cones.size(), std::size_t(2));
            }
        }
    }

    void propertyPanelFieldsEditTheItemAsOneUndoEntryEach() {
        Maze maze = blankMaze();
        maze.walls.push_back({{0, 0}, {1, 0}});
        maze.boxes.push_back({{1, 1}, {0.4, 0.3}, 0.0});
        startWith(maze, EditorTools::Tool::Select);
        auto* panel = window_->findChild<PropertyPanel*>();
        QVERIFY(panel);
        auto field = [panel](const char* name) {
            return panel->findChild<QDoubleSpinBox*>(QString("property_") + name);
        };
        QUndoStack* stack = doc_->undoStack();

        doc_->setSelection({{MazeItemRef::Kind::Wall, 0}});
        QDoubleSpinBox* toX = field("to_x");
        QVERIFY(toX);
        QCOMPARE(toX->value(), 1000.0);  // shown in millimetres
        QCOMPARE(toX->suffix(), QString(" mm"));
        typeInto(toX, "1250");
        QVERIFY(near(doc_->maze().walls[0].toM, {1.25, 0}));
        QVERIFY(near(doc_->maze().walls[0].fromM, {0, 0}));
        QCOMPARE(stack->count(), 1);

        doc_->setSelection({{MazeItemRef::Kind::Box, 0}});
        QDoubleSpinBox* angle = field("angle");
        QVERIFY(angle);
        angle->setFocus();
        QTest::keyClick(angle, Qt::Key_Up);  // 15 degrees a step
        QTest::keyClick(angle, Qt::Key_Up);
        QCOMPARE(doc_->maze().boxes[0].angleDeg, 30.0);
        QCOMPARE(stack->count(), 2);  // the two steps of one field merge
        typeInto(field("width"), "500");
        QVERIFY(near(doc_->maze().boxes[0].sizeM, {0.5, 0.3}));
        QCOMPARE(stack->count(), 3);

        doc_->setSelection({{MazeItemRef::Kind::Start, 0}});
        typeInto(field("heading"), "45");
        QCOMPARE(doc_->maze().start.headingDeg, 45.0);
        QCOMPARE(stack->count(), 4);
        // The fields follow an undo.
        stack->undo();
        QCOMPARE(doc_->maze().start.headingDeg, 90.0);
        QCOMPARE(field("heading")->value(), 90.0);
        stack->undo();
        stack->undo();
        stack->undo();
        QCOMPARE(doc_->maze(), maze);
    }

    void everyTemplateMakesAValidMazeWithItsOptions() {
        TemplateDialog dialog(window_.get());
        auto* kind = dialog.findChild<QComboBox*>("templateKind");
        QVERIFY(kind);
        auto setMm = [&dialog](const char* name, double mm) {
            auto* spin = dialog.findChild<QDoubleSpinBox*>(name);
            QVERIFY2(spin, name);
            spin->setValue(mm);
        };
        auto setCount = [&dialog](const char* name, int n) {
            auto* spin = dialog.findChild<QSpinBox*>(name);
            QVERIFY2(spin, name);
            spin->setValue(n);
        };
        auto expectValid = [](const Maze& maze) {
            const auto issues = validateMaze(maze);
            QVERIFY2(issues.empty(),
                     qPrintable(QString::fromStdString(formatIssues(maze.name, issues))));
        };

        kind->setCurrentIndex(0);
        setMm("roomWidth", 5000);
        setMm("roomHeight", 3000);
        setMm("roomDoor", 900);
        const Maze room = dialog.maze();
        expectValid(room);
        QVERIFY(room.boxes.empty() && room.cones.empty());
        QVERIFY(std::abs(size(room).x() - 5.0) < 0.6 && std::abs(size(room).y() - 3.0) < 0.6);
        QCOMPARE(dialog.templateName(), QString("Empty room"));

        kind->setCurrentIndex(1);
        setCount("spiralTurns", 3);
        setMm("spiralWidth", 1200);
        dialog.findChild<QCheckBox*>("spiralClockwise")->setChecked(true);
        const Maze spiral = dialog.maze();
        expectValid(spiral);
        SpiralSpec expected;
        expected.segments = 12;
        expected.corridorWidthM = 1.2;
        expected.clockwise = true;
        QCOMPARE(spiral, makeSpiral(expected));
        QCOMPARE(spiral.walls.size(), std::size_t(12));
        dialog.findChild<QComboBox*>("spiralStyle")->setCurrentIndex(1);
        const Maze fieldTest = dialog.maze();
        expectValid(fieldTest);
        QVERIFY(fieldTest.walls.empty());
        QVERIFY(!fieldTest.cones.empty() && !fieldTest.boxes.empty());
        // A 450 mm corridor runs but is warned about: narrower than the robot plus protection.
        dialog.findChild<QComboBox*>("spiralStyle")->setCurrentIndex(0);
        setMm("spiralWidth", 450);
        const auto narrow = validateMaze(dialog.maze());
        QVERIFY(!narrow.empty());
        QVERIFY(!hasErrors(narrow));

        kind->setCurrentIndex(2);
        setCount("corridorTurns", 2);
        setMm("corridorLeg", 2000);
        setMm("corridorWidth", 1000);
        const Maze corridor = dialog.maze();
        expectValid(corridor);
        // Three 2 m legs, left then right: 4 m along x, 2 m along y, plus the walls' width.
        QVERIFY(std::abs(size(corridor).x() - 5.0) < 0.6 &&
                std::abs(size(corridor).y() - 3.0) < 0.6);

        kind->setCurrentIndex(3);
        setCount("gridSeed", 7);
        setCount("gridRows", 3);
        setCount("gridColumns", 4);
        setMm("gridCell", 800);
        const Maze grid = dialog.maze();
        expectValid(grid);
        GridMazeSpec spec;
        spec.seed = 7;
        spec.rows = 3;
        spec.columns = 4;
        spec.cellSizeM = 0.8;
        QCOMPARE(grid, makeGridMaze(spec));
        // The walls fill 4 x 3 cells of 800 mm; the exit lies beyond the right wall.
        Maze wallsOnly = grid;
        wallsOnly.exit = {};
        wallsOnly.start = {grid.walls.front().fromM, 0.0};
        QVERIFY(std::abs(size(wallsOnly).x() - 3.2) < 1e-9 &&
                std::abs(size(wallsOnly).y() - 2.4) < 1e-9);
        QVERIFY(grid.exit.minM.x() >= 3.2 - 1e-9);
        setCount("gridSeed", 8);
        QVERIFY(!(dialog.maze().walls == grid.walls));
    }

    void editModeGivesTheRunDocksRoomBackWhenItEnds() {
        QDockWidget* qTable = window_->findChild<QDockWidget*>("qTableDock");
        QDockWidget* problems = window_->findChild<QDockWidget*>("mazeProblemsDock");
        QVERIFY(qTable && problems);
        QVERIFY(!qTable->isVisible());  // init() entered edit mode
        QVERIFY(problems->isVisible());
        editor_->setEditMode(false);
        QVERIFY(qTable->isVisible());
        QVERIFY(!problems->isVisible());
        qTable->hide();  // closed by the user: stays closed after another edit
        editor_->setEditMode(true);
        editor_->setEditMode(false);
        QVERIFY(!qTable->isVisible());
    }

    /// With QNAV_EDITOR_SCREENSHOT_DIR set, saves pictures of the editor with each tool in use
    /// (docs/editor-*.png): the spiral drawn wall by wall, then boxes, cones, the start, the exit
    /// and a problem, each picture taken in the middle of its gesture.
    void screenshotsWhenAsked() {
        const QString dir = qEnvironmentVariable("QNAV_EDITOR_SCREENSHOT_DIR");
        if (dir.isEmpty())
            QSKIP("set QNAV_EDITOR_SCREENSHOT_DIR to take screenshots");
        window_->resize(1600, 1000);
        auto shot = [&dir, this](const char* name) {
            QApplication::processEvents();
            QVERIFY(window_->grab().save(dir + "/" + name));
        };
        using Kind = MazeItemRef::Kind;
        using Tool = EditorTools::Tool;
        // Fitted to the whole spiral, then started on its start and exit alone.
        const Maze spiral = makeSpiral({});
        doc_->resetTo(spiral, QString());
        QApplication::processEvents();
        view_->fitToMaze();
        const QPointF centre = view_->mapToScene(viewport()->rect().center());
        Maze drawing = spiral;
        drawing.walls.clear();
        doc_->resetTo(drawing, QString());
        view_->centerOn(centre);
        const auto& w = spiral.walls;

        editor_->tools()->setTool(Tool::Wall);
        click(w[0].fromM.x(), w[0].fromM.y());
        for (std::size_t k = 0; k + 1 < w.size(); ++k)
            click(w[k].toM.x(), w[k].toM.y());
        const Vec2 partWay = w.back().fromM + 0.6 * (w.back().toM - w.back().fromM);
        move(partWay.x(), partWay.y());
        shot("editor-wall.png");
        click(w.back().toM.x(), w.back().toM.y());
        QTest::keyClick(viewport(), Qt::Key_Escape);
        QCOMPARE(doc_->maze().walls.size(), w.size());

        editor_->tools()->setTool(Tool::Select);
        click(-0.5, 0.55);  // the inner arm's top wall
        QCOMPARE(doc_->selection(), (MazeSelection{{Kind::Wall, 2}}));
        press(0.85, -1.35, Qt::ShiftModifier);
        move(1.2, -0.2);
        move(2.1, 1.9);
        shot("editor-select.png");
        release(2.1, 1.9, Qt::ShiftModifier);

        editor_->tools()->setTool(Tool::Box);
        drag(-0.9, 0.95, -0.45, 1.25);
        doc_->setSelection({{Kind::Box, 0}});
        press(0.2, 0.95);
        move(0.5, 1.1);
        move(0.65, 1.25);
        shot("editor-box.png");
        release(0.65, 1.25);

        editor_->tools()->setTool(Tool::Cone);
        for (double x : {-1.2, -0.9, -0.6, -0.3, 0.0})
            click(x, -1.1);
        doc_->setSelection({{Kind::Cone, 4}});
        move(0.3, -1.1);
        shot("editor-cone.png");

        editor_->tools()->setTool(Tool::Start);
        doc_->setSelection({{Kind::Start, 0}});
        press(0.0, 0.0);
        move(0.2, 0.1);
        move(0.35, 0.35);
        shot("editor-start.png");
        release(0.35, 0.35);

        editor_->tools()->setTool(Tool::Exit);
        doc_->setSelection({{Kind::Exit, 0}});
        press(-2.75, -2.75);
        move(-2.2, -2.4);
        move(-1.65, -2.2);
        shot("editor-exit.png");
        release(-1.65, -2.2);

        // The first box leaves 400 mm to the walls on either side: too narrow to pass without
        // the protective move; clicking the warning selects the wall and the box.
        editor_->tools()->setTool(Tool::Select);
        QListWidget* list = editor_->validationPanel()->list();
        QListWidgetItem* passage = nullptr;
        for (int row = 0; row < list->count(); ++row)
            if (list->item(row)->text().contains("wall 3 and box 1"))
                passage = list->item(row);
        QVERIFY(passage);
        list->scrollToItem(passage);
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                          list->visualItemRect(passage).center());
        QCOMPARE(doc_->selection(), (MazeSelection{{Kind::Wall, 2}, {Kind::Box, 0}}));
        shot("editor-validation.png");

        // File > Import maze: a 16 x 16 micromouse maze at 900 mm cells, and the dialog's choice.
        const QString sample =
            QStringLiteral(QNAV_TEST_DATA_DIR "/micromouse/competition-16x16.txt");
        {
            ImportDialog dialog(sample, window_.get());
            dialog.show();
            QApplication::processEvents();
            QVERIFY(dialog.grab().save(dir + "/editor-import-dialog.png"));
        }
        QString error;
        QVERIFY2(editor_->importMaze(sample, MazeImportOptions{}, &error), qPrintable(error));
        shot("editor-import.png");
    }
};

QTEST_MAIN(MazeEditorTest)
#include "MazeEditorTest.moc"
