// SPDX-License-Identifier: MIT
// What a student reads agrees with working the lecture's formulas out in double precision:
// every screen vertex, unit normal, cosine, colour and edge crossing of whole runs, held to a
// computation of its own written here from the formulas (plain arrays, none of the pipeline's
// code), on a scene of small triangles like the Stanford bunny's, on polygon soups full of
// slivers, and on the course's scenes at 1920 x 1080.
#include "cursor.h"
#include "pipeline.h"
#include "sceneloader.h"

#include <QDir>
#include <QTest>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

using namespace pipestep;

Q_DECLARE_METATYPE(std::shared_ptr<Scene>)
Q_DECLARE_METATYPE(Settings)

namespace {

using Vec = std::array<double, 3>;
using Matrix = std::array<std::array<double, 4>, 4>; // row-major, as on the slides

Matrix identity()
{
    Matrix m{};
    for (int i = 0; i < 4; ++i)
        m[i][i] = 1;
    return m;
}

Matrix product(const Matrix& a, const Matrix& b)
{
    Matrix m{};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k)
                m[r][c] += a[r][k] * b[k][c];
    return m;
}

Matrix rotation(int axis, double degrees)
{
    const double t = degrees * std::numbers::pi / 180, c = std::cos(t), s = std::sin(t);
    Matrix m = identity();
    const int i = (axis + 1) % 3, j = (axis + 2) % 3; // x: (y, z); y: (z, x); z: (x, y)
    m[i][i] = c;
    m[i][j] = -s;
    m[j][i] = s;
    m[j][j] = c;
    return m;
}

Vec apply(const Matrix& m, const Vec& v, double w = 1)
{
    Vec out{};
    for (int r = 0; r < 3; ++r)
        out[r] = m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2] + m[r][3] * w;
    return out;
}

