// SPDX-License-Identifier: MIT
#include "objreader.h"

#include "numbertext.h"
#include "scenecheck.h"
#include "settings.h"
#include "textlines.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace pipestep {

namespace {

constexpr double noMaterialGrey = 200.0;
const Light towardsTheViewer{{0.0, 0.0, -1.0}, {1.0, 1.0, 1.0}, 0};

const std::set<std::string_view> objKeywords = {"v",      "vt",  "vn",   "vp",  "f",      "l",
                                                "p",      "o",   "g",    "s",   "mtllib", "usemtl",
                                                "cstype", "deg", "curv", "surf"};

// One corner of a face, "v", "v/vt", "v//vn" or "v/vt/vn": the vertex must be one that comes
// before the face (negative indices count back from it). Texture coordinates and normals are
// not drawn: they need only be whole numbers other than 0.
bool checkCorner(std::string_view corner, long long vertices, const char* statement,
                 long long& vertex, std::string& why)
{
    static const char* names[] = {"vertex", "texture coordinate", "normal"};
    size_t start = 0;
    for (int part = 0; part < 3; ++part) {
        const size_t slash = corner.find('/', start);
        const std::string_view text = corner.substr(start, slash - start);
        if (text.empty() && part == 0) {
            why = quoted(corner) + " has no vertex index";
            return false;
        }
        if (!text.empty()) {
            long long index = 0;
            if (readWholeNumber(text, index) != NumberProblem::None) {
                why = quoted(corner) + " is not a " + names[part] + " index";
                return false;
            }
            if (index == 0) {
                why = std::string(names[part]) + " index 0 in " + quoted(corner) +
                      ": OBJ counts from 1";
                return false;
            }
            const long long resolved = index < 0 ? vertices + index + 1 : index;
            if (part == 0 && (resolved < 1 || resolved > vertices)) {
                why = "vertex " + quoted(text) + " does not exist: " + std::to_string(vertices) +
                      " vertices come before this " + statement;
                return false;
            }
            if (part == 0)
                vertex = resolved - 1;
        }
        if (slash == std::string_view::npos)
            return true;
        start = slash + 1;
    }
    why = quoted(corner) + " has more than three parts (v/vt/vn)";
    return false;
}

// OBJ is y-up with z towards the viewer; the lecture's y points down the screen and the
// viewer looks along +z: a half turn about x.
glm::dvec3 turned(const glm::dvec3& v)
{
    return {v.x, -v.y, -v.z};
}

// A material file's Kd by material name, each checked so a bad one has its file and line.
bool readMaterials(const NamedFile& mtl, std::map<std::string, glm::dvec3>& kd, ReadError& error)
{
    std::string current;
    bool good = true;
    std::vector<std::string_view> fields;
    forEachLine(mtl.bytes, [&](const TextLine& line) {
        splitWhitespace(line.text, fields);
        if (fields.empty())
            return true;
        if (fields[0] == "newmtl" && fields.size() >= 2) {
            current = std::string(fields[1]);
            kd.try_emplace(current, glm::dvec3(noMaterialGrey / 255.0));
        } else if (fields[0] == "Kd" && !current.empty()) {
            glm::dvec3 colour(0.0);
            for (size_t i = 1; i <= 3; ++i) {
                // "Kd r" alone is grey r: one number stands for all three.
                const std::string_view field = fields[std::min(i, fields.size() - 1)];
                std::string why;
                if (fields.size() < 2 || !parseNumber(field, colour[i - 1], why)) {
                    error = {mtl.path, line.number, fields.size() < 2 ? "Kd needs r g b" : why};
                    return good = false;
                }
                if (colour[i - 1] < 0 || colour[i - 1] > 1) {
                    error = {mtl.path, line.number,
                             "Kd " + quoted(field) + " is outside 0-1 (reflectance 0-255)"};
                    return good = false;
                }
            }
            kd[current] = colour;
        }
        return true;
    });
    return good;
}

// What the lines said: vertices as written, each face's corners and line, its material.
struct ObjText {
    std::vector<glm::dvec3> vertices;
    struct Face {
        int line = 0;
        uint32_t firstCorner = 0, cornerCount = 0;
        int material = -1; // into materialNames
    };
    std::vector<Face> faces;
    std::vector<uint32_t> corners;
    std::vector<std::string> materialFiles;
    std::vector<std::string> materialNames;
    size_t triangles = 0;
    size_t nonPlanar = 0; // faces of more than three corners not in one plane
    std::string firstNonPlanar;
    int firstNonPlanarLine = 0;
};

class ObjParser {
public:
    ObjParser(const std::string& file, ObjText& text, ReadError& error)
        : m_file(file), m_text(text), m_error(error)
    {
    }

