// SPDX-License-Identifier: MIT
#include "jsontree.h"

#include <algorithm>
#include <iterator>
#include <nlohmann/json.hpp>

namespace pipestep {

namespace {

constexpr size_t maxDepth = 200;

// Lines as the parser reads them: the line after each character taken, and the one before it
// (a number is known only at the character after it, which may end its line).
struct LineCounter {
    int line = 1;
    int before = 1;
};

class CountingIterator {
public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    CountingIterator(const char* at, LineCounter* counter) : m_at(at), m_counter(counter) {}
    reference operator*() const { return *m_at; }
    CountingIterator& operator++()
    {
        m_counter->before = m_counter->line;
        if (*m_at == '\n')
            ++m_counter->line;
        ++m_at;
        return *this;
    }
    CountingIterator operator++(int)
    {
        CountingIterator was = *this;
        ++*this;
        return was;
    }
    bool operator==(const CountingIterator& other) const { return m_at == other.m_at; }
    bool operator!=(const CountingIterator& other) const { return m_at != other.m_at; }

private:
    const char* m_at;
    LineCounter* m_counter;
};

// Builds the tree from the parser's events, without recursion (a file of a million [ takes no
// stack), each value with its line.
class TreeBuilder {
public:
    TreeBuilder(JsonValue& root, const LineCounter& lines) : m_root(root), m_lines(lines) {}

    bool null() { return add(JsonValue{}, m_lines.line); }
    bool boolean(bool value)
    {
        JsonValue v;
        v.kind = JsonValue::Kind::Boolean;
        v.boolean = value;
        return add(std::move(v), m_lines.line);
    }
    bool number_integer(std::int64_t value) { return number(static_cast<double>(value)); }
    bool number_unsigned(std::uint64_t value) { return number(static_cast<double>(value)); }
    bool number_float(double value, const std::string&) { return number(value); }
    bool string(std::string& value)
    {
        JsonValue v;
        v.kind = JsonValue::Kind::String;
        v.text = std::move(value);
        return add(std::move(v), m_lines.line);
    }
    bool binary(std::vector<std::uint8_t>&) { return false; }
    bool start_object(std::size_t) { return open(JsonValue::Kind::Object); }
    bool start_array(std::size_t) { return open(JsonValue::Kind::Array); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool key(std::string& name)
    {
        JsonValue& object = *m_open.back();
        for (const JsonValue::Member& m : object.members)
            if (m.key == name)
                return refuse(m_lines.line, "\"" + name +
                                                "\" is given twice in one object, on "
                                                "lines " +
                                                std::to_string(m.keyLine) + " and " +
                                                std::to_string(m_lines.line) + ": which is meant?");
        object.members.push_back({std::move(name), m_lines.line, {}});
        m_keyed = true;
        return true;
    }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e)
    {
        m_syntax = e.what();
        m_position = position;
        return false;
    }

    // What went wrong: a refusal of ours, or the parser's.
    int refusedLine = 0;
    std::string refused;
    std::string m_syntax;
    size_t m_position = 0;
    // Whether the innermost thing open when the text ended is an object.
    bool innermostIsObject() const
    {
        return !m_open.empty() && m_open.back()->kind == JsonValue::Kind::Object;
    }

private:
    bool number(double value)
    {
        JsonValue v;
        v.kind = JsonValue::Kind::Number;
        v.number = value;
        return add(std::move(v), m_lines.before);
    }
    bool refuse(int line, std::string what)
    {
        refusedLine = line;
        refused = std::move(what);
        return false;
    }
    // Where the next value goes: the root, an array's next item, or the member just keyed.
    JsonValue* place()
    {
        if (m_open.empty())
            return &m_root;
        JsonValue& container = *m_open.back();
        if (container.kind == JsonValue::Kind::Array) {
            container.items.emplace_back();
            return &container.items.back();
        }
        m_keyed = false;
        return &container.members.back().value;
    }
    bool add(JsonValue value, int line)
    {
        JsonValue* at = place();
        *at = std::move(value);
        at->line = line;
        return true;
    }
    bool open(JsonValue::Kind kind)
    {
        if (m_open.size() == maxDepth)
            return refuse(m_lines.line, "nested more than " + std::to_string(maxDepth) +
                                            " deep: not a lesson "
                                            "or settings file");
        JsonValue* at = place();
        at->kind = kind;
        at->line = m_lines.line;
        m_open.push_back(at);
        return true;
    }
    bool close()
    {
        m_open.pop_back();
        return true;
    }

