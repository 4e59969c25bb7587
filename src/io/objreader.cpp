// SPDX-License-Identifier: MIT
#include "objreader.h"

#include "numbertext.h"
#include "regularfile.h"
#include "sceneloader.h"
#include "settings.h"
#include "textlines.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <istream>
#include <set>
#include <sstream>
#include <tiny_obj_loader.h>

namespace pipestep {

namespace {

constexpr double noMaterialGrey = 200.0;
constexpr qint64 maxMaterialFileBytes = 64 << 20;
const Light towardsTheViewer{{0.0, 0.0, -1.0}, {1.0, 1.0, 1.0}, 0};

const std::set<std::string_view> objKeywords = {"v",      "vt",  "vn",   "vp",  "f",      "l",
                                                "p",      "o",   "g",    "s",   "mtllib", "usemtl",
                                                "cstype", "deg", "curv", "surf"};

// What the check of the text found: every vertex as the file wrote it (read exactly here,
// not by tinyobjloader's own number parser), each face's line and corner count and the
// vertex (from 0) of each corner, and whether the file needs tinyobjloader: faces of more than
// three corners, which it triangulates, or materials.
struct ObjText {
    std::vector<glm::dvec3> vertices;
    struct Face {
        int line;
        int vertexCount;
    };
    std::vector<Face> faces;
    std::vector<uint32_t> corners;
    size_t triangles = 0;
    bool needsTinyObj = false;
};

// One corner of a face, "v", "v/vt", "v//vn" or "v/vt/vn": the vertex must be one that comes
// before the face (negative indices count back from it). Texture coordinates and normals are
// not drawn: they need only be whole numbers other than 0, as tinyobjloader takes them.
bool checkCorner(std::string_view corner, long long vertices, const char* statement,
                 long long& vertex, QString& why)
{
    static const char* names[] = {"vertex", "texture coordinate", "normal"};
    size_t start = 0;
    for (int part = 0; part < 3; ++part) {
        const size_t slash = corner.find('/', start);
        const std::string_view text = corner.substr(start, slash - start);
        if (text.empty() && part == 0) {
            why = QStringLiteral("%1 has no vertex index").arg(quoted(corner));
            return false;
        }
        if (!text.empty()) {
            long long index = 0;
            if (readWholeNumber(text, index) != NumberProblem::None) {
                why = QStringLiteral("%1 is not a %2 index").arg(quoted(corner), names[part]);
                return false;
            }
            if (index == 0) {
                why = QStringLiteral("%1 index 0 in %2: OBJ counts from 1")
                          .arg(names[part], quoted(corner));
                return false;
            }
            const long long resolved = index < 0 ? vertices + index + 1 : index;
            if (part == 0 && (resolved < 1 || resolved > vertices)) {
                why = QStringLiteral("vertex %1 does not exist: %2 vertices come before this %3")
                          .arg(quoted(text))
                          .arg(vertices)
                          .arg(statement);
                return false;
            }
            if (part == 0)
                vertex = resolved - 1;
        }
        if (slash == std::string_view::npos)
            return true;
        start = slash + 1;
    }
    why = QStringLiteral("%1 has more than three parts (v/vt/vn)").arg(quoted(corner));
    return false;
}

// tinyobjloader reads numbers leniently (garbage becomes 0) and skips bad faces; check the
// file first so every problem has its line.
bool checkObjText(const std::vector<TextLine>& lines, const QString& file, ObjText& text,
                  LoadError& error, LoadControl* control)
{
    QString why;
    auto fail = [&](int line, const QString& what) {
        error = {file, line, what};
        return false;
    };
    // Room for every line to be a vertex, or a triangle: only what is written is touched, and a
    // million-line file is not copied as it grows.
    text.vertices.reserve(lines.size());
    text.faces.reserve(lines.size());
    text.corners.reserve(3 * lines.size());
    std::vector<std::string_view> fields;
    for (const TextLine& line : lines) {
        if (line.number % 4096 == 0 &&
            !carryOn(control, 150, 500, static_cast<size_t>(line.number), lines.size()))
            return fail(0, QStringLiteral("cancelled"));
        splitWhitespace(line.text, fields);
        if (fields.empty() || fields[0].front() == '#')
            continue;
        const std::string_view keyword = fields[0];
        if (keyword == "v") {
            if (fields.size() < 4)
                return fail(line.number,
                            QStringLiteral("a vertex needs x y z, this one has %1 numbers")
                                .arg(fields.size() - 1));
            double xyz[3];
            for (size_t i = 1; i < fields.size() && i <= 7; ++i) { // x y z, then w or r g b
                double value;
                if (!parseNumber(fields[i], value, why))
                    return fail(line.number, why);
                if (i <= 3 && std::abs(value) > maxCoordinate)
                    return fail(
                        line.number,
                        QStringLiteral("%1 is too large (at most 1e15)").arg(quoted(fields[i])));
                if (i <= 3)
                    xyz[i - 1] = value;
            }
            if (text.vertices.size() == maxSceneVertices)
                return fail(line.number, QStringLiteral("the file has more than %1 vertices, "
                                                        "more than PipeStep draws")
                                             .arg(maxSceneVertices));
            text.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
        } else if (keyword == "f" || keyword == "l" || keyword == "p") {
            const size_t least = keyword == "f" ? 3 : 1;
            if (fields.size() - 1 < least)
                return fail(line.number,
                            keyword == "f"
                                ? QStringLiteral("a face needs at least 3 vertices, this one "
                                                 "has %1")
                                      .arg(fields.size() - 1)
                                : QStringLiteral("a line or point statement needs a vertex"));
            for (size_t i = 1; i < fields.size(); ++i) {
                long long vertex = 0;
                if (!checkCorner(fields[i], static_cast<long long>(text.vertices.size()),
                                 keyword == "f" ? "face" : "line", vertex, why))
                    return fail(line.number, why);
                if (keyword == "f")
                    text.corners.push_back(static_cast<uint32_t>(vertex));
            }
            if (keyword != "f")
                continue; // lines and points are read, not drawn
            text.needsTinyObj |= fields.size() != 4;
            text.faces.push_back({line.number, static_cast<int>(fields.size()) - 1});
            text.triangles += fields.size() - 3;
            if (text.triangles > maxScenePolygons)
                return fail(line.number, QStringLiteral("the file has more than %1 triangles, "
                                                        "more than PipeStep draws")
                                             .arg(maxScenePolygons));
        } else if (keyword == "mtllib" || keyword == "usemtl") {
            text.needsTinyObj = true;
        } // other statements (groups, smoothing...) do not matter here
    }
    if (text.faces.empty())
        return fail(lines.empty() ? 1 : lines.back().number,
                    QStringLiteral("the file has no faces (f lines), so there is nothing to draw"));
    return true;
}

// The lines as PipeStep reads them, one LF each, with only spaces and tabs for blanks: what
// tinyobjloader is given, so that it sees every line and field exactly as the check did.
std::string normalisedText(const std::vector<TextLine>& lines)
{
    size_t size = 0;
    for (const TextLine& line : lines)
        size += line.text.size() + 1;
    std::string text;
    text.reserve(size);
    for (const TextLine& line : lines) {
        text.append(line.text);
        text += '\n';
    }
    std::replace_if(
        text.begin(), text.end(), [](char c) { return c == '\f' || c == '\v'; }, ' ');
    return text;
}

// A stream reading a string where it lies: an istringstream would copy it first.
class TextStream : public std::istream {
public:
    explicit TextStream(std::string& text) : std::istream(&m_buffer)
    {
        m_buffer.setArea(text.data(), text.data() + text.size());
    }

private:
    struct Buffer : std::streambuf {
        void setArea(char* begin, char* end) { setg(begin, begin, end); }
    };
    Buffer m_buffer;
};

// The material files tinyobjloader asks for, read as PipeStep reads every file (regular files
// only, limited in size, next to the OBJ), each Kd checked so a bad one has its file and line.
class MaterialFiles : public tinyobj::MaterialReader {
public:
    explicit MaterialFiles(const QString& objFile) : m_folder(QFileInfo(objFile).absoluteDir()) {}

    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* materialMap, std::string* warning,
                    std::string* error) override
    {
        const QString path = m_folder.filePath(QString::fromStdString(name));
        QByteArray bytes;
        QString why;
        if (!readRegularFile(path, maxMaterialFileBytes, bytes, why)) {
            *warning += name + ": " + why.toStdString() + "\n";
            return false; // the faces fall back to grey
        }
        const std::vector<TextLine> lines = splitLines(bytes);
        for (const TextLine& line : lines) {
            const auto fields = splitWhitespace(line.text);
            if (fields.empty() || fields[0] != "Kd")
                continue;
            for (size_t i = 1; i < fields.size() && i <= 3; ++i) {
                double value;
                if (!parseNumber(fields[i], value, why)) {
                    m_problem = {path, line.number, why};
                    return false;
                }
                if (value < 0 || value > 1) {
                    m_problem = {path, line.number,
                                 QStringLiteral("Kd %1 is outside 0-1 (reflectance 0-255)")
                                     .arg(quoted(fields[i]))};
                    return false;
                }
            }
        }
        std::istringstream stream(normalisedText(lines));
        tinyobj::LoadMtl(materialMap, materials, &stream, warning, error);
        return true;
    }

