#include "widgets/editor/MazeDocument.h"

#include "core/maze/MazeJson.h"

#include <algorithm>

namespace qnav {

MazeDocument::MazeDocument(QObject* parent) : QObject(parent) {
    connect(&undoStack_, &QUndoStack::cleanChanged, this,
            [this](bool clean) { emit dirtyChanged(!clean); });
}

void MazeDocument::resetTo(const Maze& maze, const QString& path) {
    maze_ = maze;
    path_ = path;
    selection_.clear();
    // A dirty stack tells that it is clean now (clear() when it has entries, setClean() when not),
    // and dirtyChanged follows it, with the new maze in place.
    undoStack_.clear();
    undoStack_.setClean();
    emit pathChanged(path_);
    emit changed();
    emit selectionChanged();
}

void MazeDocument::setPath(const QString& path) {
    if (path == path_)
        return;
    path_ = path;
    emit pathChanged(path_);
}

bool MazeDocument::load(const QString& path, QString* error) {
    const auto loaded = loadMazeFile(path.toStdString());
    if (!loaded.ok()) {
        if (error)
            *error = QString::fromStdString(formatIssues(path.toStdString(), loaded.issues));
        return false;
    }
    resetTo(*loaded.value, path);
    return true;
}

bool MazeDocument::save(const QString& path, QString* error) {
    try {
        saveMazeFile(maze_, path.toStdString());
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
    undoStack_.setClean();
    if (path != path_) {
        path_ = path;
        emit pathChanged(path_);
    }
    return true;
}

void MazeDocument::setSelection(MazeSelection selection) {
    std::sort(selection.begin(), selection.end());
    selection.erase(std::unique(selection.begin(), selection.end()), selection.end());
    std::erase_if(selection, [this](const MazeItemRef& r) { return !r.existsIn(maze_); });
    if (selection == selection_)
        return;
    selection_ = std::move(selection);
    emit selectionChanged();
}

void MazeDocument::applyMaze(const Maze& maze, const MazeSelection& selection) {
    maze_ = maze;
    emit changed();
    MazeSelection kept = selection;
    // The selection may name items that are gone; those are dropped.
    std::erase_if(kept, [this](const MazeItemRef& r) { return !r.existsIn(maze_); });
    // Only a real change: the property panel rebuilds its fields on it, and an edit made in one
    // of them (Enter in a spin box) must not delete that spin box while it handles the key.
    if (kept == selection_)
        return;
    selection_ = std::move(kept);
    emit selectionChanged();
}

}  // namespace qnav
