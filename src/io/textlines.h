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

// Splits at LF, dropping a CR before it (the course files have CRLF) and trailing spaces.
std::vector<TextLine> splitLines(const QByteArray& bytes);

// Splits at runs of spaces and tabs.
std::vector<std::string_view> splitWhitespace(std::string_view text);

// Splits at commas, trimming the spaces around each field.
std::vector<std::string_view> splitCommas(std::string_view text);

// Reads a whole token as a finite number ("1", "-2.5", "+3e2"), or says why it is not one.
bool parseNumber(std::string_view token, double& value, QString& error);

// A token as it appears in a message: quoted, shortened, control bytes escaped.
QString quoted(std::string_view token);

} // namespace pipestep
