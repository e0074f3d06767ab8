#include "core/maze/MazeJson.h"

#include "core/common/AtomicFileSet.h"
#include "core/common/FileBytes.h"
#include "core/common/JsonText.h"
#include "core/common/TextPlace.h"
#include "core/maze/MazeValidator.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

namespace qnav {

namespace {

using json = nlohmann::json;

/// Problems that make the text unreadable as JSON before any parser sees it.
std::optional<Issue> checkEncoding(std::string_view text) {
    auto byteAt = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    if (text.empty())
        return Issue{Issue::Severity::Error, textPlaceOfOffset(text, 0), "the file is empty"};
    if (text.size() >= 2 &&
        ((byteAt(0) == 0xFF && byteAt(1) == 0xFE) || (byteAt(0) == 0xFE && byteAt(1) == 0xFF)))
        return Issue{Issue::Severity::Error, textPlaceOfOffset(text, 0),
                     "the file is UTF-16 encoded; maze files are UTF-8 (re-save it as UTF-8)"};
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (byteAt(i) == 0) {
            const bool utf16 = (i == 1 || i == 0) && text.size() > 3;
            return Issue{Issue::Severity::Error, textPlaceOfOffset(text, i),
                         utf16 ? "the file looks UTF-16 encoded; maze files are UTF-8"
                               : "a NUL byte: this is not a text file"};
        }
    }
    // Nesting depth, counted outside strings, so that a file of a million '[' is refused before
    // a parser builds (and later destroys) a million nested values.
    int depth = 0;
    bool inString = false, escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
            continue;
        }
        if (c == '"')
            inString = true;
        else if (c == '[' || c == '{') {
            if (++depth > kMaxMazeJsonDepth)
                return Issue{
                    Issue::Severity::Error, textPlaceOfOffset(text, i),
                    "nesting deeper than " + std::to_string(kMaxMazeJsonDepth) + " levels"};
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::nullopt;
}

/// Reads typed fields out of a JSON value, collecting every problem with its JSON pointer.
class FieldReader {
  public:
    explicit FieldReader(Issues& issues) : issues_(issues) {}

    void error(const std::string& place, const std::string& message) {
        issues_.push_back({Issue::Severity::Error, place, message});
    }
    void warning(const std::string& place, const std::string& message) {
        issues_.push_back({Issue::Severity::Warning, place, message});
    }

    static std::string describe(const json& v) {
        switch (v.type()) {
            case json::value_t::null:
                return "null";
            case json::value_t::boolean:
                return "a boolean";
            case json::value_t::string:
                return "a string";
            case json::value_t::array:
                return "an array";
            case json::value_t::object:
                return "an object";
            case json::value_t::binary:
                return "binary data";
            case json::value_t::discarded:
                return "nothing";
            default:
                return "a number";
        }
    }

    /// A finite number within +-limit. Returns false (and records why) otherwise.
    bool number(const json& v, const std::string& place, double limit, double& out) {
        if (!v.is_number()) {
            error(place, "expected a number, found " + describe(v));
            return false;
        }
        const double value = v.get<double>();
        if (!std::isfinite(value)) {
            error(place, "the number is not finite (out of the range of a double)");
            return false;
        }
        if (std::abs(value) > limit) {
            error(place, "the number " + v.dump() + " is beyond +-" + json(limit).dump());
            return false;
        }
        out = value;
        return true;
    }

    bool point(const json& v, const std::string& place, Vec2& out) {
        if (!v.is_array() || v.size() != 2) {
            error(place, "expected a point [x, y] in metres, found " +
                             (v.is_array() ? "an array of " + std::to_string(v.size()) + " elements"
                                           : describe(v)));
            return false;
        }
        double x = 0, y = 0;
        const bool okX = number(v[0], place + "/0", kMaxMazeCoordinateM, x);
        const bool okY = number(v[1], place + "/1", kMaxMazeCoordinateM, y);
        if (!okX || !okY)
            return false;
        out = {x, y};
        return true;
    }

    const json* member(const json& object, const char* key, const std::string& place,
                       bool required) {
        const auto it = object.find(key);
        if (it == object.end()) {
            // Named by the pointer the member would have ("/start", "/walls/3/to"), so that a
            // missing top-level key has a place too.
            if (required)
                error(place + "/" + key, std::string("missing \"") + key + "\"");
            return nullptr;
        }
        return &*it;
    }

