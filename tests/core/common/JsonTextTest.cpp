// The one guarded JSON reader: values as json::parse gives them, and every kind of bad text as
// one placed error, never an exception.
#include "core/common/JsonText.h"

#include <gtest/gtest.h>

#include <string>

namespace qnav {
namespace {

TEST(JsonText, ParsesWhatJsonParseParses) {
    const std::string text = R"({"a": [1, 2.5, "x", true, null], "b": {"c": -3}})";
    const auto parsed = parseJsonText(text);
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, nlohmann::json::parse(text));
}

TEST(JsonText, ASyntaxErrorIsPlacedAtItsLineAndColumn) {
    const auto parsed = parseJsonText("{\"eta\": 0.5,\n");
    ASSERT_FALSE(parsed.ok());
    ASSERT_NE(parsed.firstError(), nullptr);
    EXPECT_EQ(parsed.firstError()->place, "line 2, column 1");
    EXPECT_EQ(parsed.firstError()->message.rfind("invalid JSON: ", 0), 0u);
}

TEST(JsonText, ANumberTooLargeForADoubleIsAnErrorAtTheNumber) {
    // json::parse throws out_of_range.406 for this, with no position.
    const auto parsed = parseJsonText("{\"eta\":\n  1e400}");
    ASSERT_FALSE(parsed.ok());
    EXPECT_EQ(parsed.firstError()->place, "line 2, column 3");
    EXPECT_NE(parsed.firstError()->message.find("number overflow"), std::string::npos);
}

TEST(JsonText, EmptyBinaryAndTruncatedTextsAreErrors) {
    for (const std::string& text :
         {std::string(), std::string("\xff\xfe{"), std::string("[1, 2"), std::string("{\"a\"")})
        EXPECT_FALSE(parseJsonText(text).ok()) << text;
}

TEST(JsonText, StringMemberReadsOnlyStrings) {
    const auto value = nlohmann::json::parse(R"({"format": 1, "name": "x"})");
    EXPECT_EQ(stringMember(value, "format"), std::nullopt);
    EXPECT_EQ(stringMember(value, "name"), "x");
    EXPECT_EQ(stringMember(value, "missing"), std::nullopt);
    EXPECT_EQ(stringMember(nlohmann::json::array(), "name"), std::nullopt);
}

TEST(JsonText, AKeyTwiceInOneObjectIsRefusedAtItsPlace) {
    // json::parse would keep the last value without a word: {"eta": 0.5, "eta": 0.9} is 0.9.
    const auto top = parseJsonText(R"({"eta": 0.5, "beta": 0.2, "eta": 0.9})");
    ASSERT_FALSE(top.ok());
    EXPECT_EQ(top.firstError()->text(),
              "/eta: this key comes twice in its object; a file names each key once");
    const auto nested = parseJsonText(R"({"walls": [{"from": [0, 0]}, {"to": 1, "to": 2}]})");
    ASSERT_FALSE(nested.ok());
    EXPECT_EQ(nested.firstError()->place, "/walls/1/to");
    const auto escaped = parseJsonText(R"({"a/b": {"~": 1, "~": 2}})");
    ASSERT_FALSE(escaped.ok());
    EXPECT_EQ(escaped.firstError()->place, "/a~1b/~0");
    // The same key in two objects is no duplicate.
    EXPECT_TRUE(parseJsonText(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 3}, {"x": 4}]})").ok());
}

TEST(JsonText, ATruncatedFileSaysSoInOneShortLine) {
    // Cut inside the generator's state of an experiment file: the message quotes only the start
    // of what was read, not thousands of digits.
    const std::string text = "{\"rng\": {\"engine\": \"" + std::string(5000, '7');
    const auto parsed = parseJsonText(text);
    ASSERT_FALSE(parsed.ok());
    EXPECT_LT(parsed.firstError()->text().size(), 200u) << parsed.firstError()->text();
    EXPECT_NE(parsed.firstError()->message.find("5001 characters"), std::string::npos)
        << parsed.firstError()->message;
}

}  // namespace
}  // namespace qnav
