#pragma once
// The maze editor's undo commands, one per kind of user edit. Each keeps the maze before and
// after (a maze is a few kilobytes), so undo and redo are exact; an edit that changes nothing
// marks itself obsolete and leaves no entry. Drags and repeated edits of one field merge.

#include "widgets/editor/MazeDocument.h"

#include <QUndoCommand>

namespace qnav {

/// The shared part: a maze and selection before and after.
class MazeEditCommand : public QUndoCommand {
  public:
    MazeEditCommand(MazeDocument* document, const Maze& after, const MazeSelection& selectionAfter,
                    const QString& text);
    void redo() override;
    void undo() override;
    const Maze& after() const { return after_; }

  protected:
    /// Takes over `other`'s result (for merging) and becomes obsolete if that undoes this.
    void takeResult(const MazeEditCommand& other);

    MazeDocument* document_;
    Maze before_;
    Maze after_;
    MazeSelection selectionBefore_;
    MazeSelection selectionAfter_;
};

/// Appends the walls, boxes and cones of `additions` and selects them. `verb` is "Add" or
/// "Duplicate".
class AddItemsCommand : public MazeEditCommand {
  public:
    AddItemsCommand(MazeDocument* document, const Maze& additions, const QString& verb);
};

class DeleteItemsCommand : public MazeEditCommand {
  public:
    DeleteItemsCommand(MazeDocument* document, const MazeSelection& items);
};

/// Moves items by an offset. Every move of one drag carries the same `dragSerial` and merges into
/// one entry; a drag back to where it started leaves none.
class MoveItemsCommand : public MazeEditCommand {
  public:
    static constexpr int kId = 1;
    MoveItemsCommand(MazeDocument* document, const MazeSelection& items, const Vec2& offsetM,
                     int dragSerial);
    int id() const override { return kId; }
    bool mergeWith(const QUndoCommand* other) override;

  private:
    MazeSelection items_;
    int dragSerial_;
};

/// Edits one item's numbers (the property panel); successive edits of the same field merge.
class EditItemCommand : public MazeEditCommand {
  public:
    static constexpr int kId = 2;
    EditItemCommand(MazeDocument* document, const MazeItemRef& item, const Maze& after,
                    const QString& field);
    int id() const override { return kId; }
    bool mergeWith(const QUndoCommand* other) override;

  private:
    MazeItemRef item_;
    QString field_;
};

class SetStartCommand : public MazeEditCommand {
  public:
    SetStartCommand(MazeDocument* document, const StartPose& start);
};

class SetExitCommand : public MazeEditCommand {
  public:
    SetExitCommand(MazeDocument* document, const ExitRegion& exit);
};

/// Replaces the whole maze (File > New from template).
class ReplaceMazeCommand : public MazeEditCommand {
  public:
    ReplaceMazeCommand(MazeDocument* document, const Maze& maze, const QString& text);
};

}  // namespace qnav
