#include "widgets/editor/MazeItemRef.h"

#include <QCoreApplication>

#include <algorithm>
#include <charconv>

namespace qnav {

namespace {
int listSize(const Maze& maze, MazeItemRef::Kind kind) {
    switch (kind) {
        case MazeItemRef::Kind::Wall:
            return static_cast<int>(maze.walls.size());
        case MazeItemRef::Kind::Box:
            return static_cast<int>(maze.boxes.size());
        case MazeItemRef::Kind::Cone:
            return static_cast<int>(maze.cones.size());
        default:
            return 1;
    }
}

template <typename T>
void eraseIndices(std::vector<T>& values, std::vector<int> indices) {
    std::sort(indices.rbegin(), indices.rend());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    for (int i : indices)
        if (i >= 0 && i < static_cast<int>(values.size()))
            values.erase(values.begin() + i);
}
}  // namespace

bool MazeItemRef::existsIn(const Maze& maze) const {
    return index >= 0 && index < listSize(maze, kind);
}

std::string MazeItemRef::pointer() const {
    switch (kind) {
        case Kind::Wall:
            return "/walls/" + std::to_string(index);
        case Kind::Box:
            return "/boxes/" + std::to_string(index);
        case Kind::Cone:
            return "/cones/" + std::to_string(index);
        case Kind::Start:
            return "/start";
        case Kind::Exit:
            return "/exit";
    }
    return {};
}

std::optional<MazeItemRef> MazeItemRef::fromPointer(const std::string& place) {
    auto startsWith = [&place](const std::string& prefix) {
        return place == prefix || place.rfind(prefix + "/", 0) == 0;
    };
    if (startsWith("/start"))
        return MazeItemRef{Kind::Start, 0};
    if (startsWith("/exit"))
        return MazeItemRef{Kind::Exit, 0};
    const std::pair<const char*, Kind> lists[] = {
        {"/walls/", Kind::Wall}, {"/boxes/", Kind::Box}, {"/cones/", Kind::Cone}};
    for (const auto& [prefix, kind] : lists) {
        const std::string p(prefix);
        if (place.rfind(p, 0) != 0)
            continue;
        int index = -1;
        const char* first = place.data() + p.size();
        const auto [end, error] = std::from_chars(first, place.data() + place.size(), index);
        if (error != std::errc() || end == first || index < 0)
            return std::nullopt;
        return MazeItemRef{kind, index};
    }
    return std::nullopt;
}

QString describeItems(const MazeSelection& items) {
    if (items.empty())
        return QCoreApplication::translate("MazeEdits", "nothing");
    const auto kind = items.front().kind;
    const bool sameKind = std::all_of(items.begin(), items.end(),
                                      [kind](const MazeItemRef& r) { return r.kind == kind; });
    const int n = static_cast<int>(items.size());
    if (!sameKind)
        return QCoreApplication::translate("MazeEdits", "%n items", nullptr, n);
    switch (kind) {
        case MazeItemRef::Kind::Wall:
            return n == 1 ? QCoreApplication::translate("MazeEdits", "wall")
                          : QCoreApplication::translate("MazeEdits", "%n walls", nullptr, n);
        case MazeItemRef::Kind::Box:
            return n == 1 ? QCoreApplication::translate("MazeEdits", "box")
                          : QCoreApplication::translate("MazeEdits", "%n boxes", nullptr, n);
        case MazeItemRef::Kind::Cone:
            return n == 1 ? QCoreApplication::translate("MazeEdits", "cone")
                          : QCoreApplication::translate("MazeEdits", "%n cones", nullptr, n);
        case MazeItemRef::Kind::Start:
            return QCoreApplication::translate("MazeEdits", "start pose");
        case MazeItemRef::Kind::Exit:
            return QCoreApplication::translate("MazeEdits", "exit region");
    }
    return {};
}

QString describePlace(const std::string& place) {
    const auto item = MazeItemRef::fromPointer(place);
    if (!item)
        return QString::fromStdString(place);
    switch (item->kind) {
        case MazeItemRef::Kind::Wall:
            return QCoreApplication::translate("MazeEdits", "wall %1").arg(item->index + 1);
        case MazeItemRef::Kind::Box:
            return QCoreApplication::translate("MazeEdits", "box %1").arg(item->index + 1);
        case MazeItemRef::Kind::Cone:
            return QCoreApplication::translate("MazeEdits", "cone %1").arg(item->index + 1);
        case MazeItemRef::Kind::Start:
        case MazeItemRef::Kind::Exit:
            return describeItems({*item});
    }
    return {};
}

void moveItems(Maze& maze, const MazeSelection& items, const Vec2& offsetM) {
    for (const auto& item : items) {
        if (!item.existsIn(maze))
            continue;
        const auto i = static_cast<std::size_t>(item.index);
        switch (item.kind) {
            case MazeItemRef::Kind::Wall:
                maze.walls[i].fromM += offsetM;
                maze.walls[i].toM += offsetM;
                break;
            case MazeItemRef::Kind::Box:
                maze.boxes[i].centerM += offsetM;
                break;
            case MazeItemRef::Kind::Cone:
                maze.cones[i].centerM += offsetM;
                break;
            case MazeItemRef::Kind::Start:
                maze.start.positionM += offsetM;
                break;
            case MazeItemRef::Kind::Exit:
                maze.exit.minM += offsetM;
                maze.exit.maxM += offsetM;
                break;
        }
    }
}

void removeItems(Maze& maze, const MazeSelection& items) {
    std::vector<int> walls, boxes, cones;
    for (const auto& item : items) {
        if (item.kind == MazeItemRef::Kind::Wall)
            walls.push_back(item.index);
        if (item.kind == MazeItemRef::Kind::Box)
            boxes.push_back(item.index);
        if (item.kind == MazeItemRef::Kind::Cone)
            cones.push_back(item.index);
    }
    eraseIndices(maze.walls, walls);
    eraseIndices(maze.boxes, boxes);
    eraseIndices(maze.cones, cones);
}

}  // namespace qnav
