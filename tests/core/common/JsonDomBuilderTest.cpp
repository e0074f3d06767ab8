// The SAX handler behind the maze loader builds the same value as json::parse, keeps a parse
// error's position, token and message instead of throwing, and refuses a key given twice.
#include "core/common/JsonDomBuilder.h"

#include <gtest/gtest.h>

#include <string>

namespace qnav {
namespace {

using json = nlohmann::json;

/// `text` parsed into a JsonDomBuilder as the maze loader parses it (strict, no comments).
struct Built {
    explicit Built(const std::string& text) {
        json::sax_parse(text.begin(), text.end(), &builder, json::input_format_t::json,
                        /*strict=*/true, /*ignore_comments=*/false);
    }
    json root;
    JsonDomBuilder builder{root};
};

TEST(JsonDomBuilder, BuildsTheValueJsonParseBuilds) {
    for (const char* text : {
             R"({"format": "qnav-maze", "walls": [{"from": [0, -1.5], "to": [2e3, 0.1]}]})",
             R"([[[[{"a": {"b": [1, 2, {"c": []}]}}]]], {}, [], "", 0, -0, -0.0, 1E5, 3e-2])",
             R"({"big": 18446744073709551615, "small": -9223372036854775808, "tiny": 1e-400})",
             R"({"s": "tab\t, \u00e9, \ud83d\ude00, quote \" and \\", "t": true, "f": false})",
             R"(null)",
             R"("top")",
             R"(7)",
             R"([])",
             R"({})",
         }) {
        SCOPED_TRACE(text);
        const Built built(text);
        EXPECT_FALSE(built.builder.failed());
        const json expected = json::parse(text);
        EXPECT_EQ(built.root, expected);
        EXPECT_EQ(built.root.dump(),
                  expected.dump());  // the same types too (unsigned, signed, float)
    }
}

TEST(JsonDomBuilder, ADuplicateKeyStopsTheParseAtItsPlace) {
    // json::parse keeps the later value without a word; a file that says a thing twice is
    // refused instead, its place a JSON pointer.
    const Built nested(R"({"k": {"k": 1, "k": [2]}, "a": 0})");
    EXPECT_TRUE(nested.builder.failed());
    EXPECT_EQ(nested.builder.duplicateKeyPlace(), "/k/k");
    const Built inArray(R"({"walls": [{"to": 1}, {"from": 2, "from": 3}]})");
    EXPECT_EQ(inArray.builder.duplicateKeyPlace(), "/walls/1/from");
    const Built top(R"({"a": 0, "k": {"x": null}, "k": 1})");
    EXPECT_EQ(top.builder.duplicateKeyPlace(), "/k");
    const Built none(R"({"k": {"k": 1}, "a": [{"k": 2}, {"k": 3}]})");
    EXPECT_FALSE(none.builder.failed());
    EXPECT_EQ(none.builder.duplicateKeyPlace(), "");
}

TEST(JsonDomBuilder, KeepsTheErrorInsteadOfThrowing) {
    // A number overflow, which json::parse throws without a position.
    const std::string overflow = "{\"a\": [1,\n 1e400]}";
    const Built tooLarge(overflow);
    ASSERT_TRUE(tooLarge.builder.failed());
    EXPECT_EQ(tooLarge.builder.errorToken(), "1e400");
    EXPECT_EQ(tooLarge.builder.errorPosition(), overflow.find("1e400") + 5);
    EXPECT_NE(tooLarge.builder.errorMessage().find("number overflow parsing '1e400'"),
              std::string::npos)
        << tooLarge.builder.errorMessage();

    // A syntax error: the position just past the last byte read.
    const std::string syntax = R"({"a": tru})";
    const Built misspelt(syntax);
    ASSERT_TRUE(misspelt.builder.failed());
    EXPECT_EQ(misspelt.builder.errorPosition(), syntax.find('}') + 1);
    EXPECT_EQ(misspelt.builder.errorMessage().rfind("[json.exception.parse_error.101]", 0), 0u)
        << misspelt.builder.errorMessage();

    // Text after the value.
    const Built trailing("{} x");
    EXPECT_TRUE(trailing.builder.failed());
    EXPECT_NE(trailing.builder.errorMessage().find("expected end of input"), std::string::npos)
        << trailing.builder.errorMessage();
}

}  // namespace
}  // namespace qnav