    bool fail(int line, const std::string& what)
    {
        m_error = {m_file, line, what};
        return false;
    }

    bool vertex(const TextLine& line)
    {
        if (m_fields.size() < 4)
            return fail(line.number, "a vertex needs x y z, this one has " +
                                         std::to_string(m_fields.size() - 1) + " numbers");
        double xyz[3] = {0, 0, 0};
        std::string why;
        for (size_t i = 1; i < m_fields.size() && i <= 7; ++i) { // x y z, then w or r g b
            double value;
            if (!parseNumber(m_fields[i], value, why))
                return fail(line.number, why);
            if (i <= 3 && std::abs(value) > maxCoordinate)
                return fail(line.number, quoted(m_fields[i]) + " is too large (at most 1e15)");
            if (i <= 3)
                xyz[i - 1] = value;
        }
        if (m_text.vertices.size() == maxSceneVertices)
            return fail(line.number, "the file has more than " + std::to_string(maxSceneVertices) +
                                         " vertices, more than PipeStep draws");
        m_text.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
        return true;
    }

    bool face(const TextLine& line, bool drawn)
    {
        const size_t least = drawn ? 3 : 1;
        const size_t count = m_fields.size() - 1;
        if (count < least)
            return fail(line.number, drawn ? "a face needs at least 3 vertices, this one has " +
                                                 std::to_string(count)
                                           : "a line or point statement needs a vertex");
        if (count > maxPolygonCorners)
            return fail(line.number, "a face of " + std::to_string(count) +
                                         " corners, more than the " +
                                         std::to_string(maxPolygonCorners) + " a face may have");
        ObjText::Face face{line.number, static_cast<uint32_t>(m_text.corners.size()),
                           static_cast<uint32_t>(count), m_material};
        std::string why;
        for (size_t i = 1; i < m_fields.size(); ++i) {
            long long vertex = 0;
            if (!checkCorner(m_fields[i], static_cast<long long>(m_text.vertices.size()),
                             drawn ? "face" : "line", vertex, why))
                return fail(line.number, why);
            if (drawn)
                m_text.corners.push_back(static_cast<uint32_t>(vertex));
        }
        if (!drawn)
            return true; // lines and points are read, not drawn
        m_corners.clear();
        for (uint32_t k = 0; k < face.cornerCount; ++k)
            m_corners.push_back(m_text.vertices[m_text.corners[face.firstCorner + k]]);
        const std::string problem =
            polygonShapeProblem(m_corners.data(), static_cast<int>(count), false);
        if (!problem.empty())
            return fail(line.number, "the face is " + problem);
        // Drawn as triangles, a face need not be flat; it is worth a word all the same.
        if (count > 3) {
            std::string bent = planarityProblem(m_corners.data(), static_cast<int>(count));
            if (!bent.empty() && m_text.nonPlanar++ == 0) {
                m_text.firstNonPlanar = std::move(bent);
                m_text.firstNonPlanarLine = line.number;
            }
        }
        m_text.triangles += count - 2;
        if (m_text.triangles > maxScenePolygons)
            return fail(line.number, "the file has more than " + std::to_string(maxScenePolygons) +
                                         " triangles, more than PipeStep draws");
        m_text.faces.push_back(face);
        return true;
    }

    bool line(const TextLine& line)
    {
        splitWhitespace(line.text, m_fields);
        if (m_fields.empty() || m_fields[0].front() == '#')
            return true;
        const std::string_view keyword = m_fields[0];
        if (keyword == "v")
            return vertex(line);
        if (keyword == "f" || keyword == "l" || keyword == "p")
            return face(line, keyword == "f");
        // The rest of the line, as a name: "mtllib my file.mtl" has a space in it.
        const std::string_view rest = withoutLeadingBlanks(line.text.substr(keyword.size()));
        if (keyword == "mtllib" && !rest.empty())
            m_text.materialFiles.emplace_back(rest);
        if (keyword == "usemtl") {
            const auto at =
                std::find(m_text.materialNames.begin(), m_text.materialNames.end(), rest);
            m_material = static_cast<int>(at - m_text.materialNames.begin());
            if (at == m_text.materialNames.end())
                m_text.materialNames.emplace_back(rest);
        }
        return true; // other statements (groups, smoothing...) do not matter here
    }

private:
    const std::string& m_file;
    ObjText& m_text;
    ReadError& m_error;
    int m_material = -1;
    std::vector<std::string_view> m_fields;
    std::vector<glm::dvec3> m_corners;
};

// Each face's reflectance, 0-255: its material's Kd, or grey where the files give none.
std::vector<glm::dvec3> faceColours(const ObjText& text, const MaterialSource& materials,
                                    std::vector<SceneWarning>& warnings, ReadError& error)
{
    std::map<std::string, glm::dvec3> kd;
    bool allRead = true;
    for (const std::string& name : text.materialFiles) {
        std::string why;
        const std::optional<NamedFile> mtl = materials ? materials(name, why) : std::nullopt;
        if (!mtl) {
            allRead = false;
            warnings.push_back({0, "mtllib " + quoted(name) + ": " +
                                       (why.empty() ? std::string("not read") : why) +
                                       "; the faces it colours are grey (200 of 255)"});
            continue;
        }
        if (!readMaterials(*mtl, kd, error))
            return {};
    }
    std::vector<glm::dvec3> colours(text.materialNames.size(), glm::dvec3(noMaterialGrey));
    for (size_t m = 0; m < text.materialNames.size(); ++m) {
        const auto at = kd.find(text.materialNames[m]);
        if (at != kd.end())
            colours[m] = at->second * 255.0;
        else if (allRead) // (a file that was not read has said so already)
            warnings.push_back({0, "usemtl " + quoted(text.materialNames[m]) +
                                       " names no material of the file's mtllib; its faces are "
                                       "grey (200 of 255)"});
    }
    return colours;
}

} // namespace