    bool isObject(const json& v, const std::string& place) {
        if (v.is_object())
            return true;
        error(place, "expected an object, found " + describe(v));
        return false;
    }

    void unknownKeys(const json& object, const std::string& place,
                     std::initializer_list<const char*> known) {
        for (auto it = object.begin(); it != object.end(); ++it) {
            bool isKnown = false;
            for (const char* key : known)
                isKnown = isKnown || it.key() == key;
            if (!isKnown)
                warning(place + "/" + it.key(), "unknown key, ignored (not kept on save)");
        }
    }

  private:
    Issues& issues_;
};

template <typename Item, typename ReadItem>
void readArray(FieldReader& reader, const json& root, const char* key, std::vector<Item>& out,
               ReadItem readItem) {
    const std::string place = std::string("/") + key;
    const json* array = reader.member(root, key, "", false);
    if (!array || array->is_null())
        return;
    if (!array->is_array()) {
        reader.error(place, "expected an array, found " + FieldReader::describe(*array));
        return;
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
        const std::string itemPlace = place + "/" + std::to_string(i);
        const json& value = (*array)[i];
        if (!reader.isObject(value, itemPlace))
            continue;
        Item item{};
        if (readItem(value, itemPlace, item))
            out.push_back(item);
    }
}

void checkFormat(FieldReader& reader, const json& root) {
    if (const json* format = reader.member(root, "format", "", true)) {
        if (!format->is_string() || format->get<std::string>() != "qnav-maze")
            reader.error("/format", "expected \"qnav-maze\", found " + format->dump());
    }
    if (const json* version = reader.member(root, "version", "", true)) {
        if (!version->is_number_integer())
            reader.error("/version", "expected the integer 1, found " + version->dump());
        else if (version->get<long long>() != 1)
            reader.error("/version", "version " + version->dump() +
                                         " is not one this QNav reads (it reads version 1)");
    }
}

}  // namespace

Result<Maze> mazeFromJsonValue(const json& root) {
    Result<Maze> result;
    FieldReader reader(result.issues);
    if (!root.is_object()) {
        reader.error("",
                     "the top level must be a JSON object, found " + FieldReader::describe(root));
        return result;
    }
    Maze maze;
    checkFormat(reader, root);
    if (const json* name = reader.member(root, "name", "", false)) {
        if (name->is_string())
            maze.name = name->get<std::string>();
        else
            reader.error("/name", "expected a string, found " + FieldReader::describe(*name));
    }

    readArray(reader, root, "walls", maze.walls, [&](const json& v, const std::string& p, Wall& w) {
        reader.unknownKeys(v, p, {"from", "to"});
        const json* from = reader.member(v, "from", p, true);
        const json* to = reader.member(v, "to", p, true);
        const bool okFrom = from && reader.point(*from, p + "/from", w.fromM);
        const bool okTo = to && reader.point(*to, p + "/to", w.toM);
        return okFrom && okTo;
    });
    readArray(reader, root, "boxes", maze.boxes, [&](const json& v, const std::string& p, Box& b) {
        reader.unknownKeys(v, p, {"center", "size", "angle_deg"});
        const json* center = reader.member(v, "center", p, true);
        const json* size = reader.member(v, "size", p, true);
        bool ok = center && reader.point(*center, p + "/center", b.centerM);
        ok = (size && reader.point(*size, p + "/size", b.sizeM)) && ok;
        if (const json* angle = reader.member(v, "angle_deg", p, false))
            ok = reader.number(*angle, p + "/angle_deg", 1e6, b.angleDeg) && ok;
        return ok;
    });
    readArray(reader, root, "cones", maze.cones, [&](const json& v, const std::string& p, Cone& c) {
        reader.unknownKeys(v, p, {"center", "radius"});
        const json* center = reader.member(v, "center", p, true);
        bool ok = center && reader.point(*center, p + "/center", c.centerM);
        if (const json* radius = reader.member(v, "radius", p, false))
            ok = reader.number(*radius, p + "/radius", kMaxMazeCoordinateM, c.radiusM) && ok;
        return ok;
    });

    bool haveStart = false, haveExit = false;
    if (const json* start = reader.member(root, "start", "", true)) {
        if (reader.isObject(*start, "/start")) {
            reader.unknownKeys(*start, "/start", {"position", "heading_deg"});
            const json* position = reader.member(*start, "position", "/start", true);
            haveStart =
                position && reader.point(*position, "/start/position", maze.start.positionM);
            if (const json* heading = reader.member(*start, "heading_deg", "/start", false))
                haveStart =
                    reader.number(*heading, "/start/heading_deg", 1e6, maze.start.headingDeg) &&
                    haveStart;
        }
    }
    if (const json* exit = reader.member(root, "exit", "", true)) {
        if (reader.isObject(*exit, "/exit")) {
            reader.unknownKeys(*exit, "/exit", {"min", "max"});
            const json* lo = reader.member(*exit, "min", "/exit", true);
            const json* hi = reader.member(*exit, "max", "/exit", true);
            const bool okLo = lo && reader.point(*lo, "/exit/min", maze.exit.minM);
            const bool okHi = hi && reader.point(*hi, "/exit/max", maze.exit.maxM);
            haveExit = okLo && okHi;
        }
    }

    static const std::set<std::string> known{"format", "version", "name",  "walls",
                                             "boxes",  "cones",   "start", "exit"};
    for (auto it = root.begin(); it != root.end(); ++it)
        if (!known.contains(it.key()))
            maze.extraKeys[it.key()] = it.value();

    if (hasErrors(result.issues))
        return result;
    if (!haveStart || !haveExit)
        return result;
    auto semantic = validateMaze(maze);
    result.issues.insert(result.issues.end(), semantic.begin(), semantic.end());
    if (!hasErrors(result.issues))
        result.value = std::move(maze);
    return result;
}