    JsonValue& m_root;
    const LineCounter& m_lines;
    std::vector<JsonValue*> m_open; // (pointers stay: a container grows only while innermost)
    bool m_keyed = false;
};

int lineAt(std::string_view text, size_t offset)
{
    offset = std::min(offset, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

bool isSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// The parser stops at the token after a missing comma; an author looks for it at the end of
// the line before.
std::string commaHint(std::string_view text, size_t offset)
{
    offset = std::min(offset, text.size());
    long at = static_cast<long>(offset) - 1;
    // Back over the token the parser stopped at, then the space before it.
    while (at >= 0 && !isSpace(text[at]))
        --at;
    while (at >= 0 && isSpace(text[at]))
        --at;
    if (at < 0 || std::string_view(",{[:").find(text[at]) != std::string_view::npos)
        return {};
    const int before = lineAt(text, static_cast<size_t>(at));
    if (before == lineAt(text, offset))
        return " (is a comma missing on this line?)";
    return " (is a comma missing at the end of line " + std::to_string(before) + "?)";
}

// The parser's words for what is wrong ("syntax error while parsing object - unexpected string
// literal; expected '}'"), in an author's.
std::string syntaxProblem(std::string_view text, const TreeBuilder& builder)
{
    const std::string& said = builder.m_syntax;
    const size_t offset = builder.m_position > 0 ? builder.m_position - 1 : 0;
    const auto has = [&](const char* words) { return said.find(words) != std::string::npos; };
    if (has("unexpected end of input")) {
        const bool object =
            has("expected '}'") || (!has("expected ']'") && builder.innermostIsObject());
        return std::string(object ? "unterminated object" : "unterminated array") +
               " (the file ends before every { and [ is closed)";
    }
    if (has("expected ':'"))
        return "a ':' is missing after a name";
    if (has("; expected end of input"))
        return "more after the end of the JSON value";
    if (has("unexpected ']'") || has("unexpected '}'"))
        return "a value is missing (a ',' before a ']' or '}'?)";
    if (has("expected '}'") || has("expected ']'"))
        return "a ',' is missing between values" + commaHint(text, offset);
    if (has("invalid literal"))
        return "not a JSON value (a value is true, false, null, a number, a string, [...] or "
               "{...})";
    if (has("ill-formed UTF-8"))
        return "the text is not UTF-8";
    // "invalid number; expected digit after '.'; last read: '1.}'": what, without the bytes.
    const size_t dash = said.find(" - ");
    std::string detail = dash == std::string::npos ? said : said.substr(dash + 3);
    if (const size_t last = detail.find("; last read"); last != std::string::npos)
        detail.erase(last);
    return detail;
}

} // namespace

const JsonValue* JsonValue::find(std::string_view key) const
{
    for (const Member& m : members)
        if (m.key == key)
            return &m.value;
    return nullptr;
}

int JsonValue::keyLine(std::string_view key, int otherwise) const
{
    for (const Member& m : members)
        if (m.key == key)
            return m.keyLine;
    return otherwise;
}

std::string JsonValue::string(std::string_view key) const
{
    const JsonValue* v = find(key);
    return v && v->isString() ? v->text : std::string();
}

bool parseJson(std::string_view text, const std::string& file, JsonValue& value, ReadError& error)
{
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3); // a byte order mark is not part of the JSON
    LineCounter lines;
    JsonValue root;
    TreeBuilder builder(root, lines);
    const bool parsed =
        nlohmann::json::sax_parse(CountingIterator(text.data(), &lines),
                                  CountingIterator(text.data() + text.size(), &lines), &builder);
    if (!builder.refused.empty()) {
        error = {file, builder.refusedLine, builder.refused};
        return false;
    }
    if (!parsed) {
        const size_t offset = builder.m_position > 0 ? builder.m_position - 1 : 0;
        error = {file, lineAt(text, offset), "not valid JSON: " + syntaxProblem(text, builder)};
        return false;
    }
    value = std::move(root);
    return true;
}

} // namespace pipestep
