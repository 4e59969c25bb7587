#pragma once

#include <QByteArray>
#include <QString>

#include <string_view>
#include <vector>

namespace pipestep {

// One line of a text file, numbered from 1, without its line ending or trailing white space.
struct TextLine {
    int number = 0;
    std::string_view text;
};

// Splits at every line ending, LF, CRLF or a lone CR (old editors write that), and drops the
// trailing blanks. Every reader, and what PipeStep hands to tinyobjloader, sees these lines.
std::vector<TextLine> splitLines(const QByteArray& bytes);

// Blanks between fields: space, tab, form feed and vertical tab.
bool isBlank(char c);

// Splits at runs of blanks.
std::vector<std::string_view> splitWhitespace(std::string_view text);

// Splits at commas, trimming the blanks around each field.
std::vector<std::string_view> splitCommas(std::string_view text);

// Reads a whole token as a finite number ("1", "-2.5", "+3e2"), or says why it is not one.
bool parseNumber(std::string_view token, double& value, QString& error);

// A token as it appears in a message: quoted, shortened, control bytes escaped.
QString quoted(std::string_view token);

} // namespace pipestep
