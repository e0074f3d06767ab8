#pragma once
// steps.csv read back by column name, for the tests that replay its rows by hand.

#include <algorithm>
#include <charconv>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace qnav::testing {

/// One CSV row addressed by column name.
class Row {
  public:
    Row(const std::vector<std::string>* header, std::vector<std::string> cells)
        : header_(header), cells_(std::move(cells)) {}

    const std::string& text(const std::string& column) const {
        const auto it = std::find(header_->begin(), header_->end(), column);
        if (it == header_->end())
            throw std::runtime_error("no column " + column);
        return cells_[static_cast<std::size_t>(it - header_->begin())];
    }
    double number(const std::string& column) const {
        const std::string& t = text(column);
        double value = 0.0;
        const auto result = std::from_chars(t.data(), t.data() + t.size(), value);
        if (result.ec != std::errc() || result.ptr != t.data() + t.size())
            throw std::runtime_error(column + ": not a number: \"" + t + "\"");
        return value;
    }
    int integer(const std::string& column) const { return static_cast<int>(number(column)); }
    std::size_t size() const { return cells_.size(); }

  private:
    const std::vector<std::string>* header_;
    std::vector<std::string> cells_;
};

inline std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ','))
        cells.push_back(cell);
    if (!line.empty() && line.back() == ',')
        cells.emplace_back();
    return cells;
}

/// The rows of a whole CSV text under its header (which `header` receives and must outlive them).
inline std::vector<Row> csvRows(const std::string& text, std::vector<std::string>& header) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    header = splitCsvLine(line);
    std::vector<Row> rows;
    while (std::getline(in, line))
        rows.emplace_back(&header, splitCsvLine(line));
    return rows;
}

}  // namespace qnav::testing
