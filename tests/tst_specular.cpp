// SPDX-License-Identifier: MIT
// Shiny surfaces, Phong's reflection model in view space: r_k = 2 (n . d_k) n - d_k,
// v = (0, 0, -1), and O_c = min(1, (a_c + sum_k I_kc max(0, cos_k)) R_c
// + sum_k ks I_kc max(0, r_k . v)^p), the highlight only where n . d_k > 0.
#include "explanation.h"
#include "numbertext.h"
#include "pipeline.h"
#include "quantity.h"
#include "sceneloader.h"
#include "settingsjson.h"
#include "settingsreader.h"
#include "shading.h"
#include "shadingbreakdown.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <glm/geometric.hpp>

#include <cmath>

using namespace pipestep;

namespace {

bool near(glm::dvec3 a, glm::dvec3 b, double eps)
{
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::dvec3(eps)));
}

const glm::dvec3 towardsViewer(0, 0, -1); // a face turned to the viewer (n.z < 0)

std::shared_ptr<Scene> courseBall()
{
    const QDir scenes(PIPESTEP_COURSE_SCENES);
    if (!scenes.exists())
        return nullptr;
    auto scene = std::make_shared<Scene>();
    LoadError error;
    if (!loadScene(scenes.filePath("comp261-a-ball.txt"), *scene, error))
        qFatal("%s", qPrintable(error.message()));
    return scene;
}

// The formula in float64, written out again from the statement, with the normal
// from the cross product of the screen vertices and the light from the scene file.
glm::dvec3 reference(glm::dvec3 n, glm::dvec3 d, glm::dvec3 intensity, glm::dvec3 ambient,
                     glm::dvec3 reflectance, double ks, double p)
{
    const double cosine = n.x * d.x + n.y * d.y + n.z * d.z;
    glm::dvec3 o;
    for (int c = 0; c < 3; ++c) {
        double value = (ambient[c] + intensity[c] * std::max(0.0, cosine)) * reflectance[c] / 255;
        if (cosine > 0) {
            const double rz = 2 * cosine * n.z - d.z;
            value += ks * intensity[c] * std::pow(std::max(0.0, -rz), p);
        }
        o[c] = std::min(1.0, value);
    }
    return o;
}

} // namespace

class TestSpecular : public QObject {
    Q_OBJECT
private slots:
    void highlightOfOneLightByHand();
    void noHighlightFromALightBehind();
    void matteIsTheLectureFormula();
    void theBreakdownAndExplanationShowTheHighlight();
    void flatHighlightOnTheCourseBall();
    void phongHighlightPixelByPixel();
    void gouraudAndPhongAgreeWhereTheNormalsAreEqual();
    void aPixelsWorkingIsItsColour();
    void settingsReadAndWriteIt();
};

void TestSpecular::highlightOfOneLightByHand()
{
    // n = (0, 0, -1), d = (0, 0.6, -0.8): cos = 0.8; r = 2 x 0.8 x (0, 0, -1) - d = (0, -0.6,
    // -0.8), r . v = 0.8. ks = 0.5, p = 2: 0.5 x 1 x 0.8^2 = 0.32 per channel, the light's
    // white. Ambient 0.2, R = (255, 0, 51)/255: diffuse (0.2 + 0.8) R = (1, 0, 0.2); with the
    // highlight (1.32, 0.32, 0.52), red clamped to 1.
    const ViewLight light{{0, 0.6, -0.8}, {1, 1, 1}};
    double cosine = 0, rDotV = 0;
    const glm::dvec3 o = illumination(towardsViewer, {&light, 1}, glm::dvec3(0.2), {255, 0, 51},
                                      Specular{0.5, 2}, {&cosine, 1}, {&rDotV, 1});
    QVERIFY(std::abs(cosine - 0.8) < 1e-12);
    QVERIFY(std::abs(rDotV - 0.8) < 1e-12);
    QVERIFY(near(mirrorDirection(towardsViewer, light.direction, cosine), {0, -0.6, -0.8}, 1e-12));
    QVERIFY(near(o, {1.0, 0.32, 0.52}, 1e-12));

    // A coloured light colours the highlight: I = (0, 1, 0) lights green only, light per
    // channel (0.2, 1, 0.2), diffuse (0.2 x 1, 1 x 0, 0.2 x 0.2) = (0.2, 0, 0.04), and the
    // highlight 0.5 x (0, 1, 0) x 0.64 adds 0.32 to green alone: (0.2, 0.32, 0.04).
    const ViewLight green{{0, 0.6, -0.8}, {0, 1, 0}};
    const glm::dvec3 g =
        illumination(towardsViewer, {&green, 1}, glm::dvec3(0.2), {255, 0, 51}, Specular{0.5, 2});
    QVERIFY(near(g, {0.2, 0.32, 0.04}, 1e-12));
}

