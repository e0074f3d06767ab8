#include "core/maze/MazeImporters.h"

#include "core/maze/MazeValidator.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace qnav {

namespace {

/// Largest coordinate magnitude of a maze file, metres (the JSON loader's limit).
constexpr double kMaxCoordinateM = 1000.0;
/// Errors listed before an importer stops reading: a binary file would give one per byte.
constexpr std::size_t kMaxListedErrors = 20;
/// Warnings of one kind listed before the rest are summed up in one.
constexpr std::size_t kMaxListedWarnings = 10;

/// Issues in file order, with a cap on errors so that junk input gives a readable list.
class IssueList {
  public:
    void error(std::string place, std::string message) {
        if (full())
            return;
        issues_.push_back({MazeIssue::Severity::Error, std::move(place), std::move(message)});
        if (++errorCount_ == kMaxListedErrors)
            issues_.push_back({MazeIssue::Severity::Error, "",
                               "stopped after " + std::to_string(kMaxListedErrors) +
                                   " errors; further ones are not listed"});
    }
    void warning(std::string place, std::string message) {
        issues_.push_back({MazeIssue::Severity::Warning, std::move(place), std::move(message)});
    }
    bool full() const { return errorCount_ >= kMaxListedErrors; }
    bool hasErrors() const { return errorCount_ > 0; }

    /// The result without a maze (there were errors).
    MazeLoadResult failed() {
        MazeLoadResult result;
        result.issues = std::move(issues_);
        return result;
    }

    /// The result for `maze`: the importer's issues, then the validator's; the maze is kept when
    /// neither found an error.
    MazeLoadResult finish(Maze maze) {
        MazeLoadResult result;
        result.issues = std::move(issues_);
        auto semantic = validateMaze(maze);
        result.issues.insert(result.issues.end(), semantic.begin(), semantic.end());
        if (!qnav::hasErrors(result.issues))
            result.maze = std::move(maze);
        return result;
    }

  private:
    std::vector<MazeIssue> issues_;
    std::size_t errorCount_ = 0;
};

/// "line L, column C", both 1-based, as the JSON loader names places in text.
std::string textPlace(std::size_t lineNumber, std::size_t column) {
    return "line " + std::to_string(lineNumber) + ", column " + std::to_string(column);
}

std::string bytePlace(std::size_t offset) {
    return "byte offset " + std::to_string(offset);
}

/// A character as an error message shows it: 'x', or its byte value when it is not printable.
std::string describeChar(char c) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\t')
        return "a tab";
    if (byte >= 0x20 && byte < 0x7F)
        return std::string("'") + c + "'";
    static const char* const kHex = "0123456789ABCDEF";
    return std::string("the byte 0x") + kHex[byte >> 4] + kHex[byte & 0x0F];
}

