#include "objreader.h"

#include "scenecheck.h"
#include "textlines.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cmath>
#include <set>
#include <tiny_obj_loader.h>

namespace pipestep {

namespace {

constexpr float noMaterialGrey = 200.0f;
const Light towardsTheViewer{{0.0f, 0.0f, -1.0f}, {1.0f, 1.0f, 1.0f}, 0};

const std::set<std::string_view> objKeywords = {"v",      "vt",  "vn",   "vp",  "f",      "l",
                                                "p",      "o",   "g",    "s",   "mtllib", "usemtl",
                                                "cstype", "deg", "curv", "surf"};

struct Face {
    int line;
    int vertexCount;
};

// tinyobjloader reads numbers leniently (garbage becomes 0) and skips bad faces; check the
// file first so every problem has its line.
bool checkObjText(const std::vector<TextLine>& lines, const QString& file, std::vector<Face>& faces,
                  QStringList& materialFiles, LoadError& error)
{
    long vertices = 0;
    QString why;
    for (const TextLine& line : lines) {
        const auto fields = splitWhitespace(line.text);
        if (fields.empty() || fields[0].front() == '#')
            continue;
        const std::string_view keyword = fields[0];
        if (keyword == "v") {
            if (fields.size() < 4) {
                error = {file, line.number,
                         QStringLiteral("a vertex needs x y z, this one has %1 numbers")
                             .arg(fields.size() - 1)};
                return false;
            }
            for (size_t i = 1; i < fields.size() && i <= 4; ++i) {
                double value;
                if (!parseNumber(fields[i], value, why)) {
                    error = {file, line.number, why};
                    return false;
                }
            }
            ++vertices;
        } else if (keyword == "f") {
            if (fields.size() < 4) {
                error = {file, line.number,
                         QStringLiteral("a face needs at least 3 vertices, this one has %1")
                             .arg(fields.size() - 1)};
                return false;
            }
            for (size_t i = 1; i < fields.size(); ++i) {
                const std::string_view ref = fields[i].substr(0, fields[i].find('/'));
                double index;
                if (!parseNumber(ref, index, why) || index != std::floor(index)) {
                    error = {file, line.number,
                             QStringLiteral("%1 is not a vertex index").arg(quoted(fields[i]))};
                    return false;
                }
                const long resolved =
                    index < 0 ? vertices + static_cast<long>(index) + 1 : static_cast<long>(index);
                if (index == 0 || resolved < 1 || resolved > vertices) {
                    error = {file, line.number,
                             QStringLiteral("vertex %1 does not exist: %2 vertices come "
                                            "before this face")
                                 .arg(quoted(ref))
                                 .arg(vertices)};
                    return false;
                }
            }
            faces.push_back({line.number, static_cast<int>(fields.size()) - 1});
        } else if (keyword == "mtllib") {
            for (size_t i = 1; i < fields.size(); ++i)
                materialFiles << QString::fromUtf8(fields[i].data(),
                                                   static_cast<int>(fields[i].size()));
        } // other statements (normals, texture coordinates, groups...) do not matter here
    }
    if (faces.empty()) {
        error = {file, lines.empty() ? 1 : lines.back().number,
                 QStringLiteral("the file has no faces (f lines), so there is nothing to draw")};
        return false;
    }
    return true;
}

// Reflectance 0-255 is Kd 0-1; check each Kd line of the material files so a bad one has its
// file and line.
bool checkMaterials(const QString& objFile, const QStringList& materialFiles, LoadError& error)
{
    const QDir folder = QFileInfo(objFile).absoluteDir();
    for (const QString& name : materialFiles) {
        const QString path = folder.filePath(name);
        QFile mtl(path);
        if (!mtl.open(QIODevice::ReadOnly))
            continue; // tinyobjloader warns; faces fall back to grey
        const QByteArray bytes = mtl.readAll();
        QString why;
        for (const TextLine& line : splitLines(bytes)) {
            const auto fields = splitWhitespace(line.text);
            if (fields.empty() || fields[0] != "Kd")
                continue;
            for (size_t i = 1; i < fields.size() && i <= 3; ++i) {
                double value;
                if (!parseNumber(fields[i], value, why)) {
                    error = {path, line.number, why};
                    return false;
                }
                if (value < 0 || value > 1) {
                    error = {path, line.number,
                             QStringLiteral("Kd %1 is outside 0-1 (reflectance 0-255)")
                                 .arg(quoted(fields[i]))};
                    return false;
                }
            }
        }
    }
    return true;
}

} // namespace

bool looksLikeObj(const QByteArray& bytes)
{
    for (const TextLine& line : splitLines(bytes)) {
        const auto fields = splitWhitespace(line.text);
        if (fields.empty() || fields[0].front() == '#')
            continue;
        return objKeywords.count(fields[0]) > 0;
    }
    return false;
}

bool readObj(const QByteArray& bytes, const QString& file, Scene& scene, LoadError& error)
{
    std::vector<Face> faces;
    QStringList materialFiles;
    if (!checkObjText(splitLines(bytes), file, faces, materialFiles, error) ||
        !checkMaterials(file, materialFiles, error))
        return false;

    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = QFileInfo(file).absolutePath().toStdString() + "/";
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(QFile::encodeName(file).toStdString(), config)) {
        error = {file, 0, QString::fromStdString(reader.Error()).trimmed()};
        return false;
    }

    // Each face line became (vertex count - 2) triangles, in file order.
    std::vector<int> triangleLines;
    for (const Face& face : faces)
        triangleLines.insert(triangleLines.end(), face.vertexCount - 2, face.line);

    Scene read;
    read.sourcePath = file.toStdString();
    read.format = "obj";
    const auto& positions = reader.GetAttrib().vertices;
    for (size_t v = 0; v + 2 < positions.size(); v += 3)
        read.vertices.emplace_back(positions[v], -positions[v + 1], -positions[v + 2]);
    const auto& materials = reader.GetMaterials();
    size_t triangle = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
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
                polygon.reflectance = glm::vec3(kd[0], kd[1], kd[2]) * 255.0f;
            } else {
                polygon.reflectance = glm::vec3(noMaterialGrey);
            }
            polygon.sourceLine = triangle < triangleLines.size() ? triangleLines[triangle] : 0;
            for (int k = 0; k < count; ++k)
                read.indices.push_back(static_cast<uint32_t>(mesh.indices[index + k].vertex_index));
            index += count;
            ++triangle;
            read.polygons.push_back(polygon);
        }
    }
    if (triangle != triangleLines.size())
        for (Polygon& polygon : read.polygons)
            polygon.sourceLine = 0; // the triangulation did not keep to one face at a time
    read.lights.push_back(towardsTheViewer);
    scene = std::move(read);
    return true;
}

} // namespace pipestep