    // The first bad Kd found, if any.
    const LoadError& problem() const { return m_problem; }

private:
    QDir m_folder;
    LoadError m_problem;
};

// OBJ is y-up with z towards the viewer; the lecture's y points down the screen and the
// viewer looks along +z: a half turn about x.
glm::dvec3 turned(const glm::dvec3& v)
{
    return {v.x, -v.y, -v.z};
}

// Triangles only and no materials: the scene is what the check read, each face one grey
// polygon in file order, as tinyobjloader would give it (it is not needed, and reading the file
// a second time was most of the time a big mesh took).
bool trianglesAsRead(ObjText& text, const QString& file, Scene& scene)
{
    Scene read;
    read.sourcePath = file.toStdString();
    read.format = "obj";
    for (glm::dvec3& v : text.vertices)
        v = turned(v);
    read.vertices = std::move(text.vertices);
    read.indices = std::move(text.corners);
    read.polygons.reserve(text.faces.size());
    for (size_t f = 0; f < text.faces.size(); ++f) {
        Polygon polygon;
        polygon.firstIndex = static_cast<uint32_t>(3 * f);
        polygon.vertexCount = 3;
        polygon.reflectance = glm::dvec3(noMaterialGrey);
        polygon.sourceLine = text.faces[f].line;
        read.polygons.push_back(polygon);
    }
    read.lights.push_back(towardsTheViewer);
    scene = std::move(read);
    return true;
}

} // namespace

