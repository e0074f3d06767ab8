#pragma once
// A micromouse text maze as the tests read it, independently of the importer: its size, its
// walls as unit edges, its S and G cells.

#include "tests/core/maze/GridEdges.h"

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace qnav {

/// What the test reads from a micromouse text grid, independently of the importer.
struct TextGrid {
    int columns = 0;
    int rows = 0;
    std::set<UnitEdge> edges;
    std::vector<std::pair<int, int>> startCells;
    std::vector<std::pair<int, int>> goalCells;
};

/// The grid of a well-formed micromouse text (posts on the first line; cells of any width).
inline TextGrid readTextGrid(const std::string& text) {
    std::vector<std::string> lines;
    std::string line;
    for (char c : text) {
        if (c == '\n') {
            lines.push_back(line);
            line.clear();
        } else if (c != '\r') {
            line += c;
        }
    }
    if (!line.empty())
        lines.push_back(line);
    while (!lines.empty() && lines.back().find_first_not_of(' ') == std::string::npos)
        lines.pop_back();
    TextGrid grid;
    if (lines.empty())
        return grid;
    std::vector<std::size_t> posts;
    for (std::size_t i = 0; i < lines[0].size(); ++i)
        if (lines[0][i] == 'o')
            posts.push_back(i);
    grid.columns = static_cast<int>(posts.size()) - 1;
    grid.rows = static_cast<int>(lines.size() - 1) / 2;
    auto at = [&](std::size_t row, std::size_t column) {
        return column < lines[row].size() ? lines[row][column] : ' ';
    };
    for (std::size_t row = 0; row < lines.size(); ++row) {
        const int fromTop = static_cast<int>(row / 2);
        for (int x = 0; x <= grid.columns; ++x) {
            if (row % 2 == 0 && x < grid.columns && at(row, posts[x] + 1) == '-')
                grid.edges.insert({'h', x, grid.rows - fromTop});
            if (row % 2 == 1 && at(row, posts[x]) == '|')
                grid.edges.insert({'v', x, grid.rows - 1 - fromTop});
            if (row % 2 == 1 && x < grid.columns) {
                for (std::size_t i = posts[x] + 1; i < posts[x + 1]; ++i) {
                    if (at(row, i) == 'S')
                        grid.startCells.push_back({x, grid.rows - 1 - fromTop});
                    if (at(row, i) == 'G')
                        grid.goalCells.push_back({x, grid.rows - 1 - fromTop});
                }
            }
        }
    }
    return grid;
}

}  // namespace qnav