/// A number as text with no trailing zeros ("900", "180.5").
std::string formatNumber(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

struct TextLine {
    std::string_view text;   ///< without its line break (and without a '\r' before it)
    std::size_t number = 0;  ///< 1-based
};

/// Calls `visit(line)` for each line of `text`, numbered from `firstNumber`, until it returns
/// false. Lines are visited, not stored: a file of a million newlines costs no memory.
template <typename Visit>
void forEachLine(std::string_view text, std::size_t firstNumber, Visit visit) {
    std::size_t begin = 0, number = firstNumber;
    while (begin <= text.size()) {
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        std::string_view line = text.substr(begin, end - begin);
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        if (!visit(TextLine{line, number++}) || end == text.size())
            return;
        begin = end + 1;
    }
}

std::vector<TextLine> splitLines(std::string_view text, std::size_t firstNumber) {
    std::vector<TextLine> lines;
    forEachLine(text, firstNumber, [&](const TextLine& line) {
        lines.push_back(line);
        return true;
    });
    return lines;
}

bool fileTooLarge(std::size_t size, IssueList& issues) {
    if (size <= kMaxMazeFileBytes)
        return false;
    issues.error("", "the file is larger than " +
                         std::to_string(kMaxMazeFileBytes / (1024 * 1024)) +
                         " MiB; no maze is that large");
    return true;
}

bool cellSizeAcceptable(double cellMm, IssueList& issues) {
    if (std::isfinite(cellMm) && cellMm > 0.0 && cellMm <= kMaxImportCellMm)
        return true;
    issues.error("", "the cell size must be above 0 and at most " + formatNumber(kMaxImportCellMm) +
                         " mm, got " + formatNumber(cellMm));
    return false;
}

// ---- Grids of cells (micromouse text and .maz) ------------------------------------------------

struct Cell {
    int x = 0;  ///< column, from the west
    int y = 0;  ///< row, from the south
};

/// Cells x0..x1 by y0..y1, inclusive.
struct CellRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// The walls of a grid of `columns` x `rows` cells, on the grid lines between them.
class CellWalls {
  public:
    CellWalls(int columns, int rows)
        : columns_(columns),
          rows_(rows),
          horizontal_(static_cast<std::size_t>((rows + 1) * columns), 0),
          vertical_(static_cast<std::size_t>(rows * (columns + 1)), 0) {}

    int columns() const { return columns_; }
    int rows() const { return rows_; }

    /// The wall on horizontal grid line `y` (0 = the south edge, rows = the north edge) along
    /// the side of column `x`.
    bool horizontal(int x, int y) const { return horizontal_[hIndex(x, y)] != 0; }
    void setHorizontal(int x, int y) { horizontal_[hIndex(x, y)] = 1; }
    /// The wall on vertical grid line `x` (0 = the west edge, columns = the east edge) along
    /// the side of row `y`.
    bool vertical(int x, int y) const { return vertical_[vIndex(x, y)] != 0; }
    void setVertical(int x, int y) { vertical_[vIndex(x, y)] = 1; }

  private:
    std::size_t hIndex(int x, int y) const { return static_cast<std::size_t>(y * columns_ + x); }
    std::size_t vIndex(int x, int y) const {
        return static_cast<std::size_t>(y * (columns_ + 1) + x);
    }

    int columns_;
    int rows_;
    std::vector<std::uint8_t> horizontal_;
    std::vector<std::uint8_t> vertical_;
};

/// The centre cell of an odd side, the two centre cells of an even one.
CellRect centreCells(int columns, int rows) {
    return {(columns - 1) / 2, (rows - 1) / 2, columns / 2, rows / 2};
}

/// The grid as a maze: walls merged into straight runs, start in the centre of `start` facing
/// north, the exit over `goal` inset by kExitInsetCellFraction of a cell.
Maze mazeFromCells(const CellWalls& cells, Cell start, CellRect goal, double cellMm) {
    // Whole cells are exact in mm, so one division to metres rounds once: 3 cells of 900 mm are
    // 2.7 m, not 2.7000000000000002.
    auto metres = [&](int cellsAlong, double extraMm = 0.0) {
        return (cellsAlong * cellMm + extraMm) / 1000.0;
    };
    Maze maze;
    for (int y = 0; y <= cells.rows(); ++y) {
        for (int x = 0; x < cells.columns();) {
            if (!cells.horizontal(x, y)) {
                ++x;
                continue;
            }
            const int runStart = x;
            while (x < cells.columns() && cells.horizontal(x, y))
                ++x;
            maze.walls.push_back({{metres(runStart), metres(y)}, {metres(x), metres(y)}});
        }
    }
    for (int x = 0; x <= cells.columns(); ++x) {
        for (int y = 0; y < cells.rows();) {
            if (!cells.vertical(x, y)) {
                ++y;
                continue;
            }
            const int runStart = y;
            while (y < cells.rows() && cells.vertical(x, y))
                ++y;
            maze.walls.push_back({{metres(x), metres(runStart)}, {metres(x), metres(y)}});
        }
    }
    const double halfCellMm = cellMm / 2.0;
    maze.start.positionM = {metres(start.x, halfCellMm), metres(start.y, halfCellMm)};
    maze.start.headingDeg = 90.0;
    // Inset so that the exit does not touch the goal cells' walls.
    const double insetMm = kExitInsetCellFraction * cellMm;
    maze.exit.minM = {metres(goal.x0, insetMm), metres(goal.y0, insetMm)};
    maze.exit.maxM = {metres(goal.x1 + 1, -insetMm), metres(goal.y1 + 1, -insetMm)};
    return maze;
}

std::string describeGrid(const char* format, int columns, int rows, double cellMm) {
    return std::string(format) + ", " + std::to_string(columns) + " x " + std::to_string(rows) +
           " cells of " + formatNumber(cellMm) + " mm";
}

bool gridFitsCoordinateLimit(int columns, int rows, double cellMm, IssueList& issues) {
    const double extentM = std::max(columns, rows) * cellMm / 1000.0;
    if (extentM <= kMaxCoordinateM)
        return true;
    issues.error("", "the maze would be " + formatNumber(extentM) + " m across, beyond the " +
                         formatNumber(kMaxCoordinateM) + " m of a maze file; use smaller cells");
    return false;
}

// ---- Micromouse text ---------------------------------------------------------------------------
//
// The text maze of the micromouse community (and of the mms simulator), north up, e.g. 2 x 2
// cells with the start bottom-left and the goal top-right:
//
//     o---o---o        'o'   a post, at every grid corner ('+' is read as a post too)
//     |     G |        "---" a wall between two posts: dashes over the whole gap, or spaces
//     o   o   o        '|'   a wall between two rows of posts, in a post's column, or a space
//     | S |   |        'S'   the start cell, 'G' a goal cell (anywhere inside the cell)
//     o---o---o
//
// Rows of posts and rows of cells alternate, starting and ending with posts. The columns of the
// posts come from the top row and hold in every row; the gap between two posts (3 characters
// above) may be of any width. Trailing spaces may be missing; blank lines around the maze are
// ignored.

bool isPost(char c) {
    return c == 'o' || c == '+';
}

class MicromouseParser {
  public:
    MicromouseParser(std::string_view text, IssueList& issues) : issues_(issues) {
        // Blank lines before and after the maze are ignored (a trailing newline makes one).
        constexpr std::string_view kSpace = " \t\r\n";
        const std::size_t firstChar = text.find_first_not_of(kSpace);
        if (firstChar == std::string_view::npos)
            return;
        const std::size_t lastChar = text.find_last_not_of(kSpace);
        const std::size_t newlineBefore = text.rfind('\n', firstChar);
        const std::size_t begin = newlineBefore == std::string_view::npos ? 0 : newlineBefore + 1;
        const std::size_t end = std::min(text.find('\n', lastChar), text.size());
        firstLineNumber_ =
            1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + begin, '\n'));
        body_ = text.substr(begin, end - begin);
        bodyLineCount_ = 1 + static_cast<std::size_t>(std::count(body_.begin(), body_.end(), '\n'));
    }

    /// Reads the grid; false when there were errors.
    bool parse() {
        if (body_.empty()) {
            issues_.error(textPlace(1, 1), "the file holds no maze (it is empty or blank)");
            return false;
        }
        std::string_view topText = body_.substr(0, body_.find('\n'));
        if (topText.ends_with('\r'))
            topText.remove_suffix(1);
        if (!readPostColumns({topText, firstLineNumber_}))
            return false;
        // Checked before the lines are split, so that a huge file is refused at once.
        const std::size_t maxGridLines = 2 * static_cast<std::size_t>(kMaxImportGridCells) + 1;
        if (bodyLineCount_ > maxGridLines) {
            issues_.error(textPlace(firstLineNumber_ + maxGridLines, 1),
                          "more than " + std::to_string(kMaxImportGridCells) + " rows of cells");
            return false;
        }
        lines_ = splitLines(body_, firstLineNumber_);
        const std::size_t gridLines = lines_.size();
        if (gridLines % 2 == 0) {
            issues_.error(textPlace(lines_.back().number + 1, 1),
                          "the maze ends after a row of cells: expected a closing row of posts");
            return false;
        }
        if (gridLines < 3) {
            issues_.error(textPlace(lines_.front().number + 1, 1),
                          "the maze has a row of posts only: expected rows of cells below it");
            return false;
        }
        rows_ = static_cast<int>((gridLines - 1) / 2);
        cells_.emplace(columns(), rows_);
        for (std::size_t k = 0; k < gridLines && !issues_.full(); ++k) {
            const TextLine& line = lines_[k];
            // Grid line k from the top: post row k / 2 is horizontal grid line rows - k / 2.
            if (k % 2 == 0)
                readPostRow(line, rows_ - static_cast<int>(k / 2));
            else
                readCellRow(line, rows_ - 1 - static_cast<int>(k / 2));
        }
        return !issues_.hasErrors();
    }

    int columns() const { return static_cast<int>(postColumns_.size()) - 1; }
    int rows() const { return rows_; }
    const CellWalls& cells() const { return *cells_; }
    const std::optional<Cell>& startCell() const { return start_; }
    const std::vector<Cell>& goalCells() const { return goals_; }

  private:
    static char at(const TextLine& line, std::size_t column) {
        return column < line.text.size() ? line.text[column] : ' ';
    }

    void error(const TextLine& line, std::size_t column, std::string message) {
        issues_.error(textPlace(line.number, column + 1), std::move(message));
    }

    bool readPostColumns(const TextLine& top) {
        if (!isPost(at(top, 0))) {
            error(top, 0,
                  "a micromouse maze starts with a row of posts: expected 'o', found " +
                      describeChar(at(top, 0)));
            return false;
        }
        for (std::size_t i = 0; i < top.text.size(); ++i) {
            const char c = top.text[i];
            if (isPost(c)) {
                postColumns_.push_back(i);
            } else if (c != '-' && c != ' ') {
                error(top, i,
                      "expected a post 'o', a wall '-' or a space, found " + describeChar(c));
                return false;
            }
            if (postColumns_.size() > static_cast<std::size_t>(kMaxImportGridCells) + 1) {
                error(top, i,
                      "more than " + std::to_string(kMaxImportGridCells) + " columns of cells");
                return false;
            }
        }
        const std::size_t lastNonSpace = top.text.find_last_not_of(' ');
        if (postColumns_.size() < 2 || postColumns_.back() != lastNonSpace) {
            error(top, lastNonSpace + 1,
                  "the top row of posts must end with a post 'o' and hold at least one cell");
            return false;
        }
        for (std::size_t p = 1; p < postColumns_.size(); ++p) {
            if (postColumns_[p] - postColumns_[p - 1] < 2) {
                error(top, postColumns_[p], "two posts side by side leave no room for a cell");
                return false;
            }
        }
        return true;
    }

    void checkRightEdge(const TextLine& line) {
        const std::size_t width = postColumns_.back() + 1;
        if (line.text.size() <= width)
            return;
        const std::size_t extra = line.text.find_first_not_of(' ', width);
        if (extra != std::string_view::npos)
            error(line, extra,
                  "text beyond the maze's right edge (the top row ends at column " +
                      std::to_string(width) + "), found " + describeChar(line.text[extra]));
    }

    void readPostRow(const TextLine& line, int gridLineY) {
        for (std::size_t column : postColumns_)
            if (!isPost(at(line, column)))
                error(line, column, "expected a post 'o', found " + describeChar(at(line, column)));
        for (int x = 0; x < columns(); ++x) {
            const std::size_t from = postColumns_[x] + 1, to = postColumns_[x + 1];
            const char kind = at(line, from);
            bool consistent = true;
            for (std::size_t i = from; i < to && consistent; ++i) {
                const char c = at(line, i);
                if (c != '-' && c != ' ') {
                    error(line, i, "expected a wall '-' or a space, found " + describeChar(c));
                    consistent = false;
                } else if (c != kind) {
                    error(line, i,
                          "a wall fills the whole gap between two posts (\"---\") or is absent");
                    consistent = false;
                }
            }
            if (consistent && kind == '-')
                cells_->setHorizontal(x, gridLineY);
        }
        checkRightEdge(line);
    }

    void readCellRow(const TextLine& line, int cellY) {
        for (std::size_t p = 0; p < postColumns_.size(); ++p) {
            const char c = at(line, postColumns_[p]);
            if (c == '|')
                cells_->setVertical(static_cast<int>(p), cellY);
            else if (c != ' ')
                error(line, postColumns_[p],
                      "expected a wall '|' or a space, found " + describeChar(c));
        }
        for (int x = 0; x < columns(); ++x) {
            bool goal = false;
            for (std::size_t i = postColumns_[x] + 1; i < postColumns_[x + 1]; ++i) {
                const char c = at(line, i);
                if (c == 'S') {
                    markStart(line, i, {x, cellY});
                } else if (c == 'G') {
                    goal = true;
                } else if (c != ' ') {
                    error(line, i,
                          "expected a space, 'S' or 'G' in a cell, found " + describeChar(c));
                }
            }
            if (goal)
                goals_.push_back({x, cellY});
        }
        checkRightEdge(line);
    }

    void markStart(const TextLine& line, std::size_t column, Cell cell) {
        if (start_) {
            if (start_->x == cell.x && start_->y == cell.y)
                return;
            error(line, column, "a second S cell (the first is at " + startPlace_ + ")");
            return;
        }
        start_ = cell;
        startPlace_ = textPlace(line.number, column + 1);
    }

    IssueList& issues_;
    std::string_view body_;  ///< the text from the maze's top row to its bottom row
    std::size_t firstLineNumber_ = 1;
    std::size_t bodyLineCount_ = 0;
    std::vector<TextLine> lines_;  ///< the lines of body_
    std::vector<std::size_t> postColumns_;
    int rows_ = 0;
    std::optional<CellWalls> cells_;
    std::optional<Cell> start_;
    std::string startPlace_;
    std::vector<Cell> goals_;
};

