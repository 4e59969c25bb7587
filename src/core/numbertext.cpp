#include "numbertext.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace pipestep {

std::string numberText(float value)
{
    if (std::isinf(value))
        return value > 0 ? "inf" : "-inf";
    if (value == 0.0f)
        value = 0.0f; // no "-0" in a table
    char text[32];
    auto result = std::to_chars(text, text + sizeof text, value);
    return std::string(text, result.ptr);
}

std::string fixedText(float value, int decimals)
{
    if (std::isinf(value))
        return value > 0 ? "inf" : "-inf";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, static_cast<double>(value));
    std::string s(text);
    if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-')
        s.erase(0, 1); // "-0.00" reads as a sign that is not there
    return s;
}

std::string significantText(float value, int digits)
{
    if (std::isinf(value))
        return value > 0 ? "inf" : "-inf";
    if (value == 0.0f)
        return "0";
    char text[64];
    std::snprintf(text, sizeof text, "%.*g", digits, static_cast<double>(value));
    return text;
}

} // namespace pipestep
