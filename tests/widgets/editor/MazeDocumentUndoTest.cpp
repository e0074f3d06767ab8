// The maze document and its undo stack alone, as QUndoStack's own tests do: what each command does
// to the whole maze and the selection, its undo and redo, the text the editor's history shows,
// merging, the clean state, and the signals the views redraw on. No window, no view, no mouse:
// the gestures that make these commands are MazeEditorTest's.
#include "core/maze/MazeGenerators.h"
#include "core/maze/MazeJson.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/editor/MazeCommands.h"
#include "widgets/editor/MazeDocument.h"

#include <QScopeGuard>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <optional>
#include <random>

namespace qnav {
// Found by QCOMPARE through the argument's namespace: a failed comparison shows the mazes' files.
char* toString(const Maze& maze) {
    return qstrdup(mazeToJson(maze).c_str());
}
char* toString(const MazeSelection& selection) {
    QStringList pointers;
    for (const MazeItemRef& item : selection)
        pointers << QString::fromStdString(item.pointer());
    return qstrdup(qPrintable("{" + pointers.join(", ") + "}"));
}
}  // namespace qnav

using namespace qnav;

namespace {
using Kind = MazeItemRef::Kind;

/// Two of each list item, a start, an exit and a key QNav does not read: something for every
/// command to change, and a key that undo must not lose.
Maze sampleMaze() {
    Maze maze;
    maze.name = "Undo sample";
    maze.walls = {{{0.0, 0.0}, {1.0, 0.0}}, {{1.0, 0.0}, {1.0, 1.0}}};
    maze.boxes = {{{2.0, 2.0}, {0.4, 0.3}, 0.0}, {{-2.0, 1.0}, {0.5, 0.5}, 45.0}};
    maze.cones = {{{1.0, 1.0}, 0.12}, {{-1.0, -1.0}, 0.2}};
    maze.start = {{-3.0, -3.0}, 90.0};
    maze.exit = {{3.0, 3.0}, {3.5, 3.5}};
    maze.extraKeys = {{"description", "kept through every edit"}};
    return maze;
}

/// The newest entry's text, as the undo history and the Undo action show it.
QString newestText(QUndoStack* stack) {
    return stack->count() > 0 ? stack->text(stack->count() - 1) : QString();
}
}  // namespace

class MazeDocumentUndoTest : public QObject {
    Q_OBJECT
  private:
    /// Pushes `command` (made for `doc` just before) and checks the round trip: one new entry
    /// reading `text`; the maze is `expected` and the selection `selected`; undo gives back the
    /// maze and the selection from before, compared whole; redo the after-state again.
    void expectRoundTrip(MazeDocument& doc, QUndoCommand* command, const Maze& expected,
                         const MazeSelection& selected, const QString& text) {
        const auto nameTheCommand = qScopeGuard([&text] {
            if (QTest::currentTestFailed())
                qWarning("in the round trip of \"%s\"", qPrintable(text));
        });
        QUndoStack* stack = doc.undoStack();
        const Maze before = doc.maze();
        const MazeSelection selectedBefore = doc.selection();
        const int count = stack->count();
        stack->push(command);
        QCOMPARE(stack->count(), count + 1);
        QCOMPARE(newestText(stack), text);
        QCOMPARE(stack->undoText(), text);
        QCOMPARE(doc.maze(), expected);
        QCOMPARE(doc.selection(), selected);
        stack->undo();
        QCOMPARE(doc.maze(), before);
        QCOMPARE(doc.selection(), selectedBefore);
        QCOMPARE(stack->redoText(), text);
        stack->redo();
        QCOMPARE(doc.maze(), expected);
        QCOMPARE(doc.selection(), selected);
    }

