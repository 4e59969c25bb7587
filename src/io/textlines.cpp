// SPDX-License-Identifier: MIT
#include "textlines.h"

#include "numbertext.h"

#include <algorithm>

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

std::vector<TextLine> splitLines(const QByteArray& bytes)
{
    std::vector<TextLine> lines;
    lines.reserve(static_cast<size_t>(bytes.count('\n')) + 1);
    forEachLine(bytes, [&](const TextLine& line) {
        lines.push_back(line);
        return true;
    });
    return lines;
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

std::vector<std::string_view> splitCommas(std::string_view text)
{
    std::vector<std::string_view> fields;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        fields.push_back(trimmed(text.substr(start, comma - start)));
        if (comma == std::string_view::npos)
            break;
        start = comma + 1;
    }
    return fields;
}

bool parseNumber(std::string_view token, double& value, QString& error)
{
    switch (readNumber(token, value)) {
    case NumberProblem::None:
        return true;
    case NumberProblem::Empty:
        error = QStringLiteral("an empty field where a number belongs");
        return false;
    case NumberProblem::TooLarge:
        error = QStringLiteral("%1 is too large a number").arg(quoted(token));
        return false;
    case NumberProblem::NotFinite:
        error = QStringLiteral("%1 is not a finite number").arg(quoted(token));
        return false;
    case NumberProblem::NotANumber:
        break;
    }
    error = QStringLiteral("%1 is not a number").arg(quoted(token));
    return false;
}

QString quoted(std::string_view token)
{
    constexpr size_t shown = 40;
    QString text;
    for (size_t i = 0; i < token.size() && i < shown; ++i) {
        const unsigned char c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7f)
            text += QChar(c);
        else
            text += QStringLiteral("\\x%1").arg(c, 2, 16, QChar('0'));
    }
    if (token.size() > shown)
        text += QStringLiteral("...");
    return "'" + text + "'";
}

} // namespace pipestep