bool looksLikeObj(std::string_view bytes)
{
    // The first line that says anything tells.
    bool obj = false;
    forEachLine(bytes, [&](const TextLine& line) {
        const auto fields = splitWhitespace(line.text);
        if (fields.empty() || fields[0].front() == '#')
            return true;
        obj = objKeywords.count(fields[0]) > 0;
        return false;
    });
    return obj;
}

bool readObj(std::string_view bytes, const std::string& file, const MaterialSource& materials,
             Scene& scene, ReadError& error, LoadControl* control)
{
    ObjText text;
    ObjParser parser(file, text, error);
    bool good = true;
    int lastLine = 1;
    forEachLine(bytes, [&](const TextLine& line) {
        lastLine = line.number;
        if (line.number % 4096 == 0 &&
            !carryOn(control, 150, 900, static_cast<size_t>(line.text.data() - bytes.data()),
                     bytes.size()))
            return good = parser.fail(0, "cancelled");
        return good = lineIsText(line, bytes, file, error) && parser.line(line);
    });
    if (!good)
        return false;
    if (text.faces.empty())
        return parser.fail(lastLine,
                           "the file has no faces (f lines), so there is nothing to draw");

    Scene read;
    read.sourcePath = file;
    read.format = "obj";
    const std::vector<glm::dvec3> colours = faceColours(text, materials, read.readWarnings, error);
    if (!error.what.empty())
        return false;
    if (text.nonPlanar > 0)
        read.readWarnings.push_back(
            {text.firstNonPlanarLine,
             std::to_string(text.nonPlanar) + (text.nonPlanar == 1 ? " face is " : " faces are ") +
                 "not flat (the first: " + text.firstNonPlanar + "); each is drawn as triangles"});
    read.vertices.reserve(text.vertices.size());
    for (const glm::dvec3& v : text.vertices)
        read.vertices.push_back(turned(v));
    read.polygons.reserve(text.triangles);
    read.indices.reserve(3 * text.triangles);
    auto triangle = [&](const ObjText::Face& face, uint32_t a, uint32_t b, uint32_t c) {
        Polygon polygon;
        polygon.firstIndex = static_cast<uint32_t>(read.indices.size());
        polygon.vertexCount = 3;
        polygon.reflectance =
            face.material >= 0 ? colours[face.material] : glm::dvec3(noMaterialGrey);
        polygon.sourceLine = face.line;
        for (const uint32_t k : {a, b, c})
            read.indices.push_back(text.corners[face.firstCorner + k]);
        read.polygons.push_back(polygon);
    };
    for (const ObjText::Face& face : text.faces) {
        if (face.cornerCount == 4) {
            // Along the shorter diagonal, so the two triangles are the fatter pair.
            const auto at = [&](uint32_t k) {
                return text.vertices[text.corners[face.firstCorner + k]];
            };
            const glm::dvec3 d02 = at(2) - at(0), d13 = at(3) - at(1);
            if (glm::dot(d02, d02) < glm::dot(d13, d13)) {
                triangle(face, 0, 1, 2);
                triangle(face, 0, 2, 3);
            } else {
                triangle(face, 0, 1, 3);
                triangle(face, 1, 2, 3);
            }
            continue;
        }
        for (uint32_t k = 1; k + 1 < face.cornerCount; ++k)
            triangle(face, 0, k, k + 1);
    }
    read.lights.push_back(towardsTheViewer);
    scene = std::move(read);
    return true;
}

} // namespace pipestep