Vec minus(const Vec& a, const Vec& b)
{
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

Vec cross(const Vec& a, const Vec& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot(const Vec& a, const Vec& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double length(const Vec& a)
{
    return std::sqrt(dot(a, a));
}

// The lecture's pipeline, stages 1 to 4a, for one run.
struct Expected {
    std::vector<Vec> screen; // per scene vertex
    std::vector<PolygonStatus> status;
    std::vector<double> normLength, bound; // |n| and 1e-6 |v2 - v1| |v3 - v2|
    std::vector<Vec> unit;
    std::vector<std::vector<double>> cosines;
    std::vector<Vec> colour;
};

Expected expected(const Scene& scene, const Settings& s)
{
    Expected e;
    // Model operations in order, then V = Rx(pitch) Ry(yaw).
    Matrix modelView = identity();
    for (const Operation& op : s.operations) {
        Matrix m = identity();
        if (op.kind == OperationKind::Translate)
            for (int i = 0; i < 3; ++i)
                m[i][3] = op.amount[i];
        else if (op.kind == OperationKind::Scale)
            for (int i = 0; i < 3; ++i)
                m[i][i] = op.amount[i];
        else
            m = rotation(static_cast<int>(op.kind) - static_cast<int>(OperationKind::RotateX),
                         op.degrees);
        modelView = product(m, modelView);
    }
    const Matrix view = product(rotation(0, s.viewPitchDegrees), rotation(1, s.viewYawDegrees));
    modelView = product(view, modelView);
    std::vector<Vec> viewVertices;
    Vec lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const glm::dvec3& v : scene.vertices) {
        viewVertices.push_back(apply(modelView, {v.x, v.y, v.z}));
        for (int i = 0; i < 3; ++i) {
            lo[i] = std::min(lo[i], viewVertices.back()[i]);
            hi[i] = std::max(hi[i], viewVertices.back()[i]);
        }
    }
    // The fit: one scale, the box centred, filling the window one way.
    double scale = 1, tx = 0, ty = 0;
    if (s.fit) {
        const double w = hi[0] - lo[0], h = hi[1] - lo[1];
        scale = w > 0 && h > 0 ? std::min(s.width / w, s.height / h)
                : w > 0        ? s.width / w
                : h > 0        ? s.height / h
                               : 1;
        tx = (s.width - scale * w) / 2 - scale * lo[0];
        ty = (s.height - scale * h) / 2 - scale * lo[1];
    }
    for (const Vec& v : viewVertices)
        e.screen.push_back({scale * v[0] + tx, scale * v[1] + ty, scale * v[2]});
    std::vector<Vec> lights;
    std::vector<Vec> intensities;
    for (const Light& light : s.lights ? *s.lights : scene.lights) {
        const Vec d = apply(view, {light.direction.x, light.direction.y, light.direction.z}, 0);
        const double l = length(d);
        lights.push_back({d[0] / l, d[1] / l, d[2] / l});
        intensities.push_back({light.intensity.x, light.intensity.y, light.intensity.z});
    }
    for (size_t p = 0; p < scene.polygons.size(); ++p) {
        const Polygon& polygon = scene.polygons[p];
        auto corner = [&](int k) { return e.screen[scene.indices[polygon.firstIndex + k]]; };
        const Vec a = minus(corner(1), corner(0)), b = minus(corner(2), corner(1));
        const Vec n = cross(a, b);
        e.normLength.push_back(length(n));
        e.bound.push_back(1e-6 * length(a) * length(b));
        double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
        for (uint32_t k = 0; k < polygon.vertexCount; ++k) {
            minX = std::min(minX, corner(k)[0]);
            maxX = std::max(maxX, corner(k)[0]);
            minY = std::min(minY, corner(k)[1]);
            maxY = std::max(maxY, corner(k)[1]);
        }
        PolygonStatus status = PolygonStatus::Visible;
        if (e.normLength.back() <= e.bound.back())
            status = PolygonStatus::Degenerate;
        else if (n[2] > 0)
            status = PolygonStatus::Culled;
        else if (maxX <= 0 || minX >= s.width || maxY <= 0 || minY >= s.height)
            status = PolygonStatus::Clipped;
        e.status.push_back(status);
        const double l = e.normLength.back();
        const Vec unit = l > 0 ? Vec{n[0] / l, n[1] / l, n[2] / l} : Vec{};
        e.unit.push_back(unit);
        std::vector<double> cosines;
        Vec light{s.ambient.x, s.ambient.y, s.ambient.z};
        for (size_t k = 0; k < lights.size(); ++k) {
            cosines.push_back(dot(unit, lights[k]));
            for (int c = 0; c < 3; ++c)
                light[c] += intensities[k][c] * std::max(0.0, cosines.back());
        }
        e.cosines.push_back(cosines);
        Vec colour;
        for (int c = 0; c < 3; ++c)
            colour[c] = std::min(1.0, light[c] * polygon.reflectance[c] / 255);
        e.colour.push_back(colour);
    }
    return e;
}

// The largest differences a run shows from the reference, and the statuses that differ where
// the reference is not itself on the edge (|n| within a factor of 4 of the bound).
struct Agreement {
    double vertex = 0, unitNormal = 0, cosine = 0, colour = 0, crossing = 0;
    int statusDiffers = 0, onTheEdge = 0, degenerate = 0, spansDiffer = 0;
};

Agreement compare(std::shared_ptr<const Scene> scene, const Settings& settings)
{
    Agreement a;
    const auto trace = run(scene, settings);
    if (!trace)
        return a;
    const Expected e = expected(*scene, settings);
    for (size_t v = 0; v < e.screen.size(); ++v)
        for (int i = 0; i < 3; ++i)
            a.vertex = std::max(a.vertex, std::abs(trace->screenVertices[v][i] - e.screen[v][i]));
    Cursor cursor(trace);
    for (int p = 0; p < trace->polygonCount(); ++p) {
        const PolygonRecord& r = trace->polygons[p];
        const bool edge = e.normLength[p] >= e.bound[p] / 4 && e.normLength[p] <= 4 * e.bound[p];
        a.onTheEdge += edge;
        a.degenerate += e.status[p] == PolygonStatus::Degenerate;
        if (r.status != e.status[p]) {
            a.statusDiffers += !edge;
            continue;
        }
        if (r.status == PolygonStatus::Degenerate)
            continue;
        for (int i = 0; i < 3; ++i)
            a.unitNormal = std::max(a.unitNormal, std::abs(r.unitNormal()[i] - e.unit[p][i]));
        if (r.status != PolygonStatus::Visible)
            continue;
        for (int k = 0; k < trace->lightCount(); ++k)
            a.cosine = std::max(a.cosine, std::abs(trace->cosine(p, k) - e.cosines[p][k]));
        for (int c = 0; c < 3; ++c)
            a.colour = std::max(a.colour, std::abs(r.colour[c] - e.colour[p][c]));
        // The edge list: at each scanline centre, where the polygon's edges cross it, and so
        // the pixel centres covered, xL <= x + 0.5 < xR.
        const Polygon& polygon = scene->polygons[p];
        const int n = static_cast<int>(polygon.vertexCount);
        for (const EdgeRow& row : cursor.edgeList(p)) {
            const double y = row.y + 0.5;
            double xL = 1e300, xR = -1e300;
            for (int k = 0; k < n; ++k) {
                Vec from = e.screen[scene->indices[polygon.firstIndex + k]];
                Vec to = e.screen[scene->indices[polygon.firstIndex + (k + 1) % n]];
                if (from[1] > to[1])
                    std::swap(from, to);
                if (!(from[1] <= y && y < to[1]))
                    continue;
                const double x = from[0] + (y - from[1]) / (to[1] - from[1]) * (to[0] - from[0]);
                xL = std::min(xL, x);
                xR = std::max(xR, x);
            }
            a.crossing = std::max({a.crossing, std::abs(row.xL - xL), std::abs(row.xR - xR)});
            const int first = std::max(0, static_cast<int>(std::ceil(xL - 0.5)));
            const int end = std::min(settings.width, static_cast<int>(std::ceil(xR - 0.5)));
            const PixelSpan span = coveredPixels(row, settings.width);
            a.spansDiffer += std::max(0, end - first) != span.count() ||
                             (span.count() > 0 && span.first != first);
        }
    }
    return a;
}

// A sphere of small triangles, its vertices moved a little at random: at 800 x 800 most
// triangles are a pixel or two across, as the Stanford bunny's are.
std::shared_ptr<Scene> smallTriangles(int stacks, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    const int slices = 2 * stacks;
    auto scene = std::make_shared<Scene>();
    scene->format = "generated";
    scene->lights.push_back({{0.3, -0.5, -1}, {1, 1, 1}});
    std::vector<glm::dvec3> ring;
    for (int i = 0; i <= stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const double theta = std::numbers::pi * (i + 0.5 * jitter(random)) / stacks;
            const double phi = 2 * std::numbers::pi * (j + jitter(random)) / slices;
            scene->vertices.push_back({std::sin(theta) * std::cos(phi), std::cos(theta),
                                       std::sin(theta) * std::sin(phi)});
        }
    auto at = [&](int i, int j) { return static_cast<uint32_t>(i * slices + (j % slices)); };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j)
            for (const std::array<uint32_t, 3> t :
                 {std::array{at(i, j), at(i, j + 1), at(i + 1, j + 1)},
                  std::array{at(i, j), at(i + 1, j + 1), at(i + 1, j)}}) {
                Polygon polygon;
                polygon.firstIndex = static_cast<uint32_t>(scene->indices.size());
                polygon.vertexCount = 3;
                polygon.reflectance = {200, 180, 160};
                scene->indices.insert(scene->indices.end(), t.begin(), t.end());
                scene->polygons.push_back(polygon);
            }
    return scene;
}

// Triangles at every scale, a third of them slivers: the third vertex on the line through the
// first two, off it by nothing at all up to a thousandth of their distance.
std::shared_ptr<Scene> sliverSoup(int count, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1, 1);
    auto scene = std::make_shared<Scene>();
    scene->format = "generated";
    scene->lights.push_back({{0, 0, -1}, {1, 1, 1}});
    scene->lights.push_back({{1, -1, -0.5}, {0.5, 0.2, 0.1}});
    for (int i = 0; i < count; ++i) {
        const double size = std::pow(10.0, 3 * unit(random)); // 0.001 to 1000
        const glm::dvec3 a(unit(random), unit(random), unit(random));
        const glm::dvec3 b = a + size * glm::dvec3(unit(random), unit(random), unit(random));
        glm::dvec3 c = a + size * glm::dvec3(unit(random), unit(random), unit(random));
        if (i % 3 == 0) {
            const double off = i % 9 == 0 ? 0.0 : std::pow(10.0, -3 - 9 * (unit(random) + 1) / 2);
            c = a + (b - a) * (2 * unit(random)) +
                off * glm::length(b - a) * glm::dvec3(unit(random), unit(random), unit(random));
        }
        scene->addPolygon({a * 100.0, b * 100.0, c * 100.0}, {255, 128, 64});
    }
    return scene;
}