void TestSpecular::noHighlightFromALightBehind()
{
    // n = (0, 1, 0), d = (0, -0.6, 0.8): cos = -0.6, the light behind the surface. Its mirror
    // direction r = 2 x (-0.6) x (0, 1, 0) - d = (0, -0.6, -0.8) points at the viewer
    // (r . v = 0.8), but a light behind the surface makes no highlight: O = a R = 0.3.
    const ViewLight light{{0, -0.6, 0.8}, {1, 1, 1}};
    double cosine = 0, rDotV = 0;
    const glm::dvec3 o = illumination({0, 1, 0}, {&light, 1}, glm::dvec3(0.3), {255, 255, 255},
                                      Specular{1, 1}, {&cosine, 1}, {&rDotV, 1});
    QVERIFY(std::abs(cosine + 0.6) < 1e-12);
    QVERIFY(std::abs(rDotV - 0.8) < 1e-12);
    QVERIFY(near(o, glm::dvec3(0.3), 1e-12));
    QCOMPARE(highlightPower(Specular{1, 1}, cosine, rDotV), 0.0);
    // Facing the light, r . v < 0 (the mirror points away from the viewer): none either.
    QCOMPARE(highlightPower(Specular{1, 1}, 0.5, -0.2), 0.0);
}

void TestSpecular::matteIsTheLectureFormula()
{
    // ks = 0: the highlight is not added at all, so the colour is Lambert's to the last bit,
    // and the run keeps no r . v.
    const ViewLight light{{0, 0.6, -0.8}, {1, 1, 1}};
    const glm::dvec3 matte = lambert(towardsViewer, {&light, 1}, glm::dvec3(0.2), {200, 100, 50});
    QCOMPARE(
        illumination(towardsViewer, {&light, 1}, glm::dvec3(0.2), {200, 100, 50}, Specular{0, 50}),
        matte);
    QCOMPARE(matte, (glm::dvec3(0.2) + 0.8) * (glm::dvec3(200, 100, 50) / 255.0));
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {10, 10, 0}}, {255, 255, 255});
    scene->lights.push_back({towardsViewer, {1, 1, 1}});
    const auto trace = run(scene, Settings());
    QVERIFY(!trace->shiny());
    QVERIFY(trace->reflections.empty());
}

void TestSpecular::theBreakdownAndExplanationShowTheHighlight()
{
    // The first case above as a run: a triangle facing the viewer, light (0, 0.6, -0.8).
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {10, 10, 0}}, {255, 0, 51});
    Settings settings;
    settings.ambient = glm::dvec3(0.2);
    settings.lights = std::vector<Light>{{{0, 0.6, -0.8}, {1, 1, 1}}};
    settings.specular = {0.5, 2};
    const auto trace = run(scene, settings);
    QVERIFY(trace->shiny());
    QVERIFY(std::abs(trace->reflection(0, 0) - 0.8) < 1e-12);
    QVERIFY(std::abs(trace->highlightPower(0, 0) - 0.64) < 1e-12);
    QVERIFY(near(trace->polygons[0].colour, {1.0, 0.32, 0.52}, 1e-12));
    const ShadingBreakdown b = shadingBreakdown(*trace, 0);
    QVERIFY(near(b.diffuse, {1.0, 0.0, 0.2}, 1e-12));
    QVERIFY(near(b.lights[0].mirror, {0, -0.6, -0.8}, 1e-12));
    QVERIFY(near(b.highlight, glm::dvec3(0.32), 1e-12));
    QVERIFY(b.clamped[0] && !b.clamped[1] && !b.clamped[2]);
    QCOMPARE(b.colour, trace->polygons[0].colour); // exactly the pipeline's colour

    const std::string text = explanationText(shadingExplanation(*trace, 0));
    for (const char* line :
         {"r_1 = 2 (n^ . d^_1) n^ - d^_1 = 2 \u00d7 0.8000 \u00d7 (0.0000, 0.0000, -1.0000) - "
          "(0.0000, 0.6000, -0.8000) = (0.0000, -0.6000, -0.8000)\n",
          "r_1 . v = -r_z = 0.8000, max(0, r . v)^p = 0.8000^2 = 0.6400\n",
          "= diffuse: 1.0000, 0.0000, 0.2000\n",
          "+ k_s I_1 max(0, r_1 . v)^p: + 0.5000 \u00d7 1.0000 \u00d7 0.6400, + 0.5000 \u00d7 "
          "1.0000 "
          "\u00d7 0.6400, + 0.5000 \u00d7 1.0000 \u00d7 0.6400\n",
          "= before the clamp: 1.3200, 0.3200, 0.5200\n",
          "O = min(1, \u00b7): 1.0000 (clamped), 0.3200, 0.5200\n"})
        QVERIFY2(text.find(line) != std::string::npos, qPrintable(QString::fromStdString(text)));
    const std::string html = explanationHtml(shadingExplanation(*trace, 0));
    QVERIFY(html.find("max(0, r<sub>k</sub> . v)<sup>p</sup>") != std::string::npos);
}

