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

}  // namespace
}  // namespace qnav
