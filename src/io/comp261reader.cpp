// SPDX-License-Identifier: MIT
#include "comp261reader.h"

#include "numbertext.h"
#include "positionkey.h"
#include "scenecheck.h"
#include "sceneloader.h"
#include "settings.h"
#include "textlines.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <unordered_map>

namespace pipestep {

namespace {

class Comp261Parser {
public:
    Comp261Parser(const QString& file, LoadError& error) : m_file(file), m_error(error) {}

    bool fail(int line, const QString& what)
    {
        m_error = {m_file, line, what};
        return false;
    }

    bool numbers(const TextLine& line, const std::vector<std::string_view>& fields,
                 std::vector<double>& values)
    {
        values.resize(fields.size());
        QString why;
        for (size_t i = 0; i < fields.size(); ++i) {
            if (!parseNumber(fields[i], values[i], why))
                return fail(line.number, why);
            if (std::abs(values[i]) > maxCoordinate)
                return fail(
                    line.number,
                    QStringLiteral("%1 is too large (at most 1e15)").arg(quoted(fields[i])));
        }
        return true;
    }

    bool light(const TextLine& line, const std::vector<std::string_view>& fields, Scene& scene,
               const char* layout, bool spaces)
    {
        if (spaces && !noCommas(line, fields))
            return false;
        if (fields.size() != 3)
            return fail(line.number,
                        QStringLiteral("expected the light direction as 3 numbers (%1), found %2")
                            .arg(layout)
                            .arg(fields.size()));
        std::vector<double> v;
        if (!numbers(line, fields, v))
            return false;
        const glm::dvec3 direction(v[0], v[1], v[2]);
        if (direction == glm::dvec3(0.0))
            return fail(line.number,
                        QStringLiteral("the light direction (0, 0, 0) has no length, so it "
                                       "points nowhere"));
        scene.lights.push_back({direction, glm::dvec3(1.0), line.number});
        return true;
    }

    // Format A's numbers are apart by spaces: a comma in one is a slip worth naming, before
    // it shows only as a wrong count.
    bool noCommas(const TextLine& line, const std::vector<std::string_view>& fields)
    {
        for (std::string_view field : fields)
            if (field.find(',') != std::string_view::npos)
                return fail(line.number,
                            QStringLiteral("%1 is not a number: this file's numbers are "
                                           "separated by spaces, not commas")
                                .arg(quoted(field)));
        return true;
    }