Settings turned(int width, int height)
{
    Settings s;
    s.width = width;
    s.height = height;
    s.operations = {Operation::rotate(OperationKind::RotateY, 33.3),
                    Operation::scale({1.5, 0.75, 1.25}), Operation::translate({10, -20, 5})};
    s.viewPitchDegrees = 17;
    s.viewYawDegrees = -41;
    return s;
}

} // namespace

class TestPrecision : public QObject {
    Q_OBJECT
private slots:
    void agreesWithDoublePrecision_data();
    void agreesWithDoublePrecision();
    void collinearPolygonsAreDegenerate();
};

void TestPrecision::agreesWithDoublePrecision_data()
{
    QTest::addColumn<std::shared_ptr<Scene>>("scene");
    QTest::addColumn<Settings>("settings");
    QTest::newRow("small triangles at 800x800")
        << smallTriangles(120, 1) << turned(800, 800); // 57,600 triangles
    QTest::newRow("slivers, fitted") << sliverSoup(3000, 2) << turned(1920, 1080);
    Settings unfitted = turned(600, 600);
    unfitted.fit = false;
    QTest::newRow("slivers, unfitted") << sliverSoup(3000, 3) << unfitted;
    // The course's scenes, and the lessons' own, at 1920 x 1080.
    QStringList files;
    for (const QString& name : QDir(PIPESTEP_COURSE_SCENES).entryList({"*.txt"}))
        files << QDir(PIPESTEP_COURSE_SCENES).filePath(name);
    for (const QString& lesson :
         QDir(PIPESTEP_SOURCE_DIR "/lessons").entryList(QDir::Dirs | QDir::NoDotAndDotDot))
        for (const QString& name :
             QDir(PIPESTEP_SOURCE_DIR "/lessons/" + lesson).entryList({"*.txt"}))
            files << QStringLiteral(PIPESTEP_SOURCE_DIR "/lessons/%1/%2").arg(lesson, name);
    // Others of one's own, such as the Stanford bunny (PIPESTEP_PRECISION_SCENES, a list).
    for (const QString& file :
         qEnvironmentVariable("PIPESTEP_PRECISION_SCENES").split(':', Qt::SkipEmptyParts))
        files << file;
    for (const QString& file : files) {
        auto scene = std::make_shared<Scene>();
        LoadError error;
        QVERIFY2(loadScene(file, *scene, error), qPrintable(error.message()));
        QTest::newRow(qPrintable(QFileInfo(file).fileName())) << scene << turned(1920, 1080);
    }
}

