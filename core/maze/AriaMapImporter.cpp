// The ARIA map importer (importAriaMap, declared in MazeImporters.h).
//
// The map files of ARIA and MobileSim (millimetres, degrees counter-clockwise from +x). QNav reads
// the LINES section and the start and goal cairns; the rest of the header and the DATA points
// (laser scan samples) are skipped:
//
//     2D-Map
//     LineMinPos: -1000 -1000                           bounds of the lines (optional)
//     LineMaxPos: 5000 4000
//     NumLines: 2                                       count of the lines (optional, checked)
//     Cairn: RobotHome 0 0 90 "" ICON "home"            start: x y heading
//     Cairn: GoalWithHeading 4000 3000 0 "" ICON "exit" exit: x y (or "Cairn: Goal x y th ...")
//     LINES
//     -1000 -1000 5000 -1000                            one wall per line: x1 y1 x2 y2
//     5000 -1000 5000 4000
//     DATA                                              points follow (ignored)
//     1200 340

#include "core/common/TextPlace.h"
#include "core/maze/ImportIssueList.h"
#include "core/maze/MazeImporters.h"
#include "core/maze/MazeValidator.h"
#include "core/maze/SixSignificantDigits.h"
#include "core/maze/TextLines.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace qnav {

namespace {

using importing::forEachLine;
using importing::formatSixSignificantDigits;
using importing::ImportIssueList;
using importing::kMaxListedWarnings;
using importing::TextLine;

/// A word of a map line (separated by spaces or tabs) and where it starts.
struct Token {
    std::string_view text;
    std::size_t column = 0;  ///< 0-based
};

/// The token in double quotes, cut after 40 characters, as a message shows what it found.
std::string quoted(const Token& token) {
    return "\"" + std::string(token.text.substr(0, 40)) + "\"";
}

/// `text` as a number of type T when all of it is one (std::from_chars: no sign '+', no spaces,
/// in range of T), else none.
template <typename T>
std::optional<T> parseWhole(std::string_view text) {
    T value{};
    const char* end = text.data() + text.size();
    const auto parsed = std::from_chars(text.data(), end, value);
    if (parsed.ec != std::errc() || parsed.ptr != end)
        return std::nullopt;
    return value;
}

std::vector<Token> splitTokens(std::string_view line) {
    std::vector<Token> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
            ++i;
        if (i == line.size())
            break;
        const std::size_t begin = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t')
            ++i;
        tokens.push_back({line.substr(begin, i - begin), begin});
    }
    return tokens;
}

/// Reads the LINES section and the start and goal cairns of an ARIA map.
class AriaMapImporter {
  public:
    AriaMapImporter(std::string_view text, double scale, ImportIssueList& issues)
        : text_(text), scale_(scale), issues_(issues) {}

    /// Reads the map; false when there were errors.
    bool parse() {
        if (const std::size_t nul = text_.find('\0'); nul != std::string_view::npos) {
            issues_.error(textPlaceOfOffset(text_, nul), "a NUL byte: this is not a text map file");
            return false;
        }
        bool sawFirstLine = false;
        forEachLine(text_, 1, [&](const TextLine& line) {
            if (issues_.full())
                return false;
            const auto tokens = splitTokens(line.text);
            if (tokens.empty())
                return true;
            if (!sawFirstLine) {
                sawFirstLine = true;
                if (tokens[0].text.starts_with("2D-Map"))
                    return true;
                issues_.warning(textPlace(line.number, tokens[0].column + 1),
                                "an ARIA map starts with \"2D-Map\"; read as one anyway");
            }
            readLine(line, tokens);
            return true;
        });
        if (issues_.full())
            return false;
        if (!sawLinesSection_)
            issues_.error("",
                          "no LINES section: QNav imports a map's lines (a line \"LINES\", "
                          "then one \"x1 y1 x2 y2\" in mm per wall)");
        if (!goal_)
            issues_.error("",
                          "the map has no goal: add a line \"Cairn: Goal X Y 0 \"\" ICON "
                          "\"exit\"\" (X and Y in mm) where the exit should be");
        // What is missing from a map that has errors anyway is not worth a warning.
        if (issues_.hasErrors())
            return false;
        if (lineCount_ == 0)
            issues_.warning(textPlace(linesSectionLine_, 1), "the LINES section holds no lines");
        if (zeroLengthLines_ > kMaxListedWarnings)
            issues_.warning("", std::to_string(zeroLengthLines_ - kMaxListedWarnings) +
                                    " more lines of zero length skipped");
        if (declaredLineCount_ && *declaredLineCount_ != lineCount_)
            issues_.warning(declaredLineCountPlace_,
                            "NumLines says " + std::to_string(*declaredLineCount_) +
                                " but the LINES section holds " + std::to_string(lineCount_));
        if (!start_)
            issues_.warning("",
                            "no \"Cairn: RobotHome\": the robot starts at the origin, "
                            "heading 0 deg");
        return true;
    }

