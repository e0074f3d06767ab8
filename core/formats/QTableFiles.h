#pragma once
// Q-tables to and from files, so a learned table can be exported, inspected and imported to
// continue learning: every reader and writer of a Q-table file is here. CSV is qtable.csv's form
// (state,L,R,F); JSON is
//   { "format": "qnav-qtable", "version": 1, "encoding": "rank",
//     "states": { "123": [L, R, F], ... } }
// Readers return the table or the first problem with its place.

#include "core/common/Issues.h"
#include "core/learning/LinearFeatures.h"
#include "core/learning/QTable.h"
#include "core/learning/StateEncoder.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace qnav {

/// qtable.csv: state,L,R,F with one row per state in row order.
std::string qTableCsv(const QTable& table, const StateEncoder& encoder);
/// The column of Q(state, action) in steps.csv and the figures' CSV files: "Q_132_L".
std::string qColumnName(const StateEncoder& encoder, int state, Action action);
/// The rows as JSON, {"123": [L, R, F], ...}: the "states" of a qnav-qtable file and the
/// "q_table" of summary.json.
nlohmann::json qTableStatesJson(const QTable& table, const StateEncoder& encoder);

nlohmann::json qTableToJson(const QTable& table, const StateEncoder& encoder);
/// The table, or the error placed by JSON pointer ("/states/132/1: expected a finite number").
Result<QTable> qTableFromJson(const nlohmann::json& value, const StateEncoder& encoder);
/// The same from the text of a qnav-qtable file (syntax errors at their line and column).
Result<QTable> qTableFromJsonText(std::string_view text, const StateEncoder& encoder);
/// Reads qtable.csv text: header state,L,R,F and one row per state of the encoding, any order.
Result<QTable> qTableFromCsv(const std::string& text, const StateEncoder& encoder);

/// Linear Q's weights as CSV: feature,L,R,F with one row per feature in row order (weights.csv).
std::string linearWeightsCsv(const QTable& weights, const LinearFeatures& features);
/// The column of w(feature, action) in steps.csv: "w_left_400mm_L".
std::string weightColumnName(const LinearFeatures& features, int feature, Action action);
/// The rows as JSON, {"left_0mm": [L, R, F], ...}: the "weights" of summary.json and of an
/// experiment file.
nlohmann::json linearWeightsJson(const QTable& weights, const LinearFeatures& features);
/// The weights back from that JSON: every feature once, by its key (errors placed by pointer).
Result<QTable> linearWeightsFromJson(const nlohmann::json& value, const LinearFeatures& features);

/// The largest Q-table file read: a table of 27 states is under 4 KB, so 1 MiB is no table.
inline constexpr std::size_t kMaxQTableFileBytes = std::size_t{1} << 20;
/// Reads a Q-table file: a qnav-qtable JSON file when the name ends in .json (any case), else
/// qtable.csv; only a regular file of at most kMaxQTableFileBytes.
Result<QTable> loadQTableFile(const std::filesystem::path& path, const StateEncoder& encoder);

}  // namespace qnav
