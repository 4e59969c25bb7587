#include "lesson.h"

#include "numbertext.h"

#include <charconv>
#include <cmath>

namespace pipestep {

const std::vector<std::pair<std::string, std::string>>& quantityNames()
{
    static const std::vector<std::pair<std::string, std::string>> names = {
        {"model-vertex", "polygon, vertex"},
        {"screen-vertex", "polygon, vertex"},
        {"combined-entry", "row, column"},
        {"fit-scale", ""},
        {"view-light", "light"},
        {"normal", "polygon"},
        {"normal-z", "polygon"},
        {"unit-normal", "polygon"},
        {"cosine", "polygon, light"},
        {"colour", "polygon"},
        {"count", "status"},
        {"edge-row", "polygon, scanline"},
        {"pixels-in-row", "polygon, scanline"},
        {"pixels-drawn", "polygon"},
        {"pixels-kept", "polygon"},
        {"depth", "x, y"},
        {"owner", "x, y"},
    };
    return names;
}

std::vector<double> parseAnswer(const std::string& text)
{
    std::vector<double> values;
    size_t i = 0;
    auto separator = [](char c) {
        return c == ' ' || c == ',' || c == '(' || c == ')' || c == '[' || c == ']' || c == '\t' ||
               c == ';';
    };
    while (i < text.size()) {
        while (i < text.size() && separator(text[i]))
            ++i;
        if (i == text.size())
            break;
        size_t end = i;
        while (end < text.size() && !separator(text[end]))
            ++end;
        std::string token = text.substr(i, end - i);
        if (!token.empty() && token[0] == '+')
            token.erase(0, 1);
        double value = 0;
        const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
        if (result.ec != std::errc() || result.ptr != token.data() + token.size() ||
            !std::isfinite(value))
            return {};
        values.push_back(value);
        i = end;
    }
    return values;
}

bool answerMatches(const std::vector<double>& expected, const std::vector<double>& given,
                   double tolerance)
{
    if (expected.empty() || expected.size() != given.size())
        return false;
    for (size_t i = 0; i < expected.size(); ++i)
        if (!(std::abs(expected[i] - given[i]) <= tolerance))
            return false;
    return true;
}

std::string answerText(const std::vector<double>& values)
{
    std::string text;
    for (size_t i = 0; i < values.size(); ++i) {
        if (i)
            text += ", ";
        // Four decimals at most, as the panels show them, without trailing zeros.
        std::string value = fixedText(static_cast<float>(values[i]), 4);
        if (value.find('.') != std::string::npos) {
            value.erase(value.find_last_not_of('0') + 1);
            if (value.back() == '.')
                value.pop_back();
        }
        text += std::isinf(values[i]) ? (values[i] > 0 ? "inf" : "-inf") : value;
    }
    return values.size() > 1 ? "(" + text + ")" : text;
}

} // namespace pipestep