// ---- ARIA .map ---------------------------------------------------------------------------------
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

struct Token {
    std::string_view text;
    std::size_t column = 0;  ///< 0-based
};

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

class AriaParser {
  public:
    AriaParser(std::string_view text, double scale, IssueList& issues)
        : text_(text), scale_(scale), issues_(issues) {}

    /// Reads the map; false when there were errors.
    bool parse() {
        if (const std::size_t nul = text_.find('\0'); nul != std::string_view::npos) {
            std::size_t line = 1, column = 1;
            for (std::size_t i = 0; i < nul; ++i) {
                column = text_[i] == '\n' ? 1 : column + 1;
                line += text_[i] == '\n' ? 1 : 0;
            }
            issues_.error(textPlace(line, column), "a NUL byte: this is not a text map file");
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
        double value = 0.0;
        const char* begin = token.text.data();
        const char* end = begin + token.text.size();
        const auto parsed = std::from_chars(begin, end, value);
        if (parsed.ec != std::errc() || parsed.ptr != end || !std::isfinite(value)) {
            error(line, token,
                  std::string("expected a number (") + what + "), found \"" +
                      std::string(token.text.substr(0, 40)) + "\"");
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
        if (!(std::abs(metres) <= kMaxCoordinateM)) {
            error(line, token,
                  "the coordinate " + std::string(token.text) + " mm is " + formatNumber(metres) +
                      " m, beyond the +-" + formatNumber(kMaxCoordinateM) + " m of a maze file");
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
            std::size_t count = 0;
            const char* begin = tokens[1].text.data();
            const char* end = begin + tokens[1].text.size();
            const auto parsed = std::from_chars(begin, end, count);
            if (parsed.ec != std::errc() || parsed.ptr != end) {
                error(line, tokens[1],
                      "expected a whole number of lines, found \"" +
                          std::string(tokens[1].text.substr(0, 40)) + "\"");
                return;
            }
            declaredLineCount_ = count;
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
    IssueList& issues_;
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

/// Reads at most kMaxMazeFileBytes + 1 bytes of `path` (enough to tell that it is too large).
std::optional<std::string> readFileBytes(const std::filesystem::path& path, IssueList& issues) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) {
        issues.error("", "no such file");
        return std::nullopt;
    }
    if (std::filesystem::is_directory(path, error)) {
        issues.error("", "is a directory, not a maze file");
        return std::nullopt;
    }
    std::ifstream stream(path, std::ios::binary);
    if (!stream) {
        issues.error("", "cannot open the file for reading");
        return std::nullopt;
    }
    std::string bytes(kMaxMazeFileBytes + 1, '\0');
    stream.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<std::size_t>(stream.gcount()));
    if (stream.bad()) {
        issues.error("", "cannot read the file");
        return std::nullopt;
    }
    return bytes;
}

}  // namespace

std::string_view mazeFileFormatName(MazeFileFormat format) {
    switch (format) {
        case MazeFileFormat::QnavJson:
            return "json";
        case MazeFileFormat::MicromouseText:
            return "micromouse";
        case MazeFileFormat::MazBinary:
            return "maz";
        case MazeFileFormat::AriaMap:
            return "aria";
    }
    return "json";
}

std::optional<MazeFileFormat> mazeFileFormatFromName(std::string_view name) {
    if (name == "json" || name == "qnav")
        return MazeFileFormat::QnavJson;
    if (name == "micromouse")
        return MazeFileFormat::MicromouseText;
    if (name == "maz")
        return MazeFileFormat::MazBinary;
    if (name == "aria")
        return MazeFileFormat::AriaMap;
    return std::nullopt;
}

std::optional<MazeFileFormat> mazeFileFormatFromExtension(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".json")
        return MazeFileFormat::QnavJson;
    if (extension == ".txt")
        return MazeFileFormat::MicromouseText;
    if (extension == ".maz")
        return MazeFileFormat::MazBinary;
    if (extension == ".map")
        return MazeFileFormat::AriaMap;
    return std::nullopt;
}

