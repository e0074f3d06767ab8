// Shortest round-trip, locale-independent numbers: the CSV files replay exactly from them.
#include "core/common/NumberFormat.h"

#include "core/common/Rng.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <limits>
#include <string>

namespace qnav {
namespace {

double parse(const std::string& text) {
    double value = 0.0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    EXPECT_EQ(result.ec, std::errc()) << text;
    EXPECT_EQ(result.ptr, text.data() + text.size()) << text;
    return value;
}

TEST(NumberFormat, ShortestForms) {
    EXPECT_EQ(formatNumber(0.5), "0.5");
    EXPECT_EQ(formatNumber(1e-300), "1e-300");
    EXPECT_EQ(formatNumber(3.0), "3");
    EXPECT_EQ(formatNumber(-2.25), "-2.25");
    EXPECT_EQ(formatNumber(0.0), "0");
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(0.9 * 0.9), "0.81");
    EXPECT_EQ(formatNumber(0.1 + 0.2), "0.30000000000000004");
    EXPECT_EQ(formatNumber(0.5f), "0.5");
    EXPECT_EQ(formatNumber(0.1f), "0.1");
}

TEST(NumberFormat, NonFiniteValues) {
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(NumberFormat, EveryDoubleReadsBackToTheSameBits) {
    Rng rng(1234);
    for (int i = 0; i < 20000; ++i) {
        // Random bit patterns cover every exponent; skip the non-finite ones.
        const double value = std::bit_cast<double>(rng.next());
        if (!std::isfinite(value))
            continue;
        const std::string text = formatNumber(value);
        ASSERT_EQ(std::bit_cast<std::uint64_t>(parse(text)), std::bit_cast<std::uint64_t>(value))
            << text;
    }
    for (int i = 0; i < 20000; ++i) {
        const double value = rng.uniform01() * 10.0 - 5.0;
        ASSERT_EQ(parse(formatNumber(value)), value);
    }
}

TEST(NumberFormat, FloatsReadBackAsTheSameFloat) {
    Rng rng(99);
    for (int i = 0; i < 20000; ++i) {
        const float value = static_cast<float>(rng.uniform01() * 2000.0 - 1000.0);
        const std::string text = formatNumber(value);
        float back = 0.0f;
        const auto result = std::from_chars(text.data(), text.data() + text.size(), back);
        ASSERT_EQ(result.ec, std::errc());
        ASSERT_EQ(back, value) << text;
    }
}

TEST(NumberFormat, FixedNotation) {
    EXPECT_EQ(formatFixed(3.14159, 2), "3.14");
    EXPECT_EQ(formatFixed(2.0, 3), "2.000");
    EXPECT_EQ(formatFixed(2.675, 2), "2.67");  // the double is 2.67499999..., rounded exactly
    EXPECT_EQ(formatFixed(1e20, 1), "100000000000000000000.0");
}

TEST(NumberFormat, AppendFunctionsAppend) {
    std::string out = "x=";
    appendNumber(out, 0.25);
    out += ',';
    appendNumber(out, 1.5f);
    out += ',';
    appendInteger(out, -1234567890123LL);
    out += ',';
    appendInteger(out, 0);
    EXPECT_EQ(out, "x=0.25,1.5,-1234567890123,0");
}

}  // namespace
}  // namespace qnav
