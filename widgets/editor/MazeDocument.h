#pragma once
// The maze being edited: the Maze value, the file it came from, the undo stack whose commands
// edit it, whether it has unsaved changes, and the current selection (not part of the undo
// history). Views redraw from changed(); nothing else writes the maze.

#include "core/maze/Maze.h"
#include "widgets/editor/MazeItemRef.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

namespace qnav {

class MazeDocument : public QObject {
    Q_OBJECT
  public:
    explicit MazeDocument(QObject* parent = nullptr);

    const Maze& maze() const { return maze_; }
    /// The maze file, empty for a maze never saved.
    QString path() const { return path_; }
    QUndoStack* undoStack() { return &undoStack_; }
    /// True when the maze differs from the one last loaded or saved.
    bool isDirty() const { return !undoStack_.isClean(); }

    /// Starts afresh on `maze` (a file opened, File > New): empty history, clean.
    void resetTo(const Maze& maze, const QString& path);
    /// Changes the file the maze will be saved to (empty: ask on save), e.g. after a template.
    void setPath(const QString& path);
    /// Loads a maze file; on failure leaves everything as it was and sets `error`.
    bool load(const QString& path, QString* error);
    /// Writes the maze atomically to `path`, which becomes the document's file; marks it clean.
    bool save(const QString& path, QString* error);

    const MazeSelection& selection() const { return selection_; }
    void setSelection(MazeSelection selection);

    /// For the undo commands only: replaces the maze value and the selection.
    void applyMaze(const Maze& maze, const MazeSelection& selection);

  signals:
    /// The maze value changed (an edit, undo, redo, reset or load).
    void changed();
    void selectionChanged();
    void dirtyChanged(bool dirty);
    void pathChanged(const QString& path);

  private:
    Maze maze_;
    QString path_;
    QUndoStack undoStack_;
    MazeSelection selection_;
};

}  // namespace qnav