MazeLoadResult importMicromouseText(std::string_view text, double cellMm) {
    IssueList issues;
    if (!cellSizeAcceptable(cellMm, issues) || fileTooLarge(text.size(), issues))
        return issues.failed();
    MicromouseParser parser(text, issues);
    if (!parser.parse())
        return issues.failed();
    if (!gridFitsCoordinateLimit(parser.columns(), parser.rows(), cellMm, issues))
        return issues.failed();

    Cell start{0, 0};
    if (parser.startCell())
        start = *parser.startCell();
    else
        issues.warning("", "no S cell: the robot starts in the bottom-left cell, facing north");

    CellRect goal = centreCells(parser.columns(), parser.rows());
    const auto& goals = parser.goalCells();
    if (goals.empty()) {
        issues.warning("", "no G cell: the exit covers the centre cells");
    } else {
        goal = {goals[0].x, goals[0].y, goals[0].x, goals[0].y};
        for (const Cell& cell : goals) {
            goal.x0 = std::min(goal.x0, cell.x);
            goal.y0 = std::min(goal.y0, cell.y);
            goal.x1 = std::max(goal.x1, cell.x);
            goal.y1 = std::max(goal.y1, cell.y);
        }
        const auto area =
            static_cast<std::size_t>((goal.x1 - goal.x0 + 1) * (goal.y1 - goal.y0 + 1));
        if (goals.size() != area)
            issues.warning("",
                           "the G cells do not fill a rectangle: the exit covers the "
                           "rectangle around them");
    }
    Maze maze = mazeFromCells(parser.cells(), start, goal, cellMm);
    maze.name = "Micromouse maze";
    maze.extraKeys["description"] =
        describeGrid("micromouse text maze", parser.columns(), parser.rows(), cellMm);
    return issues.finish(std::move(maze));
}

