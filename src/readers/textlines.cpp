// SPDX-License-Identifier: MIT
#include "textlines.h"

#include "numbertext.h"

#include <cstdio>

namespace pipestep {

namespace {
std::string_view trimmed(std::string_view s)
{
    while (!s.empty() && isBlank(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back()))
        s.remove_suffix(1);
    return s;
}
} // namespace

std::string_view withoutLeadingBlanks(std::string_view text)
{
    while (!text.empty() && isBlank(text.front()))
        text.remove_prefix(1);
    return text;
}

std::vector<std::string_view> splitWhitespace(std::string_view text)
{
    std::vector<std::string_view> fields;
    splitWhitespace(text, fields);
    return fields;
}

void splitWhitespace(std::string_view text, std::vector<std::string_view>& fields)
{
    fields.clear();
    size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && isBlank(text[i]))
            ++i;
        const size_t start = i;
        while (i < text.size() && !isBlank(text[i]))
            ++i;
        if (i > start)
            fields.push_back(text.substr(start, i - start));
    }
}

void splitCommas(std::string_view text, std::vector<std::string_view>& fields)
{
    fields.clear();
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        fields.push_back(trimmed(text.substr(start, comma - start)));
        if (comma == std::string_view::npos)
            break;
        start = comma + 1;
    }
}

bool parseNumber(std::string_view token, double& value, std::string& error)
{
    switch (readNumber(token, value)) {
    case NumberProblem::None:
        return true;
    case NumberProblem::Empty:
        error = "an empty field where a number belongs";
        return false;
    case NumberProblem::TooLarge:
        error = quoted(token) + " is too large a number";
        return false;
    case NumberProblem::NotFinite:
        error = quoted(token) + " is not a finite number";
        return false;
    case NumberProblem::NotANumber:
        break;
    }
    error = quoted(token) + " is not a number";
    return false;
}

std::string quoted(std::string_view token)
{
    constexpr size_t shown = 40;
    std::string text = "'";
    for (size_t i = 0; i < token.size() && i < shown; ++i) {
        const unsigned char c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7f) {
            text += static_cast<char>(c);
        } else {
            char escaped[5];
            std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
            text += escaped;
        }
    }
    if (token.size() > shown)
        text += "...";
    text += '\'';
    return text;
}

} // namespace pipestep
