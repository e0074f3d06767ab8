#include "core/common/JsonText.h"

#include "core/common/JsonDomBuilder.h"
#include "core/common/TextPlace.h"

#include <exception>
#include <string>

namespace qnav {

using json = nlohmann::json;

namespace {

/// The parser's message without its "[json.exception.parse_error.101] parse error at line L,
/// column C: " prefix (the place is reported separately).
std::string plainParseMessage(std::string message) {
    if (const auto bracket = message.find("] ");
        message.starts_with("[json.exception.") && bracket != std::string::npos)
        message = message.substr(bracket + 2);
    if (message.starts_with("parse error"))
        if (const auto colon = message.find(": ", message.find("column"));
            colon != std::string::npos)
            message = message.substr(colon + 2);
    // The token the parser had read is quoted whole: in a truncated experiment file that is
    // the generator's state, some thousands of digits. Its first characters tell enough.
    constexpr std::size_t kMostTokenChars = 40;
    if (const auto read = message.find("last read: '"); read != std::string::npos) {
        const std::size_t token = read + 12;
        const std::size_t end = message.rfind('\'');
        if (end != std::string::npos && end > token && end - token > kMostTokenChars)
            message = message.substr(0, token + kMostTokenChars) + "...' (" +
                      std::to_string(end - token) + " characters)" + message.substr(end + 1);
    }
    return message;
}

}  // namespace

Result<json> parseJsonText(std::string_view text) {
    json root;
    JsonDomBuilder builder(root);
    try {
        json::sax_parse(text.begin(), text.end(), &builder, json::input_format_t::json,
                        /*strict=*/true, /*ignore_comments=*/false);
    } catch (const std::exception& e) {
        return errorAt("", "invalid JSON: " + plainParseMessage(e.what()));
    }
    if (!builder.duplicateKeyPlace().empty())
        return errorAt(builder.duplicateKeyPlace(),
                       "this key comes twice in its object; a file names each key once");
    if (builder.failed()) {
        // The position is just past the offending token: point at the token's first byte when
        // the whole token is known (a number), else at the last byte read.
        const std::size_t position = builder.errorPosition();
        const std::string& token = builder.errorToken();
        std::size_t offset = position > 0 ? position - 1 : 0;
        if (builder.errorMessage().find("number overflow") != std::string::npos &&
            token.size() <= position)
            offset = position - token.size();
        return errorAt(textPlaceOfOffset(text, offset),
                       "invalid JSON: " + plainParseMessage(builder.errorMessage()));
    }
    return Result<json>(std::move(root));
}

std::optional<std::string> stringMember(const json& object, const char* key) {
    if (!object.is_object())
        return std::nullopt;
    const auto it = object.find(key);
    if (it == object.end() || !it->is_string())
        return std::nullopt;
    return it->get<std::string>();
}

}  // namespace qnav
