// SPDX-License-Identifier: MIT
// A student's image against the lecture's: each pixel's class worked by hand, a run against
// its own image, colours truncated rather than rounded, and every mistake on purpose diagnosed
// as itself on the course's scenes.
#include "colourimage.h"
#include "comparisonfiles.h"
#include "diagnosis.h"
#include "imagecomparison.h"
#include "sceneloader.h"

#include <QDir>
#include <QTest>

#include <cmath>

using namespace pipestep;

class TestImageComparison : public QObject {
    Q_OBJECT
private slots:
    void classesWorkedByHand();
    void anEqualDepthTieIsNoDifference();
    void aRunAgainstItsOwnImageFindsNothing();
    void truncatedColoursAreRoundingOnly();
    void anotherFitIsEstimated();
    void everyMistakeIsDiagnosedAsItself();
};

namespace {
const QRgb grey = qRgb(128, 128, 128), red = qRgb(200, 0, 0), blue = qRgb(0, 0, 200);

QImage imageOf(int width, int height, std::initializer_list<QRgb> pixels)
{
    QImage image(width, height, QImage::Format_RGB32);
    auto p = pixels.begin();
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.setPixel(x, y, *p++);
    return image;
}

std::shared_ptr<Scene> courseScene(const QString& file)
{
    auto scene = std::make_shared<Scene>();
    LoadError error;
    if (!loadScene(QDir(PIPESTEP_COURSE_SCENES).filePath(file), *scene, error))
        return nullptr;
    return scene;
}
} // namespace

void TestImageComparison::classesWorkedByHand()
{
    // A 4 x 2 window: polygon 0 (red) owns pixels 0 and 1, polygon 1 (blue) pixels 2, 4 and 5.
    ReferenceImage reference;
    reference.image = imageOf(4, 2, {red, red, blue, grey, blue, blue, grey, grey});
    reference.owner = {0, 0, 1, -1, 1, 1, -1, -1};
    reference.polygonCount = 2;
    // Theirs: the same; one level off; polygon 0's red on polygon 1; blue on the background;
    // background on polygon 1 (a hole); green on polygon 1; the background twice.
    const QImage theirs =
        imageOf(4, 2, {red, qRgb(201, 0, 0), red, blue, grey, qRgb(10, 200, 10), grey, grey});
    const ImageComparison c = compareImages(reference, theirs);
    const std::vector<ImageVerdict> expected = {
        ImageVerdict::Same,  ImageVerdict::Rounding, ImageVerdict::OtherPolygon,
        ImageVerdict::Extra, ImageVerdict::Hole,     ImageVerdict::WrongColour,
        ImageVerdict::Same,  ImageVerdict::Same};
    QCOMPARE(c.verdicts, expected);
    QCOMPARE(c.differing(), 4);
    QCOMPARE(c.counts[static_cast<int>(ImageVerdict::Rounding)], 1);
    QCOMPARE(c.theirBackground, grey);
    QCOMPARE(c.polygons.size(), size_t(2));
    // Polygon 0: 2 to own, both right (one rounded), drawn (200, 0, 0) at the median.
    QCOMPARE(c.polygons[0].shouldOwn, 2);
    QCOMPARE(c.polygons[0].right, 2);
    QCOMPARE(c.polygons[0].drawn, red);
    // Polygon 1: 3 to own, none right, 2 wrong, 1 missing; the median of red, grey and green
    // channel by channel: r of {200, 128, 10} is 128, g of {0, 128, 200} 128, b of {0, 128, 10}
    // 10.
    QCOMPARE(c.polygons[1].shouldOwn, 3);
    QCOMPARE(c.polygons[1].right, 0);
    QCOMPARE(c.polygons[1].wrong, 2);
    QCOMPARE(c.polygons[1].missing, 1);
    QCOMPARE(c.polygons[1].reference, blue);
    QCOMPARE(c.polygons[1].drawn, qRgb(128, 128, 10));
    const QByteArray csv = comparisonCsv(c);
    QVERIFY(csv.startsWith("polygon,should_own,right,wrong,missing,"));
    QVERIFY(csv.contains("\n1,3,0,2,1,0,0,200,128,128,10\n"));
    // Their own background is theirs: black where the lecture's is grey is no difference.
    const QImage black = imageOf(4, 2, {red, red, blue, 0, blue, blue, 0, 0});
    QCOMPARE(compareImages(reference, black).differing(), 0);
}

