// SPDX-License-Identifier: MIT
#pragma once

#include "readerror.h"

#include <string>
#include <string_view>
#include <vector>

namespace pipestep {

// A JSON value as a file wrote it, with the line it starts on: what the settings and lesson
// readers take, so that what is wrong names its line.
struct JsonValue {
    enum class Kind { Null, Boolean, Number, String, Array, Object };
    struct Member;

    Kind kind = Kind::Null;
    int line = 0;
    bool boolean = false;
    double number = 0.0;
    std::string text;             // a string's
    std::vector<JsonValue> items; // an array's
    std::vector<Member> members;  // an object's, in the file's order

    bool isNull() const { return kind == Kind::Null; }
    bool isBoolean() const { return kind == Kind::Boolean; }
    bool isNumber() const { return kind == Kind::Number; }
    bool isString() const { return kind == Kind::String; }
    bool isArray() const { return kind == Kind::Array; }
    bool isObject() const { return kind == Kind::Object; }

    // An object's member of that name, or null.
    const JsonValue* find(std::string_view key) const;
    bool contains(std::string_view key) const { return find(key) != nullptr; }
    // The line of the member's key, or `otherwise` when there is none.
    int keyLine(std::string_view key, int otherwise) const;
    // A member's string, or "" (also when it is not a string).
    std::string string(std::string_view key) const;
};

struct JsonValue::Member {
    std::string key;
    int keyLine = 0;
    JsonValue value;
};

// Parses JSON text (one value, a byte order mark allowed). A key given twice in one object is
// refused, with both lines; so is nesting deeper than 200. On failure `error` (its file as
// given) has the line and what is wrong: "not valid JSON: a ',' is missing between values
// (is a comma missing at the end of line 2?)".
bool parseJson(std::string_view text, const std::string& file, JsonValue& value, ReadError& error);

} // namespace pipestep
