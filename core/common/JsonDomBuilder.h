#pragma once
// Builds a JSON value from nlohmann-json's SAX events (json::sax_parse), the way json::parse
// builds it, except that a parse error is kept with its byte position instead of thrown: the
// stock parser throws a number overflow ("1e400") as an out_of_range exception, which carries no
// position, so an error message could not say where it is.
//
//   sax_parse ---> null/boolean/number_*/string   the value goes into the innermost open array
//                  start_object/start_array       (appended) or object (at the last key read),
//                  key                            or becomes the root; a key an object already
//                  end_object/end_array           has stops the parse (json::parse would keep
//                  parse_error ---------------->  the later value without a word); position,
//                                                 token and message kept; stops
//
// Only the public SAX interface (nlohmann::json_sax) is used, not the library's internal DOM
// builder.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace qnav {

/// A SAX handler for json::sax_parse that fills the value it is given. Holds a reference to that
/// value, which must outlive it; one builder serves one parse.
class JsonDomBuilder final : public nlohmann::json_sax<nlohmann::json> {
  public:
    explicit JsonDomBuilder(nlohmann::json& root) : root_(root) {}

    bool null() override;
    bool boolean(bool value) override;
    bool number_integer(number_integer_t value) override;
    bool number_unsigned(number_unsigned_t value) override;
    bool number_float(number_float_t value, const string_t& text) override;
    bool string(string_t& value) override;
    bool binary(binary_t& value) override;
    bool start_object(std::size_t elements) override;
    bool key(string_t& name) override;
    bool end_object() override;
    bool start_array(std::size_t elements) override;
    bool end_array() override;
    /// Records the error and stops the parse (returns false).
    bool parse_error(std::size_t position, const std::string& lastToken,
                     const nlohmann::json::exception& ex) override;

    /// A parse error was found: the value is incomplete.
    bool failed() const { return failed_; }
    /// Bytes read when the error was found: the offset just past its token.
    std::size_t errorPosition() const { return errorPosition_; }
    /// The token being read when the error was found.
    const std::string& errorToken() const { return errorToken_; }
    /// The library's message, "[json.exception.parse_error.101] parse error at ...".
    const std::string& errorMessage() const { return errorMessage_; }
    /// The JSON pointer of a member whose key came twice in its object ("/params/eta"), when
    /// that stopped the parse; empty otherwise.
    const std::string& duplicateKeyPlace() const { return duplicateKeyPlace_; }

  private:
    /// Puts an object or array where the next value goes and opens it.
    void open(nlohmann::json&& container);
    void close();
    /// Puts `value` where the next value goes; returns where it now is.
    nlohmann::json* add(nlohmann::json&& value);

    nlohmann::json& root_;
    /// The open arrays and objects, innermost last. The pointers stay valid: a container only
    /// grows while it is innermost, and std::map keeps its elements in place.
    std::vector<nlohmann::json*> open_;
    /// The JSON pointer of each open container, as open_.
    std::vector<std::string> openPlaces_;
    nlohmann::json* memberSlot_ = nullptr;  ///< the value of the key last read, in open_.back()
    std::string lastKey_;                   ///< that key
    std::string duplicateKeyPlace_;
    bool failed_ = false;
    std::size_t errorPosition_ = 0;
    std::string errorToken_;
    std::string errorMessage_;
};

}  // namespace qnav