void TestImageComparison::anEqualDepthTieIsNoDifference()
{
    // Two squares in the plane z = 5, red (0, 0) to (8, 8) and blue (4, 4) to (12, 12), each
    // of two triangles. On the overlap, x and y from 4 to 7, blue meets red's depth exactly and
    // does not pass (z < depth): the lecture keeps red, a renderer testing z <= depth draws
    // blue. Those 16 pixels are ties, no difference; blue drawn where red is alone (0 to 3)
    // is another polygon's colour.
    auto scene = std::make_shared<Scene>();
    auto square = [&](double lo, double hi, glm::dvec3 reflectance) {
        scene->addPolygon({{lo, lo, 5}, {lo, hi, 5}, {hi, hi, 5}}, reflectance);
        scene->addPolygon({{lo, lo, 5}, {hi, hi, 5}, {hi, lo, 5}}, reflectance);
    };
    square(0, 8, {255, 0, 0});
    square(4, 12, {0, 0, 255});
    Settings settings;
    settings.width = settings.height = 12;
    settings.fit = false;
    const auto trace = run(scene, settings);
    QVERIFY(trace);
    const ReferenceImage reference = referenceOf(*trace);
    int ties = 0;
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x)
            ties += reference.tie[static_cast<size_t>(y) * 12 + x];
    QCOMPARE(ties, 16);
    const QRgb blueDrawn = reference.image.pixel(10, 10);
    QImage theirs = reference.image.copy();
    for (int y = 4; y < 8; ++y)
        for (int x = 4; x < 8; ++x)
            theirs.setPixel(x, y, blueDrawn);
    ImageComparison c = compareImages(reference, theirs);
    QCOMPARE(c.counts[static_cast<int>(ImageVerdict::Tie)], 16);
    QCOMPARE(c.differing(), 0);
    theirs.setPixel(1, 2, blueDrawn); // red's alone
    c = compareImages(reference, theirs);
    QCOMPARE(c.verdicts[2 * 12 + 1], ImageVerdict::OtherPolygon);
    QCOMPARE(c.differing(), 1);
}

void TestImageComparison::aRunAgainstItsOwnImageFindsNothing()
{
    const auto scene = courseScene("comp261-a-monkey.txt");
    if (!scene)
        QFAIL("the course scenes are missing from tests/data/scenes");
    const auto trace = run(scene, Settings());
    const ReferenceImage reference = referenceOf(*trace);
    const ImageComparison c = compareImages(reference, reference.image);
    QCOMPARE(c.differing(), 0);
    QCOMPARE(c.counts[static_cast<int>(ImageVerdict::Rounding)], 0);
    QVERIFY(!estimateFit(reference, reference.image, c));
}

void TestImageComparison::truncatedColoursAreRoundingOnly()
{
    // The course's getShading truncates: (int) (255 c) where PipeStep rounds. Every polygon's
    // colour truncated by the test itself, from the Trace's 0-1 colours.
    const auto scene = courseScene("comp261-a-monkey.txt");
    if (!scene)
        QFAIL("the course scenes are missing from tests/data/scenes");
    const auto trace = run(scene, Settings());
    const ReferenceImage reference = referenceOf(*trace);
    QImage truncated = reference.image;
    int64_t changed = 0;
    for (int y = 0; y < truncated.height(); ++y)
        for (int x = 0; x < truncated.width(); ++x) {
            const int owner = trace->finalBuffers.owner[static_cast<size_t>(y) * 600 + x];
            if (owner < 0)
                continue;
            const glm::dvec3 c = trace->polygons[owner].colour;
            const QRgb t = qRgb(static_cast<int>(255 * c.r), static_cast<int>(255 * c.g),
                                static_cast<int>(255 * c.b));
            changed += t != truncated.pixel(x, y);
            truncated.setPixel(x, y, t);
        }
    QVERIFY(changed > 1000);
    const ImageComparison c = compareImages(reference, truncated);
    QCOMPARE(c.differing(), 0);
    QCOMPARE(c.counts[static_cast<int>(ImageVerdict::Rounding)], changed);
}

