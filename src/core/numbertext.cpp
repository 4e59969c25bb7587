// SPDX-License-Identifier: MIT
#include "numbertext.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fast_float/fast_float.h>
#include <fmt/compile.h>
#include <fmt/format.h>
#include <iterator>

namespace pipestep {

namespace {

std::string infinityText(double value)
{
    return value > 0 ? "inf" : "-inf";
}

// The sign, if any, and what follows it: fast_float reads a '-' but no '+'.
bool splitSign(std::string_view& text, bool& negative)
{
    negative = false;
    if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
        negative = text.front() == '-';
        text.remove_prefix(1);
    }
    // "+-5" or "--5" has two signs; " 5" a space: neither is a number as written.
    return !text.empty() && text.front() != '+' && text.front() != '-';
}

} // namespace

std::string numberText(double value)
{
    if (std::isinf(value))
        return infinityText(value);
    if (value == 0.0)
        value = 0.0; // no "-0" in a table
    return fmt::format("{}", value);
}

// The format compiled in: the same text as numberText's, without parsing "{}" a million times.
char* writeNumberText(char* out, double value)
{
    if (std::isinf(value)) {
        const std::string text = infinityText(value);
        return std::copy(text.begin(), text.end(), out);
    }
    if (value == 0.0)
        value = 0.0;
    return fmt::format_to(out, FMT_COMPILE("{}"), value);
}

char* writeWholeText(char* out, long long value)
{
    return fmt::format_to(out, FMT_COMPILE("{}"), value);
}

std::string numberText(float value)
{
    if (std::isinf(value))
        return infinityText(value);
    if (value == 0.0f)
        value = 0.0f;
    return fmt::format("{}", value);
}

std::string fixedText(double value, int decimals)
{
    if (std::isinf(value))
        return infinityText(value);
    std::string text = fmt::format("{:.{}f}", value, decimals);
    if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos)
        text.erase(0, 1); // "-0.00" reads as a sign that is not there
    return text;
}

std::string significantText(double value, int digits)
{
    if (std::isinf(value))
        return infinityText(value);
    if (value == 0.0)
        return "0";
    return fmt::format("{:.{}g}", value, digits);
}

std::string readableText(double value, int digits)
{
    if (std::isinf(value))
        return infinityText(value);
    if (value == 0.0)
        return "0";
    const int before = static_cast<int>(std::floor(std::log10(std::abs(value)))) + 1;
    const int decimals = std::max(0, digits - before);
    if (decimals > 10 || before > 15)
        return significantText(value, digits);
    return fixedText(value, decimals);
}

NumberProblem readNumber(std::string_view text, double& value)
{
    if (text.empty())
        return NumberProblem::Empty;
    bool negative = false;
    std::string_view digits = text;
    if (!splitSign(digits, negative))
        return NumberProblem::NotANumber;
    double read = 0;
    const char* end = digits.data() + digits.size();
    const auto result = fast_float::from_chars(digits.data(), end, read);
    if (result.ec != std::errc() || result.ptr != end)
        return NumberProblem::NotANumber;
    if (std::isnan(read) || (std::isinf(read) && (digits.front() == 'i' || digits.front() == 'I')))
        return NumberProblem::NotFinite;
    if (std::isinf(read))
        return NumberProblem::TooLarge; // fast_float rounds "1e400" to infinity
    value = negative ? -read : read;
    return NumberProblem::None;
}

NumberProblem readWholeNumber(std::string_view text, long long& value)
{
    if (text.empty())
        return NumberProblem::Empty;
    bool negative = false;
    std::string_view digits = text;
    if (!splitSign(digits, negative))
        return NumberProblem::NotANumber;
    unsigned long long read = 0;
    const char* end = digits.data() + digits.size();
    const auto result = std::from_chars(digits.data(), end, read);
    if (result.ec == std::errc::result_out_of_range)
        return NumberProblem::TooLarge;
    if (result.ec != std::errc() || result.ptr != end)
        return NumberProblem::NotANumber;
    constexpr unsigned long long largest = 9223372036854775807ull;
    if (read > largest + (negative ? 1 : 0))
        return NumberProblem::TooLarge;
    value = negative ? static_cast<long long>(0 - read) : static_cast<long long>(read);
    return NumberProblem::None;
}

} // namespace pipestep