void TestPrecision::agreesWithDoublePrecision()
{
    QFETCH(std::shared_ptr<Scene>, scene);
    QFETCH(Settings, settings);
    const Agreement a = compare(scene, settings);
    qDebug("vertex %.2g, unit normal %.2g, cosine %.2g, colour %.2g, crossing %.2g; %d "
           "degenerate, %d on the edge",
           a.vertex, a.unitNormal, a.cosine, a.colour, a.crossing, a.degenerate, a.onTheEdge);
    QVERIFY2(a.vertex <= 1e-6, qPrintable(QString::number(a.vertex)));
    QVERIFY2(a.unitNormal <= 1e-6, qPrintable(QString::number(a.unitNormal)));
    QVERIFY2(a.cosine <= 1e-6, qPrintable(QString::number(a.cosine)));
    QVERIFY2(a.colour <= 1e-6, qPrintable(QString::number(a.colour)));
    QVERIFY2(a.crossing <= 1e-6, qPrintable(QString::number(a.crossing)));
    QCOMPARE(a.statusDiffers, 0);
    QCOMPARE(a.spansDiffer, 0);
}

void TestPrecision::collinearPolygonsAreDegenerate()
{
    // Three points on one line, turned and fitted: in exact arithmetic n = 0, whatever
    // rounding leaves of it. Never culled or drawn with a normal of noise.
    auto scene = std::make_shared<Scene>();
    scene->lights.push_back({{0, 0, -1}, {1, 1, 1}});
    scene->addPolygon({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {255, 255, 255});
    scene->addPolygon({{0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}, {0.7, 0.8, 0.9}}, {255, 255, 255});
    scene->addPolygon({{3, -1, 7}, {3, -1, 7}, {5, 2, 1}}, {255, 255, 255}); // two the same
    scene->addPolygon({{0, 0, 0}, {10, 0, 0}, {0, 10, 0}}, {255, 255, 255}); // for the box
    for (const Settings& settings : {turned(800, 800), turned(1920, 1080)}) {
        const auto trace = run(scene, settings);
        for (int p = 0; p < 3; ++p) {
            QCOMPARE(trace->polygons[p].status, PolygonStatus::Degenerate);
            QCOMPARE(trace->polygons[p].unitNormal(), glm::dvec3(0.0));
        }
    }
}

QTEST_APPLESS_MAIN(TestPrecision)
#include "tst_precision.moc"
