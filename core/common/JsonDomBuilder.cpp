#include "core/common/JsonDomBuilder.h"

#include <utility>

namespace qnav {

using json = nlohmann::json;

json* JsonDomBuilder::add(json&& value) {
    if (open_.empty()) {
        root_ = std::move(value);
        return &root_;
    }
    json& container = *open_.back();
    if (container.is_array()) {
        container.push_back(std::move(value));
        return &container.back();
    }
    *memberSlot_ = std::move(value);
    return memberSlot_;
}

bool JsonDomBuilder::null() {
    add(nullptr);
    return true;
}

bool JsonDomBuilder::boolean(bool value) {
    add(value);
    return true;
}

bool JsonDomBuilder::number_integer(number_integer_t value) {
    add(value);
    return true;
}

bool JsonDomBuilder::number_unsigned(number_unsigned_t value) {
    add(value);
    return true;
}

bool JsonDomBuilder::number_float(number_float_t value, const string_t& /*text*/) {
    add(value);
    return true;
}

bool JsonDomBuilder::string(string_t& value) {
    add(value);
    return true;
}

bool JsonDomBuilder::binary(binary_t& value) {
    add(json(std::move(value)));
    return true;
}

namespace {

/// `name` as one reference token of a JSON pointer (RFC 6901: "~" as "~0", "/" as "~1").
std::string pointerToken(const std::string& name) {
    std::string token;
    for (char c : name)
        token += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return token;
}

}  // namespace

void JsonDomBuilder::open(json&& container) {
    std::string place;
    if (!open_.empty())
        place = openPlaces_.back() + "/" +
                (open_.back()->is_array() ? std::to_string(open_.back()->size())
                                          : pointerToken(lastKey_));
    open_.push_back(add(std::move(container)));
    openPlaces_.push_back(std::move(place));
}

void JsonDomBuilder::close() {
    open_.pop_back();
    openPlaces_.pop_back();
}

bool JsonDomBuilder::start_object(std::size_t /*elements*/) {
    open(json::object());
    return true;
}

bool JsonDomBuilder::key(string_t& name) {
    json& object = *open_.back();
    if (object.contains(name)) {
        // json::parse would keep the later value without a word: a file that says a thing
        // twice is refused, naming the place.
        failed_ = true;
        duplicateKeyPlace_ = openPlaces_.back() + "/" + pointerToken(name);
        return false;
    }
    memberSlot_ = &object[name];  // adds null under the new key
    lastKey_ = name;
    return true;
}

bool JsonDomBuilder::end_object() {
    close();
    return true;
}

bool JsonDomBuilder::start_array(std::size_t /*elements*/) {
    open(json::array());
    return true;
}

bool JsonDomBuilder::end_array() {
    close();
    return true;
}

bool JsonDomBuilder::parse_error(std::size_t position, const std::string& lastToken,
                                 const json::exception& ex) {
    failed_ = true;
    errorPosition_ = position;
    errorToken_ = lastToken;
    errorMessage_ = ex.what();
    return false;
}

}  // namespace qnav
