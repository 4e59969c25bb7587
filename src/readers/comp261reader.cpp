// SPDX-License-Identifier: MIT
#include "comp261reader.h"

#include "numbertext.h"
#include "positionkey.h"
#include "scenecheck.h"
#include "scenereader.h"
#include "settings.h"
#include "textlines.h"

#include <cmath>
#include <unordered_map>

namespace pipestep {

namespace {

class Comp261Parser {
public:
    Comp261Parser(const std::string& file, Scene& scene, ReadError& error)
        : m_file(file), m_scene(scene), m_error(error)
    {
    }

    bool fail(int line, const std::string& what)
    {
        m_error = {m_file, line, what};
        return false;
    }

    bool numbers(const TextLine& line, const std::vector<std::string_view>& fields)
    {
        m_values.resize(fields.size());
        std::string why;
        for (size_t i = 0; i < fields.size(); ++i) {
            if (!parseNumber(fields[i], m_values[i], why))
                return fail(line.number, why);
            if (std::abs(m_values[i]) > maxCoordinate)
                return fail(line.number, quoted(fields[i]) + " is too large (at most 1e15)");
        }
        return true;
    }

    // `spaces`: format A, whose numbers are apart by spaces.
    bool light(const TextLine& line, bool spaces)
    {
        split(line, spaces);
        if (spaces && !noCommas(line))
            return false;
        if (m_fields.size() != 3)
            return fail(line.number, std::string("expected the light direction as 3 numbers (") +
                                         (spaces ? "x y z" : "x,y,z") + "), found " +
                                         std::to_string(m_fields.size()));
        if (!numbers(line, m_fields))
            return false;
        const glm::dvec3 direction(m_values[0], m_values[1], m_values[2]);
        if (direction == glm::dvec3(0.0))
            return fail(line.number,
                        "the light direction (0, 0, 0) has no length, so it points nowhere");
        m_scene.lights.push_back({direction, glm::dvec3(1.0), line.number});
        return true;
    }

    // `colourFirst`: format B writes r,g,b before the vertices, format A after them.
    bool polygon(const TextLine& line, bool colourFirst)
    {
        split(line, !colourFirst);
        if (!colourFirst && !noCommas(line))
            return false;
        const size_t n = m_fields.size();
        const std::string layout = colourFirst ? "r,g,b,x1,y1,z1,x2,..." : "x1 y1 z1 x2 ... r g b";
        if (n % 3 != 0)
            return fail(line.number, "expected 3 numbers for each vertex and 3 for the "
                                     "reflectance (" +
                                         layout + "; 12 for a triangle), found " +
                                         std::to_string(n));
        if (n < 12)
            return fail(line.number, "a polygon needs at least 3 vertices, this line has " +
                                         std::to_string(n / 3 - 1) + " (" + std::to_string(n) +
                                         " numbers)");
        if (n / 3 - 1 > maxPolygonCorners)
            return fail(line.number, "a polygon of " + std::to_string(n / 3 - 1) +
                                         " corners, more than the " +
                                         std::to_string(maxPolygonCorners) + " a face may have");
        if (!numbers(line, m_fields))
            return false;
        const std::vector<double>& v = m_values;
        const size_t colour = colourFirst ? 0 : n - 3;
        const size_t firstCoordinate = colourFirst ? 3 : 0;
        for (size_t c = 0; c < 3; ++c)
            if (v[colour + c] < 0 || v[colour + c] > 255)
                return fail(line.number,
                            "reflectance " + quoted(m_fields[colour + c]) + " is outside 0-255");
        if (m_scene.polygons.size() == maxScenePolygons)
            return fail(line.number, "the file has more than " + std::to_string(maxScenePolygons) +
                                         " polygons, more than PipeStep draws");
        m_corners.clear();
        for (size_t k = 0; k < n / 3 - 1; ++k) {
            const size_t i = firstCoordinate + 3 * k;
            m_corners.emplace_back(v[i], v[i + 1], v[i + 2]);
        }
        const std::string problem =
            polygonShapeProblem(m_corners.data(), static_cast<int>(m_corners.size()));
        if (!problem.empty())
            return fail(line.number, "the polygon is " + problem);

        Polygon polygon;
        polygon.firstIndex = static_cast<uint32_t>(m_scene.indices.size());
        polygon.vertexCount = static_cast<uint32_t>(m_corners.size());
        polygon.reflectance = glm::dvec3(v[colour], v[colour + 1], v[colour + 2]);
        polygon.sourceLine = line.number;
        // The files repeat each shared corner's coordinates; one vertex per position.
        for (const glm::dvec3& corner : m_corners) {
            const auto [at, added] = m_vertexAt.try_emplace(
                PositionKey::of(corner), static_cast<uint32_t>(m_scene.vertices.size()));
            if (added)
                m_scene.vertices.push_back(corner);
            m_scene.indices.push_back(at->second);
        }
        m_scene.polygons.push_back(polygon);
        return true;
    }

private:
    void split(const TextLine& line, bool spaces)
    {
        if (spaces)
            splitWhitespace(line.text, m_fields);
        else
            splitCommas(line.text, m_fields);
    }