    // `colourFirst`: format B writes r,g,b before the vertices, format A after them.
    bool polygon(const TextLine& line, const std::vector<std::string_view>& fields, Scene& scene,
                 bool colourFirst)
    {
        if (!colourFirst && !noCommas(line, fields))
            return false;
        const size_t n = fields.size();
        const QString layout = colourFirst ? QStringLiteral("r,g,b,x1,y1,z1,x2,...")
                                           : QStringLiteral("x1 y1 z1 x2 ... r g b");
        if (n % 3 != 0)
            return fail(line.number,
                        QStringLiteral("expected 3 numbers for each vertex and 3 for the "
                                       "reflectance (%1; 12 for a triangle), found %2")
                            .arg(layout)
                            .arg(n));
        if (n < 12)
            return fail(line.number, QStringLiteral("a polygon needs at least 3 vertices, this "
                                                    "line has %1 (%2 numbers)")
                                         .arg(n / 3 - 1)
                                         .arg(n));
        std::vector<double> v;
        if (!numbers(line, fields, v))
            return false;
        const size_t colour = colourFirst ? 0 : n - 3;
        const size_t firstCoordinate = colourFirst ? 3 : 0;
        for (size_t c = 0; c < 3; ++c)
            if (v[colour + c] < 0 || v[colour + c] > 255)
                return fail(line.number, QStringLiteral("reflectance %1 is outside 0-255")
                                             .arg(quoted(fields[colour + c])));
        if (scene.polygons.size() == maxScenePolygons)
            return fail(line.number, QStringLiteral("the file has more than %1 polygons, more "
                                                    "than PipeStep draws")
                                         .arg(maxScenePolygons));
        std::vector<glm::dvec3> corners;
        for (size_t k = 0; k < n / 3 - 1; ++k) {
            const size_t i = firstCoordinate + 3 * k;
            corners.emplace_back(v[i], v[i + 1], v[i + 2]);
        }
        const std::string problem =
            polygonShapeProblem(corners.data(), static_cast<int>(corners.size()));
        if (!problem.empty())
            return fail(line.number, QString::fromStdString("the polygon is " + problem));

        Polygon polygon;
        polygon.firstIndex = static_cast<uint32_t>(scene.indices.size());
        polygon.vertexCount = static_cast<uint32_t>(corners.size());
        polygon.reflectance = glm::dvec3(v[colour], v[colour + 1], v[colour + 2]);
        polygon.sourceLine = line.number;
        // The files repeat each shared corner's coordinates; one vertex per position.
        for (const glm::dvec3& corner : corners) {
            const auto [at, added] = m_vertexAt.try_emplace(
                PositionKey::of(corner), static_cast<uint32_t>(scene.vertices.size()));
            if (added)
                scene.vertices.push_back(corner);
            scene.indices.push_back(at->second);
        }
        scene.polygons.push_back(polygon);
        return true;
    }

private:
    QString m_file;
    LoadError& m_error;
    std::unordered_map<PositionKey, uint32_t, PositionHash> m_vertexAt;
};

std::vector<TextLine> contentLines(const QByteArray& bytes)
{
    std::vector<TextLine> lines;
    for (TextLine line : splitLines(bytes)) {
        while (!line.text.empty() && isBlank(line.text.front()))
            line.text.remove_prefix(1);
        if (!line.text.empty())
            lines.push_back(line);
    }
    return lines;
}

bool isCount(std::string_view text)
{
    return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

} // namespace

bool looksLikeComp261(const QByteArray& bytes)
{
    const auto lines = contentLines(bytes);
    if (lines.empty())
        return true;
    const char c = lines.front().text.front();
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

bool readComp261(const QByteArray& bytes, const QString& file, Scene& scene, LoadError& error,
                 LoadControl* control)
{
    const std::vector<TextLine> lines = contentLines(bytes);
    Comp261Parser parser(file, error);
    if (lines.empty())
        return parser.fail(1, QStringLiteral("the file is empty"));

    Scene read;
    read.sourcePath = file.toStdString();
    const TextLine& first = lines.front();
    if (isCount(first.text)) {
        // Format B: the count, the polygons, and the light last.
        read.format = "comp261-b";
        long long count = 0;
        if (readWholeNumber(first.text, count) != NumberProblem::None)
            return parser.fail(first.number,
                               QStringLiteral("the count line says %1 polygons: too many for "
                                              "any scene (at most %2)")
                                   .arg(quoted(first.text))
                                   .arg(maxScenePolygons));
        if (lines.size() == 1)
            return parser.fail(first.number, QStringLiteral("the count line says %1 polygons, "
                                                            "but nothing follows it")
                                                 .arg(count));
        const TextLine& last = lines.back();
        const auto lightFields = splitCommas(last.text);
        if (lightFields.size() != 3)
            return parser.fail(last.number,
                               QStringLiteral("expected the light direction x,y,z as the last "
                                              "line, found %1 fields")
                                   .arg(lightFields.size()));
        const long long found = static_cast<long long>(lines.size()) - 2;
        if (found != count)
            return parser.fail(first.number, QStringLiteral("the count line says %1 polygons, "
                                                            "the file has %2")
                                                 .arg(count)
                                                 .arg(found));
        for (size_t i = 1; i + 1 < lines.size(); ++i) {
            if (i % 4096 == 0 && !carryOn(control, 150, 1000, i, lines.size()))
                return parser.fail(0, QStringLiteral("cancelled"));
            if (!parser.polygon(lines[i], splitCommas(lines[i].text), read, true))
                return false;
        }
        if (!parser.light(last, lightFields, read, "x,y,z", false))
            return false;
    } else {
        // Format A: the light first, then a polygon a line.
        read.format = "comp261-a";
        if (!parser.light(first, splitWhitespace(first.text), read, "x y z", true))
            return false;
        if (lines.size() == 1)
            return parser.fail(first.number + 1,
                               QStringLiteral("the file has a light but no polygons"));
        for (size_t i = 1; i < lines.size(); ++i) {
            if (i % 4096 == 0 && !carryOn(control, 150, 1000, i, lines.size()))
                return parser.fail(0, QStringLiteral("cancelled"));
            if (!parser.polygon(lines[i], splitWhitespace(lines[i].text), read, false))
                return false;
        }
    }
    scene = std::move(read);
    return true;
}

} // namespace pipestep