bool looksLikeObj(const QByteArray& bytes)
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

bool readObj(const QByteArray& bytes, const QString& file, Scene& scene, LoadError& error,
             LoadControl* control)
{
    const std::vector<TextLine> lines = splitLines(bytes);
    ObjText text;
    if (!checkObjText(lines, file, text, error, control))
        return false;
    if (!text.needsTinyObj)
        return trianglesAsRead(text, file, scene);

    tinyobj::attrib_t attributes;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warning, problem;
    std::string normalised = normalisedText(lines);
    TextStream stream(normalised);
    MaterialFiles materialFiles(file);
    const bool parsed = tinyobj::LoadObj(&attributes, &shapes, &materials, &warning, &problem,
                                         &stream, &materialFiles, true, false);
    if (!materialFiles.problem().what.isEmpty()) {
        error = materialFiles.problem();
        return false;
    }
    if (!parsed) {
        error = {file, 0, QString::fromStdString(problem).trimmed()};
        return false;
    }
    if (!carryOn(control, 900, 900, 1, 1)) {
        error = {file, 0, QStringLiteral("cancelled")};
        return false;
    }

    Scene read;
    read.sourcePath = file.toStdString();
    read.format = "obj";
    for (const glm::dvec3& v : text.vertices)
        read.vertices.push_back(turned(v));
    // Each face line became (vertex count - 2) triangles, in file order.
    std::vector<int> triangleLines;
    for (const ObjText::Face& face : text.faces)
        triangleLines.insert(triangleLines.end(), face.vertexCount - 2, face.line);
    size_t triangle = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        const auto& mesh = shape.mesh;
        size_t index = 0;
        for (size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
            const int count = mesh.num_face_vertices[f];
            Polygon polygon;
            polygon.firstIndex = static_cast<uint32_t>(read.indices.size());
            polygon.vertexCount = static_cast<uint32_t>(count);
            const int material = mesh.material_ids.empty() ? -1 : mesh.material_ids[f];
            if (material >= 0 && material < static_cast<int>(materials.size())) {
                const auto& kd = materials[material].diffuse;
                polygon.reflectance = glm::dvec3(kd[0], kd[1], kd[2]) * 255.0;
            } else {
                polygon.reflectance = glm::dvec3(noMaterialGrey);
            }
            polygon.sourceLine = triangle < triangleLines.size() ? triangleLines[triangle] : 0;
            // What the pipeline will index, held to what was read, whatever tinyobjloader did.
            if (count < 3 || index + count > mesh.indices.size()) {
                error = {file, polygon.sourceLine, QStringLiteral("a face could not be read")};
                return false;
            }
            for (int k = 0; k < count; ++k) {
                const int vertex = mesh.indices[index + k].vertex_index;
                if (vertex < 0 || static_cast<size_t>(vertex) >= read.vertices.size()) {
                    error = {file, polygon.sourceLine,
                             QStringLiteral("a face names vertex %1, which does not exist")
                                 .arg(vertex + 1)};
                    return false;
                }
                read.indices.push_back(static_cast<uint32_t>(vertex));
            }
            index += count;
            ++triangle;
            read.polygons.push_back(polygon);
        }
    }
    if (triangle != triangleLines.size())
        for (Polygon& polygon : read.polygons)
            polygon.sourceLine = 0; // the triangulation did not keep to one face at a time
    if (read.polygons.empty()) {
        error = {file, 0, QStringLiteral("no face could be read, so there is nothing to draw")};
        return false;
    }
    read.lights.push_back(towardsTheViewer);
    scene = std::move(read);
    return true;
}

} // namespace pipestep
