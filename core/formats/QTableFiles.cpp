#include "core/formats/QTableFiles.h"

#include "core/common/FileBytes.h"
#include "core/common/JsonText.h"
#include "core/common/NumberFormat.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

namespace qnav {

using json = nlohmann::json;

namespace {
std::optional<int> stateOfLabel(const StateEncoder& encoder, const std::string& label) {
    for (int s = 0; s < encoder.stateCount(); ++s)
        if (encoder.label(s) == label)
            return s;
    return std::nullopt;
}
/// A header "FIRST,L,R,F" and a line per row of the table, named by `rowName`.
template <typename RowName>
std::string rowsCsv(const char* first, const QTable& table, RowName rowName) {
    std::string out = std::string(first) + ",L,R,F\n";
    for (int r = 0; r < table.stateCount(); ++r) {
        out += rowName(r);
        for (double v : table.row(r)) {
            out += ',';
            appendNumber(out, v);
        }
        out += '\n';
    }
    return out;
}

/// The rows as a JSON object of [L, R, F] arrays, named by `rowName`.
template <typename RowName>
json rowsJson(const QTable& table, RowName rowName) {
    json rows = json::object();
    for (int r = 0; r < table.stateCount(); ++r) {
        const auto row = table.row(r);
        rows[rowName(r)] = {row[0], row[1], row[2]};
    }
    return rows;
}
}  // namespace

std::string qTableCsv(const QTable& table, const StateEncoder& encoder) {
    return rowsCsv("state", table, [&](int s) { return encoder.label(s); });
}

std::string qColumnName(const StateEncoder& encoder, int state, Action action) {
    return "Q_" + encoder.label(state) + "_" + std::string(actionLetter(action));
}

json qTableStatesJson(const QTable& table, const StateEncoder& encoder) {
    return rowsJson(table, [&](int s) { return encoder.label(s); });
}

std::string linearWeightsCsv(const QTable& weights, const LinearFeatures& features) {
    return rowsCsv("feature", weights, [&](int f) { return features.key(f); });
}

std::string weightColumnName(const LinearFeatures& features, int feature, Action action) {
    return "w_" + features.key(feature) + "_" + std::string(actionLetter(action));
}

json linearWeightsJson(const QTable& weights, const LinearFeatures& features) {
    return rowsJson(weights, [&](int f) { return features.key(f); });
}

Result<QTable> linearWeightsFromJson(const json& value, const LinearFeatures& features) {
    if (!value.is_object())
        return errorAt("", "expected an object of feature rows");
    QTable weights(features.count());
    for (int f = 0; f < features.count(); ++f) {
        const std::string key = features.key(f);
        const auto row = value.find(key);
        if (row == value.end())
            return errorAt("", "feature " + key + " is missing");
        if (!row->is_array() || row->size() != 3)
            return errorAt("/" + key, "expected [L, R, F]");
        for (std::size_t a = 0; a < 3; ++a) {
            const auto& cell = (*row)[a];
            if (!cell.is_number() || !std::isfinite(cell.get<double>()))
                return errorAt("/" + key + "/" + std::to_string(a), "expected a finite number");
            weights.setValue(f, static_cast<Action>(a), cell.get<double>());
        }
    }
    if (value.size() != static_cast<std::size_t>(features.count()))
        return errorAt("", "expected the " + std::to_string(features.count()) +
                               " features of the run's linear_q settings, got " +
                               std::to_string(value.size()));
    return weights;
}

json qTableToJson(const QTable& table, const StateEncoder& encoder) {
    return {{"format", "qnav-qtable"},
            {"version", 1},
            {"encoding", std::string(encodingName(encoder.encoding()))},
            {"states", qTableStatesJson(table, encoder)}};
}

Result<QTable> qTableFromJson(const json& value, const StateEncoder& encoder) {
    if (!value.is_object())
        return errorAt("", "expected a JSON object");
    if (stringMember(value, "format") != "qnav-qtable")
        return errorAt("/format", "expected \"qnav-qtable\"");
    if (const auto version = value.find("version"); version != value.end() && *version != 1)
        return errorAt("/version", "expected 1 (a newer QNav wrote this table?)");
    const auto encodingMember = value.find("encoding");
    if (encodingMember != value.end() && !encodingMember->is_string())
        return errorAt("/encoding", "expected the name of an encoding");
    const std::string encoding = stringMember(value, "encoding").value_or("rank");
    if (encoding != encodingName(encoder.encoding()))
        return errorAt("/encoding", "the table is for \"" + encoding + "\", the run uses \"" +
                                        std::string(encodingName(encoder.encoding())) + "\"");
    const auto states = value.find("states");
    if (states == value.end() || !states->is_object())
        return errorAt("/states", "expected an object");
    QTable table(encoder.stateCount());
    std::vector<bool> seen(static_cast<std::size_t>(encoder.stateCount()), false);
    for (auto it = states->begin(); it != states->end(); ++it) {
        const std::string place = "/states/" + it.key();
        const auto state = stateOfLabel(encoder, it.key());
        if (!state)
            return errorAt(place, "not a state of the " + encoding + " encoding");
        if (!it->is_array() || it->size() != 3)
            return errorAt(place, "expected [L, R, F]");
        for (std::size_t a = 0; a < 3; ++a) {
            const auto& cell = (*it)[a];
            if (!cell.is_number() || !std::isfinite(cell.get<double>()))
                return errorAt(place + "/" + std::to_string(a), "expected a finite number");
            table.setValue(*state, static_cast<Action>(a), cell.get<double>());
        }
        seen[static_cast<std::size_t>(*state)] = true;
    }
    for (int s = 0; s < encoder.stateCount(); ++s)
        if (!seen[static_cast<std::size_t>(s)])
            return errorAt("/states", "state " + encoder.label(s) + " is missing");
    return table;
}

Result<QTable> qTableFromCsv(const std::string& text, const StateEncoder& encoder) {
    std::istringstream lines(text);
    std::string line;
    if (!std::getline(lines, line))
        return errorAt("line 1", "the file is empty");
    if (!line.empty() && line.back() == '\r')
        line.pop_back();
    if (line != "state,L,R,F")
        return errorAt("line 1", "expected the header state,L,R,F");
    QTable table(encoder.stateCount());
    std::vector<int> seenOnLine(static_cast<std::size_t>(encoder.stateCount()), 0);
    int lineNumber = 1;
    while (std::getline(lines, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty())
            continue;
        const std::string where = "line " + std::to_string(lineNumber);
        std::vector<std::string> fields;
        std::istringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');)
            fields.push_back(cell);
        if (fields.size() != 4)
            return errorAt(where, "expected 4 fields (state,L,R,F)");
        const auto state = stateOfLabel(encoder, fields[0]);
        if (!state)
            return errorAt(where, "\"" + fields[0] + "\" is not a state of this encoding");
        if (const int earlier = seenOnLine[static_cast<std::size_t>(*state)])
            return errorAt(where, "state " + fields[0] + " again (it was on line " +
                                      std::to_string(earlier) + "); a table has one row a state");
        for (std::size_t a = 0; a < 3; ++a) {
            const std::string& f = fields[a + 1];
            double v = 0;
            const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
            if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v))
                return errorAt(where + ", column " + std::to_string(a + 2),
                               "expected a finite number");
            table.setValue(*state, static_cast<Action>(a), v);
        }
        seenOnLine[static_cast<std::size_t>(*state)] = lineNumber;
    }
    for (int s = 0; s < encoder.stateCount(); ++s)
        if (!seenOnLine[static_cast<std::size_t>(s)])
            return errorAt("", "state " + encoder.label(s) + " is missing");
    return table;
}

Result<QTable> qTableFromJsonText(std::string_view text, const StateEncoder& encoder) {
    auto parsed = parseJsonText(text);
    if (!parsed.ok())
        return Result<QTable>::nestedIn("", parsed);
    return qTableFromJson(*parsed, encoder);
}

Result<QTable> loadQTableFile(const std::filesystem::path& path, const StateEncoder& encoder) {
    const auto text = readFileBytes(path, kMaxQTableFileBytes);
    if (!text.ok())
        return *text.firstError();
    if (text->size() > kMaxQTableFileBytes)
        return errorAt("", "the file is larger than " + std::to_string(kMaxQTableFileBytes >> 20) +
                               " MiB; no Q-table is that large");
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".json" ? qTableFromJsonText(*text, encoder)
                                : qTableFromCsv(*text, encoder);
}

}  // namespace qnav