  private slots:
    void addingItemsAppendsAndSelectsThem() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        doc.setSelection({{Kind::Box, 1}});
        Maze additions;
        additions.walls = {{{5.0, 5.0}, {6.0, 5.0}}};
        additions.cones = {{{4.0, 0.0}, 0.1}, {{4.5, 0.0}, 0.15}};
        Maze expected = sampleMaze();
        expected.walls.push_back({{5.0, 5.0}, {6.0, 5.0}});
        expected.cones.push_back({{4.0, 0.0}, 0.1});
        expected.cones.push_back({{4.5, 0.0}, 0.15});
        expectRoundTrip(doc, new AddItemsCommand(&doc, additions, "Add"), expected,
                        {{Kind::Wall, 2}, {Kind::Cone, 2}, {Kind::Cone, 3}}, "Add 3 items");
        if (QTest::currentTestFailed())
            return;

        Maze copies;
        copies.boxes = {sampleMaze().boxes[0], sampleMaze().boxes[1]};
        for (Box& box : copies.boxes)
            box.centerM += Vec2(0.1, -0.1);
        Maze duplicated = expected;
        duplicated.boxes.insert(duplicated.boxes.end(), copies.boxes.begin(), copies.boxes.end());
        expectRoundTrip(doc, new AddItemsCommand(&doc, copies, "Duplicate"), duplicated,
                        {{Kind::Box, 2}, {Kind::Box, 3}}, "Duplicate 2 boxes");
        if (QTest::currentTestFailed())
            return;