    // Format A's numbers are apart by spaces: a comma in one is a slip worth naming, before
    // it shows only as a wrong count.
    bool noCommas(const TextLine& line)
    {
        for (std::string_view field : m_fields)
            if (field.find(',') != std::string_view::npos)
                return fail(line.number, quoted(field) + " is not a number: this file's numbers "
                                                         "are separated by spaces, not commas");
        return true;
    }

    const std::string& m_file;
    Scene& m_scene;
    ReadError& m_error;
    std::unordered_map<PositionKey, uint32_t, PositionHash> m_vertexAt;
    // Kept from line to line: a million lines allocate once.
    std::vector<std::string_view> m_fields;
    std::vector<double> m_values;
    std::vector<glm::dvec3> m_corners;
};

// The first line with anything on it, without its leading blanks; number 0 when there is none.
TextLine firstContentLine(std::string_view bytes)
{
    TextLine first;
    forEachLine(bytes, [&](const TextLine& line) {
        const std::string_view text = withoutLeadingBlanks(line.text);
        if (text.empty())
            return true;
        first = {line.number, text};
        return false;
    });
    return first;
}

// A first line of one field: format B's count, whatever its sign.
bool isCountLine(std::string_view text)
{
    return !text.empty() && splitWhitespace(text).size() == 1 &&
           text.find(',') == std::string_view::npos;
}

} // namespace

bool looksLikeComp261(std::string_view bytes)
{
    const TextLine first = firstContentLine(bytes);
    if (first.number == 0)
        return true;
    const char c = first.text.front();
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

namespace {

// Format B's first line: the count of polygons, a whole number 1 to maxScenePolygons.
bool readCount(Comp261Parser& parser, const TextLine& first, long long& count)
{
    const NumberProblem problem = readWholeNumber(first.text, count);
    if (problem == NumberProblem::TooLarge ||
        (problem == NumberProblem::None && count > static_cast<long long>(maxScenePolygons)))
        return parser.fail(first.number, "the count line says " + quoted(first.text) +
                                             " polygons: too many for any scene (at most " +
                                             std::to_string(maxScenePolygons) + ")");
    if (problem != NumberProblem::None || count < 1)
        return parser.fail(first.number,
                           "the count line says " + quoted(first.text) +
                               " polygons: it is a whole number of polygons, 1 or more");
    return true;
}

// Format B's end: `lines` content lines after the count, the last of them (`last`) the light.
// The light first: a light missing makes the count look wrong.
bool finishFormatB(Comp261Parser& parser, const TextLine& first, const TextLine& last,
                   long long lines, long long count)
{
    if (lines == 0)
        return parser.fail(first.number, "the count line says " + std::to_string(count) +
                                             " polygons, but nothing follows it");
    std::vector<std::string_view> fields;
    splitCommas(last.text, fields);
    if (fields.size() != 3)
        return parser.fail(last.number,
                           "expected the light direction x,y,z as the last line, found " +
                               std::to_string(fields.size()) + " fields");
    if (lines - 1 != count)
        return parser.fail(first.number, "the count line says " + std::to_string(count) +
                                             " polygons, the file has " +
                                             std::to_string(lines - 1));
    return parser.light(last, false);
}

} // namespace

bool readComp261(std::string_view bytes, const std::string& file, Scene& scene, ReadError& error,
                 LoadControl* control)
{
    Scene read;
    read.sourcePath = file;
    Comp261Parser parser(file, read, error);
    const TextLine first = firstContentLine(bytes);
    if (first.number == 0)
        return parser.fail(1, "the file is empty");
    if (!lineIsText(first, bytes, file, error))
        return false; // a line of megabytes is no count nor light, whatever it starts with
    const bool formatB = isCountLine(first.text);
    read.format = formatB ? "comp261-b" : "comp261-a";
    long long count = 0;
    if (formatB && !readCount(parser, first, count))
        return false;

    // A line at a time. Format B's light is its last line, known only at the end: each line
    // waits until the next one shows it was not the last.
    bool good = true;
    TextLine pending;
    long long lines = 0; // content lines after the first
    forEachLine(bytes, [&](const TextLine& line) {
        if (!lineIsText(line, bytes, file, error))
            return good = false;
        const std::string_view text = withoutLeadingBlanks(line.text);
        if (text.empty() || line.number <= first.number)
            return true;
        if (++lines % 4096 == 0 &&
            !carryOn(control, 150, 1000, static_cast<size_t>(text.data() - bytes.data()),
                     bytes.size()))
            return good = parser.fail(0, "cancelled");
        if (!formatB) {
            if (lines == 1 && !parser.light(first, true))
                return good = false;
            return good = parser.polygon({line.number, text}, false);
        }
        // Past the count, the rest are only counted, for the message at the end.
        if (pending.number != 0 && lines - 1 <= count && !parser.polygon(pending, true))
            return good = false;
        pending = {line.number, text};
        return true;
    });
    if (!good)
        return false;
    if (!formatB) {
        if (lines == 0)
            return parser.light(first, true) &&
                   parser.fail(first.number + 1, "the file has a light but no polygons");
    } else if (!finishFormatB(parser, first, pending, lines, count)) {
        return false;
    }
    scene = std::move(read);
    return true;
}

} // namespace pipestep