MazeLoadResult importMazBytes(std::string_view bytes, double cellMm) {
    IssueList issues;
    if (!cellSizeAcceptable(cellMm, issues))
        return issues.failed();
    if (bytes.size() < kMazFileBytes) {
        issues.error(
            bytePlace(bytes.size()),
            (bytes.empty() ? std::string("the file is empty")
                           : "the file ends after " + std::to_string(bytes.size()) + " bytes") +
                "; a .maz maze has " + std::to_string(kMazFileBytes) +
                " (16 x 16 cells, one byte each)");
        return issues.failed();
    }
    if (bytes.size() > kMazFileBytes) {
        issues.error(bytePlace(kMazFileBytes),
                     "the file holds " + std::to_string(bytes.size()) + " bytes; a .maz maze has " +
                         std::to_string(kMazFileBytes) + " (16 x 16 cells, one byte each)");
        return issues.failed();
    }
    auto byteAt = [&](int x, int y) {
        return static_cast<unsigned char>(bytes[static_cast<std::size_t>(x * kMazGridCells + y)]);
    };
    auto offsetOf = [](int x, int y) { return static_cast<std::size_t>(x * kMazGridCells + y); };
    constexpr unsigned kNorth = 1, kEast = 2, kSouth = 4, kWest = 8;

    CellWalls cells(kMazGridCells, kMazGridCells);
    std::size_t oneSided = 0, highBits = 0, firstHighBits = 0;
    auto cellName = [&](int x, int y) {
        return "cell (" + std::to_string(x) + ", " + std::to_string(y) + ")";
    };
    // A wall that only one of its two cells records is kept: it is a wall seen from one side.
    auto reportOneSided = [&](int x, int y, int otherX, int otherY, const char* side) {
        if (++oneSided <= kMaxListedWarnings)
            issues.warning(bytePlace(offsetOf(x, y)),
                           cellName(x, y) + " has a " + side + " wall that " +
                               cellName(otherX, otherY) + " (" +
                               bytePlace(offsetOf(otherX, otherY)) + ") lacks; kept");
    };
    for (int x = 0; x < kMazGridCells; ++x) {
        for (int y = 0; y < kMazGridCells; ++y) {
            const unsigned cell = byteAt(x, y);
            if (cell & kNorth)
                cells.setHorizontal(x, y + 1);
            if (cell & kEast)
                cells.setVertical(x + 1, y);
            if (cell & kSouth)
                cells.setHorizontal(x, y);
            if (cell & kWest)
                cells.setVertical(x, y);
            if ((cell & 0xF0u) != 0 && highBits++ == 0)
                firstHighBits = offsetOf(x, y);
            if (y + 1 < kMazGridCells) {
                const bool north = (cell & kNorth) != 0;
                if (north != ((byteAt(x, y + 1) & kSouth) != 0)) {
                    if (north)
                        reportOneSided(x, y, x, y + 1, "north");
                    else
                        reportOneSided(x, y + 1, x, y, "south");
                }
            }
            if (x + 1 < kMazGridCells) {
                const bool east = (cell & kEast) != 0;
                if (east != ((byteAt(x + 1, y) & kWest) != 0)) {
                    if (east)
                        reportOneSided(x, y, x + 1, y, "east");
                    else
                        reportOneSided(x + 1, y, x, y, "west");
                }
            }
        }
    }
    if (oneSided > kMaxListedWarnings)
        issues.warning("", std::to_string(oneSided - kMaxListedWarnings) +
                               " more walls are set in one cell only; all are kept");
    if (highBits > 0)
        issues.warning(bytePlace(firstHighBits),
                       std::to_string(highBits) +
                           " bytes have bits 4-7 set; they are not walls and are ignored");

    Maze maze = mazeFromCells(cells, {0, 0}, centreCells(kMazGridCells, kMazGridCells), cellMm);
    maze.name = "Micromouse maze";
    maze.extraKeys["description"] =
        describeGrid(".maz binary maze", kMazGridCells, kMazGridCells, cellMm);
    return issues.finish(std::move(maze));
}

