#include "widgets/editor/MazeCommands.h"

#include <QCoreApplication>

namespace qnav {

namespace {
QString capitalised(QString text) {
    if (!text.isEmpty())
        text[0] = text[0].toUpper();
    return text;
}
}  // namespace

MazeEditCommand::MazeEditCommand(MazeDocument* document, const Maze& after,
                                 const MazeSelection& selectionAfter, const QString& text)
    : document_(document),
      before_(document->maze()),
      after_(after),
      selectionBefore_(document->selection()),
      selectionAfter_(selectionAfter) {
    setText(text);
    setObsolete(before_ == after_);
}

void MazeEditCommand::redo() {
    document_->applyMaze(after_, selectionAfter_);
}
void MazeEditCommand::undo() {
    document_->applyMaze(before_, selectionBefore_);
}

void MazeEditCommand::takeResult(const MazeEditCommand& other) {
    after_ = other.after_;
    selectionAfter_ = other.selectionAfter_;
    setObsolete(before_ == after_);
}

namespace {
Maze withAdditions(Maze maze, const Maze& additions, MazeSelection& added) {
    auto append = [&added](auto& list, const auto& extra, MazeItemRef::Kind kind) {
        for (const auto& item : extra) {
            added.push_back({kind, static_cast<int>(list.size())});
            list.push_back(item);
        }
    };
    append(maze.walls, additions.walls, MazeItemRef::Kind::Wall);
    append(maze.boxes, additions.boxes, MazeItemRef::Kind::Box);
    append(maze.cones, additions.cones, MazeItemRef::Kind::Cone);
    return maze;
}
MazeSelection addedItems(const Maze& maze, const Maze& additions) {
    MazeSelection added;
    withAdditions(maze, additions, added);
    return added;
}
Maze withoutItems(Maze maze, const MazeSelection& items) {
    removeItems(maze, items);
    return maze;
}
Maze moved(Maze maze, const MazeSelection& items, const Vec2& offsetM) {
    moveItems(maze, items, offsetM);
    return maze;
}
MazeSelection listItemsOnly(const MazeSelection& items) {
    MazeSelection list;
    for (const auto& item : items)
        if (item.isListItem())
            list.push_back(item);
    return list;
}
}  // namespace

AddItemsCommand::AddItemsCommand(MazeDocument* document, const Maze& additions, const QString& verb)
    : MazeEditCommand(
          document,
          [&] {
              MazeSelection ignored;
              return withAdditions(document->maze(), additions, ignored);
          }(),
          addedItems(document->maze(), additions), QString()) {
    setText(QStringLiteral("%1 %2").arg(verb, describeItems(selectionAfter_)));
}

DeleteItemsCommand::DeleteItemsCommand(MazeDocument* document, const MazeSelection& items)
    : MazeEditCommand(document, withoutItems(document->maze(), items), {},
                      QCoreApplication::translate("MazeEdits", "Delete %1")
                          .arg(describeItems(listItemsOnly(items)))) {}

MoveItemsCommand::MoveItemsCommand(MazeDocument* document, const MazeSelection& items,
                                   const Vec2& offsetM, int dragSerial)
    : MazeEditCommand(
          document, moved(document->maze(), items, offsetM), items,
          QCoreApplication::translate("MazeEdits", "Move %1").arg(describeItems(items))),
      items_(items),
      dragSerial_(dragSerial) {}

bool MoveItemsCommand::mergeWith(const QUndoCommand* other) {
    const auto* move = static_cast<const MoveItemsCommand*>(other);
    if (move->dragSerial_ != dragSerial_ || move->items_ != items_)
        return false;
    takeResult(*move);
    return true;
}

EditItemCommand::EditItemCommand(MazeDocument* document, const MazeItemRef& item, const Maze& after,
                                 const QString& field)
    : MazeEditCommand(
          document, after, {item},
          QCoreApplication::translate("MazeEdits", "Edit %1 %2").arg(describeItems({item}), field)),
      item_(item),
      field_(field) {}

bool EditItemCommand::mergeWith(const QUndoCommand* other) {
    const auto* edit = static_cast<const EditItemCommand*>(other);
    if (edit->item_ != item_ || edit->field_ != field_)
        return false;
    takeResult(*edit);
    return true;
}

namespace {
Maze withStart(Maze maze, const StartPose& start) {
    maze.start = start;
    return maze;
}
Maze withExit(Maze maze, const ExitRegion& exit) {
    maze.exit = exit;
    return maze;
}
}  // namespace

SetStartCommand::SetStartCommand(MazeDocument* document, const StartPose& start)
    : MazeEditCommand(document, withStart(document->maze(), start), {{MazeItemRef::Kind::Start, 0}},
                      QCoreApplication::translate("MazeEdits", "Set start pose")) {}

SetExitCommand::SetExitCommand(MazeDocument* document, const ExitRegion& exit)
    : MazeEditCommand(document, withExit(document->maze(), exit), {{MazeItemRef::Kind::Exit, 0}},
                      QCoreApplication::translate("MazeEdits", "Set exit region")) {}

ReplaceMazeCommand::ReplaceMazeCommand(MazeDocument* document, const Maze& maze,
                                       const QString& text)
    : MazeEditCommand(document, maze, {}, capitalised(text)) {}

}  // namespace qnav