void TestSpecular::flatHighlightOnTheCourseBall()
{
    const auto ball = courseBall();
    if (!ball)
        QFAIL("the course scenes are missing from tests/data/scenes");
    Settings settings;
    settings.specular = {0.6, 20};
    const auto trace = run(ball, settings);
    const glm::dvec3 d = glm::normalize(ball->lights[0].direction); // the view turns nothing
    int shining = 0;
    for (int p = 0; p < trace->polygonCount(); ++p) {
        if (trace->polygons[p].status != PolygonStatus::Visible)
            continue;
        const glm::dvec3 v1 = trace->screenVertex(p, 0), v2 = trace->screenVertex(p, 1),
                         v3 = trace->screenVertex(p, 2);
        const glm::dvec3 n = glm::normalize(glm::cross(v2 - v1, v3 - v2));
        const glm::dvec3 want = reference(n, d, ball->lights[0].intensity, settings.ambient,
                                          ball->polygons[p].reflectance, 0.6, 20);
        QVERIFY2(near(trace->polygons[p].colour, want, 1e-12), qPrintable(QString::number(p)));
        const glm::dvec3 matte = reference(n, d, ball->lights[0].intensity, settings.ambient,
                                           ball->polygons[p].reflectance, 0, 20);
        shining += want.r - matte.r > 0.05; // red: R_r = 10/255, far from the clamp
    }
    QVERIFY2(shining > 0, "no polygon of the ball has a highlight worth the name");
}