    const std::vector<Wall>& walls() const { return walls_; }
    StartPose start() const { return start_.value_or(StartPose{{0.0, 0.0}, 0.0}); }
    Vec2 goalM() const { return goal_.value_or(Vec2{0.0, 0.0}); }

  private:
    enum class Section { Header, Lines, Data };

    void error(const TextLine& line, const Token& token, std::string message) {
        issues_.error(textPlace(line.number, token.column + 1), std::move(message));
    }

    /// The token as a finite number; records an error naming `what` otherwise.
    std::optional<double> number(const TextLine& line, const Token& token, const char* what) {
        const auto value = parseWhole<double>(token.text);
        if (!value || !std::isfinite(*value)) {
            error(line, token,
                  std::string("expected a number (") + what + "), found " + quoted(token));
            return std::nullopt;
        }
        return value;
    }

    /// The token, a map coordinate in mm, as metres after scaling; checked against the limit.
    std::optional<double> coordinateM(const TextLine& line, const Token& token, const char* what) {
        const auto mm = number(line, token, what);
        if (!mm)
            return std::nullopt;
        const double metres = *mm * scale_ / 1000.0;
        if (!(std::abs(metres) <= kMaxMazeCoordinateM)) {
            error(line, token,
                  "the coordinate " + std::string(token.text) + " mm is " +
                      formatSixSignificantDigits(metres) + " m, beyond the +-" +
                      formatSixSignificantDigits(kMaxMazeCoordinateM) + " m of a maze file");
            return std::nullopt;
        }
        return metres;
    }

    std::optional<Vec2> pointM(const TextLine& line, const std::vector<Token>& tokens,
                               std::size_t first, const char* what) {
        if (tokens.size() < first + 2) {
            issues_.error(textPlace(line.number, line.text.size() + 1),
                          std::string("expected x and y in mm (") + what + ")");
            return std::nullopt;
        }
        const auto x = coordinateM(line, tokens[first], what);
        const auto y = coordinateM(line, tokens[first + 1], what);
        if (!x || !y)
            return std::nullopt;
        return Vec2{*x, *y};
    }

    void readLine(const TextLine& line, const std::vector<Token>& tokens) {
        const std::string_view keyword = tokens[0].text;
        if (keyword == "LINES") {
            section_ = Section::Lines;
            if (!sawLinesSection_)
                linesSectionLine_ = line.number;
            sawLinesSection_ = true;
            return;
        }
        if (keyword == "DATA") {
            section_ = Section::Data;
            return;
        }
        if (keyword == "Cairn:") {
            readCairn(line, tokens);
            return;
        }
        switch (section_) {
            case Section::Header:
                readHeader(line, tokens);
                break;
            case Section::Lines:
                readWall(line, tokens);
                break;
            case Section::Data:
                break;  // laser points: not walls
        }
    }

    void readHeader(const TextLine& line, const std::vector<Token>& tokens) {
        const std::string_view keyword = tokens[0].text;
        if (keyword == "NumLines:") {
            if (tokens.size() < 2) {
                issues_.error(textPlace(line.number, line.text.size() + 1),
                              "expected the number of lines after NumLines:");
                return;
            }
            const auto count = parseWhole<std::size_t>(tokens[1].text);
            if (!count) {
                error(line, tokens[1],
                      "expected a whole number of lines, found " + quoted(tokens[1]));
                return;
            }
            declaredLineCount_ = *count;
            declaredLineCountPlace_ = textPlace(line.number, tokens[1].column + 1);
        } else if (keyword == "LineMinPos:" || keyword == "LineMaxPos:") {
            // Only checked: the walls themselves give the maze's extent.
            pointM(line, tokens, 1, "the bounds of the lines");
        }
        // Other header keys (MinPos:, Resolution:, MapInfo:, ...) say nothing about walls.
    }

