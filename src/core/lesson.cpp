// SPDX-License-Identifier: MIT
#include "lesson.h"

#include "numbertext.h"

#include <cmath>

namespace pipestep {

namespace {

// "0,83" or "-12,5": one number written with a decimal comma.
bool isDecimalComma(std::string_view text)
{
    while (!text.empty() && text.front() == ' ')
        text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ')
        text.remove_suffix(1);
    if (!text.empty() && (text.front() == '-' || text.front() == '+'))
        text.remove_prefix(1);
    const size_t comma = text.find(',');
    auto digits = [](std::string_view part) {
        return !part.empty() && part.find_first_not_of("0123456789") == std::string_view::npos;
    };
    return comma != std::string_view::npos && digits(text.substr(0, comma)) &&
           digits(text.substr(comma + 1));
}

} // namespace

std::vector<double> parseAnswer(const std::string& text, size_t expected)
{
    if (expected == 1 && isDecimalComma(text)) {
        std::string point = text;
        point[point.find(',')] = '.';
        return parseAnswer(point, 1);
    }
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
        double value = 0;
        if (readNumber(std::string_view(text).substr(i, end - i), value) != NumberProblem::None ||
            values.size() == maxAnswerNumbers)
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
        std::string value = fixedText(values[i], 4);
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