void TestSpecular::phongHighlightPixelByPixel()
{
    // The ball made black (R = 0) with no ambient: a pixel's colour is its highlight alone,
    // ks I max(0, r . v)^p with the normal interpolated across its triangle. Worked out here
    // at each pixel centre from the triangle's corners (barycentric weights, the vertex
    // normals the run gives), every pixel agrees, and the brightest pixel is where r . v is
    // largest.
    const auto ball = courseBall();
    if (!ball)
        QFAIL("the course scenes are missing from tests/data/scenes");
    for (Polygon& p : ball->polygons)
        p.reflectance = glm::dvec3(0.0);
    Settings settings;
    settings.width = settings.height = 300;
    settings.ambient = glm::dvec3(0.0);
    settings.shading = Shading::Phong;
    settings.specular = {0.8, 10};
    const auto trace = run(ball, settings);
    const glm::dvec3 d = trace->viewLights[0].direction;
    double bestReflection = -2, brightest = -1;
    size_t bestPixel = 0, brightestPixel = 0;
    int lit = 0;
    for (int y = 0; y < trace->height(); ++y)
        for (int x = 0; x < trace->width(); ++x) {
            const size_t i = static_cast<size_t>(y) * trace->width() + x;
            const int owner = trace->finalBuffers.owner[i];
            if (owner < 0)
                continue;
            const glm::dvec2 c(x + 0.5, y + 0.5);
            glm::dvec3 corner[3], normal[3];
            for (int k = 0; k < 3; ++k) {
                corner[k] = trace->screenVertex(owner, k);
                normal[k] = trace->vertexNormals[ball->vertexIndex(owner, k)];
            }
            const glm::dvec2 a(corner[0]), b(corner[1]), e(corner[2]);
            const double area = (b.x - a.x) * (e.y - a.y) - (e.x - a.x) * (b.y - a.y);
            const double w1 = ((b.x - c.x) * (e.y - c.y) - (e.x - c.x) * (b.y - c.y)) / area;
            const double w2 = ((e.x - c.x) * (a.y - c.y) - (a.x - c.x) * (e.y - c.y)) / area;
            const glm::dvec3 n =
                glm::normalize(w1 * normal[0] + w2 * normal[1] + (1 - w1 - w2) * normal[2]);
            const double cosine = glm::dot(n, d);
            const double rDotV = -(2 * cosine * n.z - d.z);
            const double want =
                cosine > 0 ? std::min(1.0, 0.8 * std::pow(std::max(0.0, rDotV), 10)) : 0.0;
            const glm::vec3 got = trace->finalBuffers.colour[i];
            QVERIFY2(std::abs(got.g - want) < 1e-4,
                     qPrintable(QString("pixel (%1, %2): %3, worked out %4")
                                    .arg(x)
                                    .arg(y)
                                    .arg(got.g)
                                    .arg(want)));
            lit += want > 0.1;
            if (cosine > 0 && rDotV > bestReflection) {
                bestReflection = rDotV;
                bestPixel = i;
            }
            if (got.g > brightest) {
                brightest = got.g;
                brightestPixel = i;
            }
        }
    QVERIFY(lit > 100);
    QVERIFY(bestReflection > 0.99); // the highlight is on the ball, not off its edge
    QCOMPARE(trace->finalBuffers.colour[bestPixel].g, static_cast<float>(brightest));
    Q_UNUSED(brightestPixel);
}

void TestSpecular::gouraudAndPhongAgreeWhereTheNormalsAreEqual()
{
    // A flat square of two triangles: every vertex normal is the face's (0, 0, -1), so
    // Gouraud's corner colours are all the flat colour, Phong's normal is the same at every
    // pixel, and both draw the flat colour, highlight and all: light (0, 0.6, -0.8), ks 0.5,
    // p 2 as above, R = (255, 0, 51): (1, 0.32, 0.52).
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {10, 10, 0}}, {255, 0, 51});
    scene->addPolygon({{0, 0, 0}, {10, 10, 0}, {10, 0, 0}}, {255, 0, 51});
    Settings settings;
    settings.width = settings.height = 40;
    settings.ambient = glm::dvec3(0.2);
    settings.lights = std::vector<Light>{{{0, 0.6, -0.8}, {1, 1, 1}}};
    settings.specular = {0.5, 2};
    settings.shading = Shading::Gouraud;
    const auto gouraud = run(scene, settings);
    settings.shading = Shading::Phong;
    const auto phong = run(scene, settings);
    int drawn = 0;
    for (size_t i = 0; i < gouraud->finalBuffers.owner.size(); ++i) {
        QCOMPARE(gouraud->finalBuffers.owner[i], phong->finalBuffers.owner[i]);
        if (gouraud->finalBuffers.owner[i] < 0)
            continue;
        ++drawn;
        const glm::dvec3 g(gouraud->finalBuffers.colour[i]), p(phong->finalBuffers.colour[i]);
        QVERIFY(near(g, p, 1e-6));
        QVERIFY(near(g, {1.0, 0.32, 0.52}, 1e-6));
    }
    QCOMPARE(drawn, 40 * 40);
}