    void readWall(const TextLine& line, const std::vector<Token>& tokens) {
        if (tokens.size() != 4) {
            const std::string message =
                "a line of the LINES section holds 4 numbers, x1 y1 x2 y2 in mm; found " +
                std::to_string(tokens.size()) + (tokens.size() == 1 ? " word" : " words");
            if (tokens.size() > 4)
                error(line, tokens[4], message);
            else
                issues_.error(textPlace(line.number, line.text.size() + 1), message);
            return;
        }
        if (++lineCount_ > kMaxAriaLines) {
            if (lineCount_ == kMaxAriaLines + 1)
                error(line, tokens[0],
                      "more than " + std::to_string(kMaxAriaLines) + " lines; QNav reads fewer");
            return;
        }
        const auto from = pointM(line, tokens, 0, "x1 y1");
        const auto to = pointM(line, tokens, 2, "x2 y2");
        if (!from || !to)
            return;
        if ((*to - *from).norm() < kMinWallLengthM) {
            // Scan-derived maps can hold many; the first few are named, the rest counted.
            if (++zeroLengthLines_ <= kMaxListedWarnings)
                issues_.warning(textPlace(line.number, tokens[0].column + 1),
                                "a line of zero length (its ends coincide): skipped");
            return;
        }
        walls_.push_back({*from, *to});
    }

    void readCairn(const TextLine& line, const std::vector<Token>& tokens) {
        if (tokens.size() < 2)
            return;
        const std::string_view kind = tokens[1].text;
        const bool isHome = kind == "RobotHome";
        const bool isGoal = kind == "Goal" || kind == "GoalWithHeading";
        if (!isHome && !isGoal)
            return;  // docks, forbidden lines, ...: not part of a maze
        const std::string place = textPlace(line.number, tokens[0].column + 1);
        const auto position = pointM(line, tokens, 2, isHome ? "the start" : "the goal");
        if (!position)
            return;
        if (isGoal) {
            // The exit is a square around the goal: all of it must fit in a maze file, or the
            // imported maze could not be saved and opened again.
            const double reachM = kMaxMazeCoordinateM - kAriaGoalSquareM / 2.0;
            if (std::abs(position->x()) > reachM || std::abs(position->y()) > reachM) {
                issues_.error(place, "the goal's exit square (" +
                                         formatSixSignificantDigits(kAriaGoalSquareM) +
                                         " m wide) would reach beyond the +-" +
                                         formatSixSignificantDigits(kMaxMazeCoordinateM) +
                                         " m of a maze file");
                return;
            }
            if (goal_) {
                issues_.warning(place,
                                "another goal: the exit is around the first, at " + goalPlace_);
                return;
            }
            goal_ = *position;
            goalPlace_ = place;
            return;
        }
        double headingDeg = 0.0;
        if (tokens.size() > 4) {
            const auto heading = number(line, tokens[4], "the start heading in degrees");
            if (!heading)
                return;
            if (std::abs(*heading) > 1e6) {
                error(line, tokens[4], "the start heading is beyond +-1e6 degrees");
                return;
            }
            headingDeg = *heading;
        }
        if (start_) {
            issues_.warning(place,
                            "another RobotHome: the robot starts at the first, at " + startPlace_);
            return;
        }
        start_ = StartPose{*position, headingDeg};
        startPlace_ = place;
    }

    std::string_view text_;
    double scale_;
    ImportIssueList& issues_;
    Section section_ = Section::Header;
    bool sawLinesSection_ = false;
    std::size_t linesSectionLine_ = 0;
    std::size_t lineCount_ = 0;
    std::size_t zeroLengthLines_ = 0;
    std::optional<std::size_t> declaredLineCount_;
    std::string declaredLineCountPlace_;
    std::vector<Wall> walls_;
    std::optional<StartPose> start_;
    std::string startPlace_;
    std::optional<Vec2> goal_;
    std::string goalPlace_;
};

}  // namespace

Result<Maze> importAriaMap(std::string_view text, double scale) {
    ImportIssueList issues;
    if (!(std::isfinite(scale) && scale > 0.0 && scale <= 1000.0)) {
        issues.error("", "the scale must be above 0 and at most 1000, got " +
                             formatSixSignificantDigits(scale));
        return issues.failed();
    }
    if (issues.fileTooLarge(text.size()))
        return issues.failed();
    if (text.empty()) {
        issues.error(textPlace(1, 1), "the file is empty");
        return issues.failed();
    }
    AriaMapImporter map(text, scale, issues);
    if (!map.parse())
        return issues.failed();
    Maze maze;
    maze.name = "ARIA map";
    maze.walls = map.walls();
    maze.start = map.start();
    const Vec2 half{kAriaGoalSquareM / 2.0, kAriaGoalSquareM / 2.0};
    maze.exit = {map.goalM() - half, map.goalM() + half};
    maze.extraKeys["description"] = "ARIA map, " + std::to_string(maze.walls.size()) +
                                    " lines, scale " + formatSixSignificantDigits(scale);
    return issues.finish(std::move(maze));
}

}  // namespace qnav
