// SPDX-License-Identifier: MIT
#pragma once

#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace pipestep {

// One line of a text file, numbered from 1, without its line ending or trailing white space.
struct TextLine {
    int number = 0;
    std::string_view text;
};

// Blanks between fields: space, tab, form feed and vertical tab.
inline bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\f' || c == '\v';
}

// Calls f(line) for every line, at every line ending, LF, CRLF or a lone CR (old editors write
// that), the trailing blanks dropped; f returns false to stop. Every reader sees these lines.
template <class F>
void forEachLine(std::string_view all, F f)
{
    size_t start = 0;
    int number = 1;
    while (start < all.size()) {
        // The LF by memchr, then a CR before it: find_first_of("\r\n") looks for both at
        // every byte, which was most of the time a big file took.
        size_t end = all.find('\n', start);
        if (end == std::string_view::npos)
            end = all.size();
        if (const void* cr = std::memchr(all.data() + start, '\r', end - start))
            end = static_cast<size_t>(static_cast<const char*>(cr) - all.data());
        std::string_view line = all.substr(start, end - start);
        while (!line.empty() && isBlank(line.back()))
            line.remove_suffix(1);
        if (!f(TextLine{number++, line}))
            return;
        // CRLF is one line ending; a lone CR or LF is one too.
        start = end + (all.substr(end, 2) == "\r\n" ? 2 : 1);
    }
}

// Splits at runs of blanks into `fields`, whose room is kept from line to line: a reader of a
// million lines allocates once.
void splitWhitespace(std::string_view text, std::vector<std::string_view>& fields);
std::vector<std::string_view> splitWhitespace(std::string_view text);

// Splits at commas, trimming the blanks around each field.
void splitCommas(std::string_view text, std::vector<std::string_view>& fields);

// The text without the blanks at its start.
std::string_view withoutLeadingBlanks(std::string_view text);

// Reads a whole token as a finite number ("1", "-2.5", "+3e2"), or says why it is not one.
bool parseNumber(std::string_view token, double& value, std::string& error);

// A token as it appears in a message: quoted, shortened, control bytes escaped.
std::string quoted(std::string_view token);

} // namespace pipestep