void TestSpecular::aPixelsWorkingIsItsColour()
{
    // The Pixel panel's working under Phong: the normal interpolated at the pixel's centre and
    // the whole formula with it end in the colour the z-buffer holds there; under Gouraud, the
    // interpolated colour is that colour. Every 97th drawn pixel of the shiny ball.
    const auto ball = courseBall();
    if (!ball)
        QFAIL("the course scenes are missing from tests/data/scenes");
    Settings settings;
    settings.width = settings.height = 200;
    settings.specular = {0.6, 20};
    for (const Shading shading : {Shading::Phong, Shading::Gouraud}) {
        settings.shading = shading;
        const auto trace = run(ball, settings);
        const FrameBuffer& buffers = trace->finalBuffers;
        int checked = 0;
        for (size_t i = 0; i < buffers.owner.size(); i += 97) {
            if (buffers.owner[i] < 0)
                continue;
            const int x = static_cast<int>(i % 200), y = static_cast<int>(i / 200);
            const std::string text =
                explanationText(pixelShadingExplanation(*trace, buffers, x, y));
            const glm::dvec3 c(buffers.colour[i]);
            auto four = [](double v) { return fixedText(v, 4); };
            const std::string expected =
                shading == Shading::Phong
                    ? "O = min(1, \u00b7): " + four(c.r) + ", " + four(c.g) + ", " + four(c.b)
                    : "O = (" + four(c.r) + ", " + four(c.g) + ", " + four(c.b) + ")";
            // A clamped channel says so after its number: "1.0000 (clamped), ...".
            std::string found = text;
            for (size_t at; (at = found.find(" (clamped)")) != std::string::npos;)
                found.erase(at, 10);
            QVERIFY2(found.find(expected) != std::string::npos,
                     qPrintable(QString::fromStdString(expected + "\n---\n" + text)));
            ++checked;
        }
        QVERIFY(checked > 50);
    }
    // A prompt on a pixel's colour shows the same working, and the colour the image has.
    settings.shading = Shading::Phong;
    auto phongTrace = run(ball, settings);
    Cursor cursor(phongTrace);
    cursor.seek(cursor.stepCount() - 1);
    Quantity colour;
    colour.kind = QuantityKind::PixelColour;
    colour.x = colour.y = 100;
    const size_t centre = 100 * 200 + 100;
    QVERIFY(phongTrace->finalBuffers.owner[centre] >= 0);
    const QuantityValue value = evaluate(colour, cursor);
    QVERIFY(value.ok());
    QCOMPARE(value.values.size(), size_t(3));
    QCOMPARE(value.values[1], static_cast<double>(phongTrace->finalBuffers.colour[centre].g));
    QVERIFY(value.worked.find("n^ = a / |a| = ") != std::string::npos);

    // Flat shading has the Shading panel's working instead; an empty pixel has none.
    settings.shading = Shading::Flat;
    const auto flat = run(ball, settings);
    QVERIFY(pixelShadingExplanation(*flat, flat->finalBuffers, 100, 100).blocks.empty());
    settings.shading = Shading::Phong;
    const auto phong = run(ball, settings);
    QCOMPARE(phong->finalBuffers.owner[0], -1);
    QVERIFY(pixelShadingExplanation(*phong, phong->finalBuffers, 0, 0).blocks.empty());
}

void TestSpecular::settingsReadAndWriteIt()
{
    // Matte settings write no specular (every earlier snapshot reads the same); shiny ones
    // write both numbers and read back to the same settings.
    Settings settings;
    QVERIFY(!settingsJson(settings).contains("specular"));
    settings.specular = {0.25, 40};
    const QJsonObject json = settingsJson(settings);
    QCOMPARE(json["specular"].toObject()["strength"].toDouble(), 0.25);
    QCOMPARE(json["specular"].toObject()["exponent"].toDouble(), 40.0);
    const auto reading = [](const QJsonObject& object, Settings& into) {
        const QByteArray text = QJsonDocument(object).toJson();
        ReadError error;
        if (readSettingsText(std::string_view(text.constData(), text.size()), "s.json", into,
                             error))
            return std::string();
        return error.what;
    };
    Settings read;
    QCOMPARE(reading(json, read), std::string());
    QCOMPARE(read.specular, settings.specular);

    // Out of range or misspelt: the field is named.
    QJsonObject bad = json;
    bad["specular"] = QJsonObject{{"strength", 1.5}, {"exponent", 20}};
    Settings kept;
    QVERIFY(reading(bad, kept).starts_with("specular.strength: "));
    bad["specular"] = QJsonObject{{"strength", 0.5}, {"exponent", 0.5}};
    QVERIFY(reading(bad, kept).starts_with("specular.exponent: "));
    bad["specular"] = QJsonObject{{"shininess", 10}};
    QVERIFY(reading(bad, kept).starts_with("specular.shininess: "));
}

QTEST_APPLESS_MAIN(TestSpecular)
#include "tst_specular.moc"