void TestImageComparison::anotherFitIsEstimated()
{
    // The lecture's image shrunk to 90% about the window's centre, as a fit with a margin
    // draws it: the drawn box scales by 0.9 about (300, 300), so d = 300 - 0.9 x 300 = 30.
    const auto scene = courseScene("comp261-a-monkey.txt");
    if (!scene)
        QFAIL("the course scenes are missing from tests/data/scenes");
    const auto trace = run(scene, Settings());
    const ReferenceImage reference = referenceOf(*trace);
    QImage smaller(600, 600, QImage::Format_RGB32);
    smaller.fill(grey);
    for (int y = 0; y < 540; ++y)
        for (int x = 0; x < 540; ++x)
            smaller.setPixel(30 + x, 30 + y, reference.image.pixel(x * 10 / 9, y * 10 / 9));
    const ImageComparison c = compareImages(reference, smaller);
    const auto fit = estimateFit(reference, smaller, c);
    QVERIFY(fit);
    QVERIFY(std::abs(fit->scale - 0.9) < 0.01);
    QVERIFY(std::abs(fit->dx - 30.0) < 2.0);
    QVERIFY(std::abs(fit->dy - 30.0) < 2.0);
    // The lecture's run under that fit is much nearer their image.
    const auto moved = run(scene, settingsWithFit(*trace, *fit));
    QVERIFY(moved);
    const ImageComparison again = compareImages(referenceOf(*moved), smaller);
    QVERIFY2(again.differing() * 5 < c.differing(),
             qPrintable(QStringLiteral("%1 against %2").arg(again.differing()).arg(c.differing())));
}

void TestImageComparison::everyMistakeIsDiagnosedAsItself()
{
    // Each mistake's image, on the first course scene where it draws anything differently
    // (turned 30 degrees, so a light left unturned shows), is diagnosed as that mistake first.
    const QStringList files = {"comp261-a-tetras.txt", "comp261-b-tetras.txt",
                               "comp261-a-shapes.txt", "comp261-a-bigboxes.txt",
                               "comp261-a-ball.txt",   "comp261-a-monkey.txt",
                               "comp261-a-car.txt",    "comp261-b-car.txt"};
    std::vector<std::shared_ptr<Scene>> scenes;
    for (const QString& file : files)
        if (auto scene = courseScene(file))
            scenes.push_back(scene);
    if (scenes.empty())
        QFAIL("the course scenes are missing from tests/data/scenes");
    for (const MistakeInfo& info : mistakeTable()) {
        bool diagnosed = false;
        // Under the lecture's convention turned 30 degrees, then the course's unturned (where
        // last-column-drawn's xR is a whole x, as the fitted tetrahedra have it).
        for (size_t n = 0; n < 2 * scenes.size() && !diagnosed; ++n) {
            const size_t k = n % scenes.size();
            Settings settings;
            settings.viewYawDegrees = 30.0;
            if (n >= scenes.size()) {
                setConvention(settings, Convention::Comp261);
                settings.viewYawDegrees = 0.0;
            }
            const Scene& scene = *scenes[k];
            Frame frame;
            QVERIFY(render(scene, settings, frame));
            const ReferenceImage reference =
                referenceOf(frame, settings, static_cast<int>(scene.polygons.size()));
            Settings mistaken = settings;
            mistaken.mistakes = mistakeBit(info.mistake);
            Frame wrong;
            QVERIFY(render(scene, mistaken, wrong));
            const QImage theirs =
                referenceOf(wrong, mistaken, static_cast<int>(scene.polygons.size())).image;
            const ImageComparison c = compareImages(reference, theirs);
            if (c.differing() == 0)
                continue;
            const std::vector<Candidate> ranked = diagnose(scene, settings, c, theirs);
            QVERIFY2(!ranked.empty(), info.name);
            QVERIFY2(ranked.front().mistakes == mistakeBit(info.mistake),
                     qPrintable(
                         QStringLiteral("%1 on %2: diagnosed as %3")
                             .arg(info.name, files[static_cast<qsizetype>(k)],
                                  QString::fromStdString(mistakesText(ranked.front().mistakes)))));
            QCOMPARE(ranked.front().explained, c.differing());
            QCOMPARE(ranked.front().broken, 0);
            diagnosed = true;
        }
        QVERIFY2(diagnosed,
                 qPrintable(QStringLiteral("%1 changes no course scene's image").arg(info.name)));
    }
}

QTEST_MAIN(TestImageComparison)
#include "tst_imagecomparison.moc"