        Maze oneWall;
        oneWall.walls = {{{7.0, 7.0}, {7.0, 8.0}}};
        duplicated.walls.push_back({{7.0, 7.0}, {7.0, 8.0}});
        expectRoundTrip(doc, new AddItemsCommand(&doc, oneWall, "Add"), duplicated,
                        {{Kind::Wall, 3}}, "Add wall");
    }

    void deletingItemsRemovesThemAndUndoPutsThemBackInTheirPlaces() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        const MazeSelection items{{Kind::Wall, 0}, {Kind::Cone, 1}, {Kind::Cone, 0}};
        doc.setSelection(items);
        Maze expected = sampleMaze();
        expected.walls.erase(expected.walls.begin());
        expected.cones.clear();
        expectRoundTrip(doc, new DeleteItemsCommand(&doc, items), expected, {}, "Delete 3 items");
        if (QTest::currentTestFailed())
            return;

        // The start and the exit cannot be deleted: they stay, and the text names the rest only.
        doc.resetTo(sampleMaze(), QString());
        Maze withoutBox = sampleMaze();
        withoutBox.boxes.erase(withoutBox.boxes.begin() + 1);
        expectRoundTrip(
            doc, new DeleteItemsCommand(&doc, {{Kind::Start, 0}, {Kind::Box, 1}, {Kind::Exit, 0}}),
            withoutBox, {}, "Delete box");
    }

    void movingItemsOffsetsEveryKindByTheSameAmount() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        const MazeSelection items{
            {Kind::Wall, 1}, {Kind::Box, 0}, {Kind::Cone, 1}, {Kind::Start, 0}, {Kind::Exit, 0}};
        Maze expected = sampleMaze();
        expected.walls[1] = {{1.25, -0.5}, {1.25, 0.5}};
        expected.boxes[0].centerM = {2.25, 1.5};
        expected.cones[1].centerM = {-0.75, -1.5};
        expected.start.positionM = {-2.75, -3.5};
        expected.exit = {{3.25, 2.5}, {3.75, 3.0}};
        expectRoundTrip(doc, new MoveItemsCommand(&doc, items, {0.25, -0.5}, 1), expected, items,
                        "Move 5 items");
        if (QTest::currentTestFailed())
            return;

        doc.resetTo(sampleMaze(), QString());
        Maze coneMoved = sampleMaze();
        coneMoved.cones[0].centerM = {1.0, 1.5};
        expectRoundTrip(doc, new MoveItemsCommand(&doc, {{Kind::Cone, 0}}, {0.0, 0.5}, 2),
                        coneMoved, {{Kind::Cone, 0}}, "Move cone");
    }

    void theMovesOfOneDragMergeIntoOneEntry() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        QUndoStack* stack = doc.undoStack();
        const MazeSelection cone{{Kind::Cone, 0}};
        stack->push(new MoveItemsCommand(&doc, cone, {0.25, 0.0}, 7));
        stack->push(new MoveItemsCommand(&doc, cone, {0.25, 0.5}, 7));
        QCOMPARE(stack->count(), 1);
        QCOMPARE(stack->text(0), QString("Move cone"));
        Maze dragged = sampleMaze();
        dragged.cones[0].centerM = {1.5, 1.5};
        QCOMPARE(doc.maze(), dragged);
        stack->undo();
        QCOMPARE(doc.maze(), sampleMaze());
        stack->redo();
        QCOMPARE(doc.maze(), dragged);

        // Another item in the same drag serial, then the same item in a new drag: new entries.
        stack->push(new MoveItemsCommand(&doc, {{Kind::Box, 0}}, {0.0, 1.0}, 7));
        QCOMPARE(stack->count(), 2);
        stack->push(new MoveItemsCommand(&doc, {{Kind::Box, 0}}, {0.0, 1.0}, 8));
        QCOMPARE(stack->count(), 3);
        Maze boxMovedTwice = dragged;
        boxMovedTwice.boxes[0].centerM = {2.0, 4.0};
        QCOMPARE(doc.maze(), boxMovedTwice);
        stack->undo();
        stack->undo();
        QCOMPARE(doc.maze(), dragged);

        // A drag that ends where it began leaves no entry: the cone's merged move is gone.
        stack->undo();
        stack->push(new MoveItemsCommand(&doc, cone, {0.5, 0.0}, 9));
        stack->push(new MoveItemsCommand(&doc, cone, {-0.5, 0.0}, 9));
        QCOMPARE(stack->count(), 0);
        QCOMPARE(doc.maze(), sampleMaze());
        QVERIFY(!doc.isDirty());
    }

    void editingAnItemsNumberChangesThatNumberOnly() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        Maze angled = sampleMaze();
        angled.boxes[1].angleDeg = 30.0;
        expectRoundTrip(doc, new EditItemCommand(&doc, {Kind::Box, 1}, angled, "angle"), angled,
                        {{Kind::Box, 1}}, "Edit box angle");
        if (QTest::currentTestFailed())
            return;
        Maze headed = angled;
        headed.start.headingDeg = 45.0;
        expectRoundTrip(doc, new EditItemCommand(&doc, {Kind::Start, 0}, headed, "heading"), headed,
                        {{Kind::Start, 0}}, "Edit start pose heading");
    }

    void successiveEditsOfOneFieldMergeAndOfAnotherDoNot() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        QUndoStack* stack = doc.undoStack();
        auto editBox = [&doc](int index, const QString& field, double Box::*member, double value) {
            Maze after = doc.maze();
            after.boxes[static_cast<std::size_t>(index)].*member = value;
            doc.undoStack()->push(new EditItemCommand(&doc, {Kind::Box, index}, after, field));
        };
        editBox(0, "angle", &Box::angleDeg, 15.0);
        editBox(0, "angle", &Box::angleDeg, 30.0);
        QCOMPARE(stack->count(), 1);
        Maze angled = sampleMaze();
        angled.boxes[0].angleDeg = 30.0;
        QCOMPARE(doc.maze(), angled);
        editBox(1, "angle", &Box::angleDeg, 60.0);  // another box
        QCOMPARE(stack->count(), 2);
        Maze widened = doc.maze();
        widened.boxes[1].sizeM.x() = 0.8;
        stack->push(new EditItemCommand(&doc, {Kind::Box, 1}, widened, "width"));  // another field
        QCOMPARE(stack->count(), 3);
        QCOMPARE(stack->text(2), QString("Edit box width"));
        stack->undo();
        stack->undo();
        QCOMPARE(doc.maze(), angled);
        stack->undo();  // both steps of the first box's angle at once
        QCOMPARE(doc.maze(), sampleMaze());

        // Typed back to the number it had: no entry left.
        editBox(0, "angle", &Box::angleDeg, 15.0);
        editBox(0, "angle", &Box::angleDeg, 0.0);
        QCOMPARE(stack->count(), 0);
        QCOMPARE(doc.maze(), sampleMaze());
    }

    void settingTheStartAndTheExitSelectsThem() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        doc.setSelection({{Kind::Wall, 0}});
        Maze started = sampleMaze();
        started.start = {{0.5, 0.5}, 180.0};
        expectRoundTrip(doc, new SetStartCommand(&doc, {{0.5, 0.5}, 180.0}), started,
                        {{Kind::Start, 0}}, "Set start pose");
        if (QTest::currentTestFailed())
            return;
        Maze exited = started;
        exited.exit = {{-4.0, 4.0}, {-3.0, 5.0}};
        expectRoundTrip(doc, new SetExitCommand(&doc, {{-4.0, 4.0}, {-3.0, 5.0}}), exited,
                        {{Kind::Exit, 0}}, "Set exit region");
    }

    void replacingTheMazeKeepsTheOldOneWholeForUndo() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        doc.setSelection({{Kind::Cone, 1}, {Kind::Wall, 0}});
        const Maze spiral = makeSpiral({});
        expectRoundTrip(doc, new ReplaceMazeCommand(&doc, spiral, "new from template: Spiral"),
                        spiral, {}, "New from template: Spiral");
        if (QTest::currentTestFailed())
            return;
        Maze renamed = spiral;
        renamed.name = "Lesson 3";
        expectRoundTrip(doc, new ReplaceMazeCommand(&doc, renamed, "rename the maze"), renamed, {},
                        "Rename the maze");
    }

    void editsThatChangeNothingLeaveNoEntryAndNoRedraw() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        QSignalSpy changed(&doc, &MazeDocument::changed);
        QUndoStack* stack = doc.undoStack();
        stack->push(new AddItemsCommand(&doc, Maze{}, "Add"));
        stack->push(new DeleteItemsCommand(&doc, {{Kind::Start, 0}, {Kind::Exit, 0}}));
        stack->push(new MoveItemsCommand(&doc, {{Kind::Wall, 0}}, {0.0, 0.0}, 1));
        stack->push(new EditItemCommand(&doc, {Kind::Cone, 0}, doc.maze(), "radius"));
        stack->push(new SetStartCommand(&doc, doc.maze().start));
        stack->push(new SetExitCommand(&doc, doc.maze().exit));
        stack->push(new ReplaceMazeCommand(&doc, doc.maze(), "rename the maze"));
        QCOMPARE(stack->count(), 0);
        QCOMPARE(changed.count(), 0);
        QCOMPARE(doc.maze(), sampleMaze());
        QVERIFY(!doc.isDirty());
    }

    void savingMakesTheDocumentCleanAndUndoAndRedoFindThatState() {
        QTemporaryDir dir;
        const QString path = dir.filePath("saved.json");
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        QUndoStack* stack = doc.undoStack();
        QVERIFY(!doc.isDirty());
        stack->push(new SetStartCommand(&doc, {{0.0, 0.0}, 0.0}));
        QVERIFY(doc.isDirty());
        QString error;
        QVERIFY2(doc.save(path, &error), qPrintable(error));
        QVERIFY(!doc.isDirty());
        QVERIFY(stack->isClean());
        QCOMPARE(doc.path(), path);
        QCOMPARE(testing::readText(path), mazeToJson(doc.maze()));
        const Maze saved = doc.maze();

        stack->undo();
        QVERIFY(doc.isDirty());
        stack->redo();
        QVERIFY(!doc.isDirty());
        stack->push(new SetExitCommand(&doc, {{1.0, 1.0}, {2.0, 2.0}}));
        QVERIFY(doc.isDirty());
        stack->undo();
        QVERIFY(!doc.isDirty());
        QCOMPARE(doc.maze(), saved);

        // A move made after the save is an entry of its own, even in the drag that was saved
        // mid-way, so that undo can go back to the saved maze.
        stack->push(new MoveItemsCommand(&doc, {{Kind::Cone, 0}}, {0.5, 0.0}, 3));
        QVERIFY2(doc.save(path, &error), qPrintable(error));
        const Maze savedMidDrag = doc.maze();
        stack->push(new MoveItemsCommand(&doc, {{Kind::Cone, 0}}, {0.5, 0.0}, 3));
        QCOMPARE(stack->count(), 3);
        QVERIFY(doc.isDirty());
        stack->undo();
        QVERIFY(!doc.isDirty());
        QCOMPARE(doc.maze(), savedMidDrag);

        // An edit made after undoing past the save discards the saved state from the history: no
        // state of it is the file's any more, so the document stays dirty all the way back.
        stack->undo();
        stack->undo();
        stack->push(new SetExitCommand(&doc, {{-1.0, -1.0}, {0.0, 0.0}}));
        QVERIFY(doc.isDirty());
        stack->undo();
        QCOMPARE(doc.maze(), sampleMaze());
        QVERIFY(doc.isDirty());
    }

    void startingAfreshClearsTheHistoryAndIsClean() {
        QTemporaryDir dir;
        const QString path = dir.filePath("other.json");
        Maze other = sampleMaze();
        other.name = "Other";
        saveMazeFile(other, path.toStdString());
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        doc.undoStack()->push(new SetStartCommand(&doc, {{0.0, 0.0}, 0.0}));
        QVERIFY(doc.isDirty());
        QString error;
        QVERIFY2(doc.load(path, &error), qPrintable(error));
        QCOMPARE(doc.maze(), other);
        QCOMPARE(doc.path(), path);
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(!doc.isDirty());
        // A file that does not load leaves the document as it was.
        doc.undoStack()->push(new SetStartCommand(&doc, {{0.0, 0.0}, 0.0}));
        const Maze edited = doc.maze();
        QVERIFY(!doc.load(dir.filePath("missing.json"), &error));
        QVERIFY(error.contains("missing.json"));
        QCOMPARE(doc.maze(), edited);
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(doc.isDirty());
    }

    void theDocumentSignalsEachChangeWithTheNewMazeInPlace() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        QUndoStack* stack = doc.undoStack();
        // What a view connected to the signals would read when it redraws.
        std::vector<Maze> seenOnChange;
        std::vector<MazeSelection> seenOnSelection;
        connect(&doc, &MazeDocument::changed, this, [&] { seenOnChange.push_back(doc.maze()); });
        connect(&doc, &MazeDocument::selectionChanged, this,
                [&] { seenOnSelection.push_back(doc.selection()); });
        QSignalSpy dirty(&doc, &MazeDocument::dirtyChanged);

        Maze cone;
        cone.cones = {{{5.0, 5.0}, 0.12}};
        stack->push(new AddItemsCommand(&doc, cone, "Add"));
        const Maze added = doc.maze();
        QCOMPARE(seenOnChange, std::vector<Maze>{added});
        QCOMPARE(seenOnSelection, (std::vector<MazeSelection>{{{Kind::Cone, 2}}}));
        QCOMPARE(dirty.count(), 1);
        QCOMPARE(dirty.takeFirst().at(0).toBool(), true);

        stack->undo();
        QCOMPARE(seenOnChange, (std::vector<Maze>{added, sampleMaze()}));
        QCOMPARE(seenOnSelection, (std::vector<MazeSelection>{{{Kind::Cone, 2}}, {}}));
        QCOMPARE(dirty.count(), 1);
        QCOMPARE(dirty.takeFirst().at(0).toBool(), false);

        stack->redo();
        QCOMPARE(seenOnChange, (std::vector<Maze>{added, sampleMaze(), added}));
        QCOMPARE(seenOnSelection.size(), std::size_t(3));
        QCOMPARE(dirty.count(), 1);
        QCOMPARE(dirty.takeFirst().at(0).toBool(), true);

        // Every move of a drag redraws, merged or not; the selection, unchanged, does not.
        seenOnChange.clear();
        seenOnSelection.clear();
        stack->push(new MoveItemsCommand(&doc, {{Kind::Cone, 2}}, {0.5, 0.0}, 4));
        stack->push(new MoveItemsCommand(&doc, {{Kind::Cone, 2}}, {0.5, 0.0}, 4));
        QCOMPARE(stack->count(), 2);
        QCOMPARE(seenOnChange.size(), std::size_t(2));
        QCOMPARE(seenOnChange.back().cones[2].centerM, Vec2(6.0, 5.0));
        QVERIFY(seenOnSelection.empty());
        QCOMPARE(dirty.count(), 0);

        // Starting afresh on a dirty document: one redraw, one change of the unsaved state, told
        // when the new maze is in place.
        seenOnChange.clear();
        Maze other = sampleMaze();
        other.name = "Other";
        std::vector<Maze> seenOnDirty;
        connect(&doc, &MazeDocument::dirtyChanged, this,
                [&] { seenOnDirty.push_back(doc.maze()); });
        doc.resetTo(other, QString());
        QCOMPARE(seenOnChange, std::vector<Maze>{other});
        QCOMPARE(seenOnDirty, std::vector<Maze>{other});
        QCOMPARE(dirty.count(), 1);
        QCOMPARE(dirty.takeFirst().at(0).toBool(), false);
        // The same when the history is empty but dirty: saved, undone, then a drag there and back.
        QTemporaryDir dir;
        stack->push(new SetStartCommand(&doc, {{0.0, 0.0}, 0.0}));
        QVERIFY(doc.save(dir.filePath("saved.json"), nullptr));
        stack->undo();
        stack->push(new MoveItemsCommand(&doc, {{Kind::Cone, 0}}, {0.5, 0.0}, 5));
        stack->push(new MoveItemsCommand(&doc, {{Kind::Cone, 0}}, {-0.5, 0.0}, 5));
        QCOMPARE(stack->count(), 0);
        QVERIFY(doc.isDirty());
        dirty.clear();
        doc.resetTo(sampleMaze(), QString());
        QCOMPARE(dirty.count(), 1);
        QCOMPARE(dirty.takeFirst().at(0).toBool(), false);
        QVERIFY(!doc.isDirty());
    }

    void aLongChainOfRandomEditsUndoesAndRedoesByteForByte() {
        MazeDocument doc;
        doc.resetTo(sampleMaze(), QString());
        QUndoStack* stack = doc.undoStack();
        std::mt19937 random(20240611);
        auto uniform = [&random](double low, double high) {
            return std::uniform_real_distribution<double>(low, high)(random);
        };
        auto below = [&random](int n) {
            return std::uniform_int_distribution<int>(0, n - 1)(random);
        };
        auto point = [&] { return Vec2(uniform(-5, 5), uniform(-5, 5)); };
        auto anyItem = [&](bool listItemsOnly) -> std::optional<MazeItemRef> {
            const Maze& m = doc.maze();
            std::vector<MazeItemRef> all;
            for (int i = 0; i < static_cast<int>(m.walls.size()); ++i)
                all.push_back({Kind::Wall, i});
            for (int i = 0; i < static_cast<int>(m.boxes.size()); ++i)
                all.push_back({Kind::Box, i});
            for (int i = 0; i < static_cast<int>(m.cones.size()); ++i)
                all.push_back({Kind::Cone, i});
            if (!listItemsOnly) {
                all.push_back({Kind::Start, 0});
                all.push_back({Kind::Exit, 0});
            }
            if (all.empty())
                return std::nullopt;
            return all[static_cast<std::size_t>(below(static_cast<int>(all.size())))];
        };

        struct State {
            Maze maze;
            MazeSelection selection;
        };
        // The state at each index of the stack: [0] the original, [i] after the i-th entry.
        std::vector<State> states{{doc.maze(), doc.selection()}};
        int serial = 0;
        enum class Last { Other, Move, Edit } last = Last::Other;
        MazeSelection lastMoved;
        MazeItemRef lastEdited;
        const int edits = 300;
        for (int n = 0; n < edits; ++n) {
            const Maze before = doc.maze();
            const int kind = below(7);
            QUndoCommand* command = nullptr;
            // Half the time a move or an edit goes on with the one before, and merges into it.
            const bool goOn = below(2) == 0;
            if (kind == 0 || (kind == 1 && !anyItem(true))) {
                Maze additions;
                additions.walls.push_back({point(), point()});
                if (below(2) == 0)
                    additions.boxes.push_back({point(), {uniform(0.1, 1), uniform(0.1, 1)}, 0});
                if (below(2) == 0)
                    additions.cones.push_back({point(), uniform(0.05, 0.3)});
                command = new AddItemsCommand(&doc, additions, below(2) ? "Add" : "Duplicate");
                last = Last::Other;
            } else if (kind == 1) {
                MazeSelection items{*anyItem(true)};
                if (below(2) == 0)
                    items.push_back(*anyItem(false));
                command = new DeleteItemsCommand(&doc, items);
                last = Last::Other;
            } else if (kind == 2) {
                if (!(goOn && last == Last::Move)) {
                    lastMoved = {*anyItem(false)};
                    if (auto more = anyItem(false); more && below(2) == 0 && *more != lastMoved[0])
                        lastMoved.push_back(*more);
                    ++serial;
                }
                command = new MoveItemsCommand(&doc, lastMoved,
                                               {uniform(-0.5, 0.5), uniform(-0.5, 0.5)}, serial);
                last = Last::Move;
            } else if (kind == 3) {
                if (!(goOn && last == Last::Edit))
                    lastEdited = *anyItem(false);
                Maze after = doc.maze();
                const auto i = static_cast<std::size_t>(lastEdited.index);
                QString field;
                switch (lastEdited.kind) {
                    case Kind::Wall:
                        after.walls[i].fromM.x() = uniform(-5, 5);
                        field = "from x";
                        break;
                    case Kind::Box:
                        after.boxes[i].angleDeg = uniform(0, 360);
                        field = "angle";
                        break;
                    case Kind::Cone:
                        after.cones[i].radiusM = uniform(0.05, 0.3);
                        field = "radius";
                        break;
                    case Kind::Start:
                        after.start.headingDeg = uniform(0, 360);
                        field = "heading";
                        break;
                    case Kind::Exit:
                        after.exit.maxM.y() = uniform(3.5, 6);
                        field = "max y";
                        break;
                }
                command = new EditItemCommand(&doc, lastEdited, after, field);
                last = Last::Edit;
            } else if (kind == 4) {
                command = new SetStartCommand(&doc, {point(), uniform(0, 360)});
                last = Last::Other;
            } else if (kind == 5) {
                const Vec2 low = point();
                command = new SetExitCommand(&doc, {low, low + Vec2(uniform(0.2, 1), 0.5)});
                last = Last::Other;
            } else {
                Maze renamed = doc.maze();
                renamed.name = "Maze " + std::to_string(n);
                command = new ReplaceMazeCommand(&doc, renamed, "rename the maze");
                last = Last::Other;
            }
            stack->push(command);
            QVERIFY2(!(doc.maze() == before),
                     qPrintable(QString("edit %1 changed nothing").arg(n)));
            states.resize(static_cast<std::size_t>(stack->index()) + 1);
            states.back() = {doc.maze(), doc.selection()};
        }
        const int entries = stack->count();
        QCOMPARE(static_cast<std::size_t>(entries) + 1, states.size());
        QVERIFY2(entries < edits, "no edit merged: the chain does not test merging");
        const std::string finalJson = mazeToJson(doc.maze());

        for (int k = entries - 1; k >= 0; --k) {
            stack->undo();
            const State& expected = states[static_cast<std::size_t>(k)];
            QVERIFY2(doc.maze() == expected.maze,
                     qPrintable(QString("undo of entry %1, %2").arg(k).arg(stack->text(k))));
            QCOMPARE(doc.selection(), expected.selection);
        }
        QCOMPARE(mazeToJson(doc.maze()), mazeToJson(sampleMaze()));
        QVERIFY(!doc.isDirty());
        for (int k = 1; k <= entries; ++k) {
            stack->redo();
            const State& expected = states[static_cast<std::size_t>(k)];
            QVERIFY2(
                doc.maze() == expected.maze,
                qPrintable(QString("redo of entry %1, %2").arg(k - 1).arg(stack->text(k - 1))));
            QCOMPARE(doc.selection(), expected.selection);
        }
        QCOMPARE(mazeToJson(doc.maze()), finalJson);
        QVERIFY(doc.isDirty());
    }
};

QTEST_MAIN(MazeDocumentUndoTest)
#include "MazeDocumentUndoTest.moc"
