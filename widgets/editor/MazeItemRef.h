#pragma once
// A reference to one item of a maze (a wall, box or cone by index, or the start or the exit),
// with the JSON-pointer form the validator uses ("/walls/3") and readable names for undo texts.

#include "core/maze/Maze.h"

#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace qnav {

struct MazeItemRef {
    enum class Kind { Wall, Box, Cone, Start, Exit };
    Kind kind = Kind::Wall;
    int index = 0;  ///< into walls, boxes or cones; 0 for the start and the exit

    auto operator<=>(const MazeItemRef&) const = default;

    /// True for walls, boxes and cones, which can be added, duplicated and deleted.
    bool isListItem() const {
        return kind == Kind::Wall || kind == Kind::Box || kind == Kind::Cone;
    }
    /// True when the item exists in `maze`.
    bool existsIn(const Maze& maze) const;
    /// "/walls/3", "/start", "/exit".
    std::string pointer() const;
    /// Parses the start of a validator place ("/walls/3/to" gives wall 3); nothing if it names no
    /// item.
    static std::optional<MazeItemRef> fromPointer(const std::string& place);
};

using MazeSelection = std::vector<MazeItemRef>;

/// "wall", "3 cones", "2 items": the noun phrase for a set of items, for undo texts.
QString describeItems(const MazeSelection& items);
/// One item as the editor names it, counting from 1 as a user does: "wall 3", "box 1", "start
/// pose"; a place that names no item (an empty pointer, "/name") as it is.
QString describePlace(const std::string& place);

/// Moves the items by `offsetM`.
void moveItems(Maze& maze, const MazeSelection& items, const Vec2& offsetM);
/// Removes the list items (walls, boxes, cones); the start and the exit stay.
void removeItems(Maze& maze, const MazeSelection& items);

}  // namespace qnav
