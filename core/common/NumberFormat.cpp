#include "core/common/NumberFormat.h"

#include <array>
#include <charconv>

namespace qnav {

namespace {
template <typename T>
void appendShortest(std::string& out, T value) {
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), result.ptr);
}
}  // namespace

void appendNumber(std::string& out, double value) {
    appendShortest(out, value);
}
void appendNumber(std::string& out, float value) {
    appendShortest(out, value);
}
void appendInteger(std::string& out, long long value) {
    appendShortest(out, value);
}

std::string formatNumber(double value) {
    std::string out;
    appendNumber(out, value);
    return out;
}

std::string formatNumber(float value) {
    std::string out;
    appendNumber(out, value);
    return out;
}

std::string formatFixed(double value, int decimals) {
    std::array<char, 128> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                      std::chars_format::fixed, decimals);
    return std::string(buffer.data(), result.ptr);
}

std::string formatPercent(double fraction, int decimals) {
    return formatFixed(100.0 * fraction, decimals) + "%";
}

}  // namespace qnav