Result<Maze> parseMazeJson(std::string_view text) {
    Result<Maze> result;
    if (text.size() > kMaxMazeFileBytes) {
        result.issues.push_back({Issue::Severity::Error, "",
                                 "the file is larger than " +
                                     std::to_string(kMaxMazeFileBytes / (1024 * 1024)) +
                                     " MiB; no maze is that large"});
        return result;
    }
    if (auto problem = checkEncoding(text)) {
        result.issues.push_back(*problem);
        return result;
    }
    auto parsed = parseJsonText(text);
    if (!parsed.ok()) {
        result.issues = std::move(parsed.issues);
        return result;
    }
    return mazeFromJsonValue(*parsed);
}

Result<Maze> loadMazeFile(const std::filesystem::path& path) {
    // At most one byte past the limit is read: parseMazeJson says that it is too large.
    const auto text = readFileBytes(path, kMaxMazeFileBytes);
    if (!text.ok())
        return *text.firstError();
    return parseMazeJson(*text);
}

json mazeToJsonValue(const Maze& maze) {
    json root = json::object();
    auto point = [](const Vec2& p) { return json::array({p.x(), p.y()}); };
    root["format"] = "qnav-maze";
    root["version"] = 1;
    root["name"] = maze.name;
    json walls = json::array();
    for (const auto& wall : maze.walls)
        walls.push_back({{"from", point(wall.fromM)}, {"to", point(wall.toM)}});
    root["walls"] = walls;
    json boxes = json::array();
    for (const auto& box : maze.boxes)
        boxes.push_back({{"center", point(box.centerM)},
                         {"size", point(box.sizeM)},
                         {"angle_deg", box.angleDeg}});
    root["boxes"] = boxes;
    json cones = json::array();
    for (const auto& cone : maze.cones)
        cones.push_back({{"center", point(cone.centerM)}, {"radius", cone.radiusM}});
    root["cones"] = cones;
    root["start"] = {{"position", point(maze.start.positionM)},
                     {"heading_deg", maze.start.headingDeg}};
    root["exit"] = {{"min", point(maze.exit.minM)}, {"max", point(maze.exit.maxM)}};
    for (auto it = maze.extraKeys.begin(); it != maze.extraKeys.end(); ++it)
        root[it.key()] = it.value();
    return root;
}

std::string mazeToJson(const Maze& maze) {
    // nlohmann::json sorts object keys, which gives a stable file; the format's readers do not
    // depend on key order.
    return mazeToJsonValue(maze).dump(2) + "\n";
}

void saveMazeFile(const Maze& maze, const std::filesystem::path& path) {
    writeFileAtomically(path, mazeToJson(maze));
}

}  // namespace qnav
