#include "core/experiments/SweepGrid.h"

#include "core/common/NumberFormat.h"
#include "core/config/ParamRegistry.h"

#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

namespace qnav {

namespace {

std::optional<double> parseFinite(const std::string& text) {
    double value = 0.0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() ||
        !std::isfinite(value))
        return std::nullopt;
    return value;
}

/// Digits after the decimal point in a number's text ("0.25" 2, "3" 0, "1e-3" 3).
int decimalsOf(const std::string& text) {
    const auto exponent = text.find_first_of("eE");
    const std::string mantissa = text.substr(0, exponent);
    const auto point = mantissa.find('.');
    int decimals = point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
    if (exponent != std::string::npos)
        decimals -= std::stoi(text.substr(exponent + 1));
    return std::max(0, decimals);
}

std::vector<std::string> splitOn(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const auto end = text.find(separator, start);
        parts.push_back(text.substr(start, end - start));
        if (end == std::string::npos)
            return parts;
        start = end + 1;
    }
}

Result<std::vector<std::string>> rangeValues(const std::string& key,
                                             const std::vector<std::string>& parts) {
    const auto from = parseFinite(parts[0]), to = parseFinite(parts[1]),
               step = parseFinite(parts[2]);
    if (!from || !to || !step)
        return errorAt(key, "expected A:B:STEP with numbers, got \"" + parts[0] + ":" + parts[1] +
                                ":" + parts[2] + "\"");
    if (!(*step > 0.0))
        return errorAt(key, "the step must be above 0");
    if (*to < *from)
        return errorAt(key, "the range " + parts[0] + ":" + parts[1] + " is empty (B is below A)");
    const double count = std::floor((*to - *from) / *step + 1e-9) + 1.0;
    if (count > static_cast<double>(kMaxSweepValues))
        return errorAt(key, "more than " + std::to_string(kMaxSweepValues) + " values");
    const int decimals =
        std::max({decimalsOf(parts[0]), decimalsOf(parts[1]), decimalsOf(parts[2])});
    std::vector<std::string> values;
    for (int i = 0; i < static_cast<int>(count); ++i) {
        // Rounded to the decimals the user wrote, then in the shortest exact form.
        const std::string fixed = formatFixed(*from + i * *step, std::min(decimals, 15));
        values.push_back(formatNumber(*parseFinite(fixed)));
    }
    return values;
}

}  // namespace

Result<SweepAxis> parseSweepAxis(const std::string& text) {
    const auto equals = text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
        return errorAt("", "expected KEY=A:B:STEP or KEY=v1,v2,..., got \"" + text + "\"");
    SweepAxis axis;
    axis.key = text.substr(0, equals);
    const std::string spec = text.substr(equals + 1);
    if (!findParameter(axis.key))
        return errorAt("", "unknown parameter \"" + axis.key + "\" (see qnav-cli params)");
    if (axis.key == "seed")  // every cell runs every seed of the range
        return errorAt(axis.key, "the seeds are --seeds, not a grid key");
    const auto colonParts = splitOn(spec, ':');
    if (colonParts.size() == 3) {
        auto values = rangeValues(axis.key, colonParts);
        if (!values.ok())
            return Result<SweepAxis>::nestedIn("", values);
        axis.values = std::move(*values);
    } else if (colonParts.size() == 1) {
        axis.values = splitOn(spec, ',');
        if (axis.values.size() > kMaxSweepValues)
            return errorAt(axis.key, "more than " + std::to_string(kMaxSweepValues) + " values");
    } else {
        return errorAt(axis.key, "expected A:B:STEP or v1,v2,..., got \"" + spec + "\"");
    }
    std::set<std::string> seen;
    for (const auto& value : axis.values) {
        if (!seen.insert(value).second)
            return errorAt(axis.key, "the value " + value + " is given twice");
        const auto checked = setParameter(SimulationParams{}, axis.key, value);
        if (!checked.ok())
            return Result<SweepAxis>::nestedIn("", checked);
    }
    return axis;
}

Result<SweepGrid> SweepGrid::make(std::vector<SweepAxis> axes) {
    if (axes.empty())
        return errorAt("", "give one to three --grid KEY=...");
    if (axes.size() > kMaxSweepKeys)
        return errorAt("", "at most " + std::to_string(kMaxSweepKeys) + " keys");
    std::set<std::string> keys;
    for (const auto& axis : axes)
        if (!keys.insert(axis.key).second)
            return errorAt(axis.key, "varied twice");
    SweepGrid grid;
    grid.axes_ = std::move(axes);
    return grid;
}

std::size_t SweepGrid::cellCount() const {
    std::size_t count = axes_.empty() ? 0 : 1;
    for (const auto& axis : axes_)
        count *= axis.values.size();
    return count;
}

std::vector<std::size_t> SweepGrid::valueIndices(std::size_t cell) const {
    std::vector<std::size_t> indices(axes_.size());
    for (std::size_t k = axes_.size(); k-- > 0;) {
        indices[k] = cell % axes_[k].values.size();
        cell /= axes_[k].values.size();
    }
    return indices;
}

std::vector<std::string> SweepGrid::cellValues(std::size_t cell) const {
    std::vector<std::string> values;
    const auto indices = valueIndices(cell);
    for (std::size_t k = 0; k < axes_.size(); ++k)
        values.push_back(axes_[k].values[indices[k]]);
    return values;
}

SimulationParams SweepGrid::cellParams(const SimulationParams& base, std::size_t cell) const {
    SimulationParams params = base;
    const auto values = cellValues(cell);
    for (std::size_t k = 0; k < axes_.size(); ++k) {
        auto set = setParameter(params, axes_[k].key, values[k]);
        if (!set.ok())  // checked by parseSweepAxis: a broken precondition
            throw std::logic_error("sweep value refused: " + set.errorText());
        params = std::move(*set);
    }
    return params;
}

}  // namespace qnav
