#pragma once
// Locale-independent number formatting for CSV and JSON. std::to_chars gives the shortest text
// that reads back to the same value, so CSV files replay exactly and stay byte-identical.

#include <string>

namespace qnav {

/// Shortest round-trip decimal form of `value` ("0.5", "1e-300", "3"). Non-finite values are
/// written "nan", "inf", "-inf".
std::string formatNumber(double value);
std::string formatNumber(float value);
/// Fixed notation with `decimals` digits after the point.
std::string formatFixed(double value, int decimals);
/// A fraction as a percentage with `decimals` after the point: 0.2281 -> "22.8%".
std::string formatPercent(double fraction, int decimals = 1);

/// Appends formatNumber(value) to `out` without a temporary string.
void appendNumber(std::string& out, double value);
void appendNumber(std::string& out, float value);
void appendInteger(std::string& out, long long value);

}  // namespace qnav