MazeLoadResult importAriaMap(std::string_view text, double scale) {
    IssueList issues;
    if (!(std::isfinite(scale) && scale > 0.0 && scale <= 1000.0)) {
        issues.error("", "the scale must be above 0 and at most 1000, got " + formatNumber(scale));
        return issues.failed();
    }
    if (fileTooLarge(text.size(), issues))
        return issues.failed();
    if (text.empty()) {
        issues.error(textPlace(1, 1), "the file is empty");
        return issues.failed();
    }
    AriaParser parser(text, scale, issues);
    if (!parser.parse())
        return issues.failed();
    Maze maze;
    maze.name = "ARIA map";
    maze.walls = parser.walls();
    maze.start = parser.start();
    const Vec2 half{kAriaGoalSquareM / 2.0, kAriaGoalSquareM / 2.0};
    maze.exit = {parser.goalM() - half, parser.goalM() + half};
    maze.extraKeys["description"] =
        "ARIA map, " + std::to_string(maze.walls.size()) + " lines, scale " + formatNumber(scale);
    return issues.finish(std::move(maze));
}

MazeLoadResult importMazeFile(const std::filesystem::path& path, const MazeImportOptions& options) {
    const auto format = options.format ? options.format : mazeFileFormatFromExtension(path);
    if (format == MazeFileFormat::QnavJson)
        return loadMazeFile(path);
    IssueList issues;
    if (!format) {
        issues.error("", "cannot tell the maze format from the extension \"" +
                             path.extension().string() +
                             "\" (.json, .txt micromouse, .maz, .map ARIA)");
        return issues.failed();
    }
    const auto bytes = readFileBytes(path, issues);
    if (!bytes)
        return issues.failed();
    MazeLoadResult result;
    switch (*format) {
        case MazeFileFormat::MicromouseText:
            result = importMicromouseText(*bytes, options.cellMm);
            break;
        case MazeFileFormat::MazBinary:
            result = importMazBytes(*bytes, options.cellMm);
            break;
        case MazeFileFormat::AriaMap:
            result = importAriaMap(*bytes, options.scale);
            break;
        case MazeFileFormat::QnavJson:
            break;
    }
    if (result.maze) {
        result.maze->name = path.stem().string();
        result.maze->extraKeys["description"] =
            "Imported from " + path.filename().string() + ": " +
            result.maze->extraKeys.value("description", std::string());
    }
    return result;
}

}  // namespace qnav
