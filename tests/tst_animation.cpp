// SPDX-License-Identifier: MIT
// Animations for slides: the GIF's palette and frames, and the frames an animation draws,
// checked against hand-drawn scenes and against the stills the snapshot writes.
#include "animation.h"
#include "colourimage.h"
#include "depthheatmap.h"
#include "gifencoder.h"
#include "gifpalette.h"

#include <QBuffer>
#include <QGuiApplication>
#include <QImageReader>
#include <QTest>

using namespace pipestep;

namespace {
// A 12 x 10 window, fit off, one light straight on, no ambient: p0 red at z = 5, p1 blue in
// front of it at z = 3, overlapping it.
std::shared_ptr<const Trace> twoTriangles(double yaw = 0)
{
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{1, 1, 5}, {1, 8, 5}, {8, 8, 5}}, {255, 0, 0});
    scene->addPolygon({{4, 2, 3}, {4, 9, 3}, {11, 9, 3}}, {0, 0, 255});
    Settings settings;
    settings.width = 12;
    settings.height = 10;
    settings.fit = false;
    settings.ambient = glm::dvec3(0);
    settings.lights = std::vector<Light>{{{0, 0, -1}, {1, 1, 1}}};
    settings.viewYawDegrees = yaw;
    return run(scene, settings);
}

QByteArray gifOf(Animation& animation, AnimationReport& report)
{
    QByteArray bytes;
    QString error;
    const bool done = animation.writeGif(
        [&](const char* data, size_t size) {
            bytes.append(data, static_cast<qsizetype>(size));
            return true;
        },
        {}, report, error);
    if (!done)
        qWarning("%s", qPrintable(error));
    return bytes;
}

// Every frame of a GIF as Qt's reader puts them together, with each one's time in ms.
std::vector<QImage> decoded(const QByteArray& gif, std::vector<int>* delays = nullptr)
{
    QBuffer buffer;
    buffer.setData(gif);
    buffer.open(QIODevice::ReadOnly);
    QImageReader reader(&buffer, "gif");
    std::vector<QImage> frames;
    for (int k = 0; k < reader.imageCount(); ++k) {
        frames.push_back(reader.read().convertToFormat(QImage::Format_RGB32));
        if (delays)
            delays->push_back(reader.nextImageDelay());
    }
    return frames;
}

bool allOf(const QImage& image, const QRect& area, QRgb colour)
{
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x)
            if ((image.pixel(x, y) & 0xffffff) != (colour & 0xffffff))
                return false;
    return true;
}
} // namespace

class TestAnimation : public QObject {
    Q_OBJECT
private slots:
    void aFewColoursAreKeptExactly();
    void manyColoursAreCutToTheirMedians();
    void aFrameStoresOnlyWhatChanged();
    void aFrameOfTooManyColoursTakesTheNearest();
    void framesCountTheStepsOfTheRange_data();
    void framesCountTheStepsOfTheRange();
    void theFramesShowWhatTheStepKnows();
    void theGifPlaysTheRunToItsImage();
    void framesKeepTheirRate();
    void aTurntableFrameIsARunAtItsAngle();
    void tooManyFramesAreRefused();
    void stepsAreReadAsTheTimelineNamesThem();
};

void TestAnimation::aFewColoursAreKeptExactly()
{
    GifPalette palette;
    QImage frame(4, 2, QImage::Format_RGB32);
    frame.fill(qRgb(128, 128, 128));
    frame.setPixel(1, 1, qRgb(255, 0, 0));
    palette.add(frame);
    palette.add(qRgb(0, 0, 255), 3);
    QVERIFY(palette.exact());
    QCOMPARE(palette.distinctColours(), 3);
    // Every colour as it is, in the order of their values.
    const std::vector<QRgb> colours = palette.colours();
    QCOMPARE(colours, (std::vector<QRgb>{qRgb(0, 0, 255), qRgb(128, 128, 128), qRgb(255, 0, 0)}));
}

void TestAnimation::manyColoursAreCutToTheirMedians()
{
    // 512 colours: every green level with blue 0 and with blue 255, each once.
    GifPalette palette;
    for (int g = 0; g < 256; ++g)
        for (int b : {0, 255})
            palette.add(qRgb(0, g, b), 1);
    QVERIFY(!palette.exact());
    const std::vector<QRgb> colours = palette.colours();
    QCOMPARE(static_cast<int>(colours.size()), GifPalette::kMostColours);
    // Cut first between the two blues, then the greens into boxes of two or three levels:
    // every colour is within two levels of its nearest entry (found here by brute force).
    int worst = 0;
    for (int g = 0; g < 256; ++g)
        for (int b : {0, 255}) {
            int best = 1 << 30;
            for (QRgb c : colours)
                best = std::min(
                    best, std::max({qRed(c), std::abs(qGreen(c) - g), std::abs(qBlue(c) - b)}));
            worst = std::max(worst, best);
        }
    QVERIFY2(worst <= 2, qPrintable(QString::number(worst)));

    // A colour kept is held as it is, whatever the cut makes of the others near it.
    palette.add(qRgb(255, 255, 254), 1000);
    palette.keep(qRgb(255, 255, 255));
    const std::vector<QRgb> kept = palette.colours();
    QCOMPARE(static_cast<int>(kept.size()), GifPalette::kMostColours);
    QCOMPARE(kept.front(), qRgb(255, 255, 255));
    QVERIFY(std::find(kept.begin(), kept.end(), qRgb(255, 255, 254)) != kept.end());
}

void TestAnimation::aFrameStoresOnlyWhatChanged()
{
    const QRgb grey = qRgb(128, 128, 128), red = qRgb(255, 0, 0), blue = qRgb(0, 0, 255);
    QImage first(20, 10, QImage::Format_RGB32);
    first.fill(grey);
    QImage second = first;
    for (int y = 4; y < 6; ++y)
        for (int x = 5; x < 8; ++x)
            second.setPixel(x, y, red);
    QImage fourth = second;
    fourth.setPixel(15, 1, blue);
    fourth.setPixel(5, 4, grey);

    QByteArray bytes;
    GifEncoder encoder(first.size(), {grey, red, blue}, [&](const char* data, size_t size) {
        bytes.append(data, static_cast<qsizetype>(size));
        return true;
    });
    QString error;
    QVERIFY(encoder.begin(error));
    QVERIFY(encoder.add(first, 10, error));
    QCOMPARE(encoder.lastRectangle(), QRect(0, 0, 20, 10));
    QVERIFY(encoder.add(second, 20, error));
    QCOMPARE(encoder.lastRectangle(), QRect(5, 4, 3, 2)); // the red patch alone
    QVERIFY(encoder.add(second, 30, error));
    QCOMPARE(encoder.lastRectangle(), QRect(0, 0, 1, 1)); // nothing changed: one pixel
    QVERIFY(encoder.add(fourth, 40, error));
    QCOMPARE(encoder.lastRectangle(), QRect(QPoint(5, 1), QPoint(15, 4)));
    QVERIFY(encoder.finish(error));
    QCOMPARE(encoder.framesExact(), 4);
    QCOMPARE(encoder.bytes(), bytes.size());

    std::vector<int> delays;
    const std::vector<QImage> frames = decoded(bytes, &delays);
    QCOMPARE(frames.size(), size_t(4));
    QCOMPARE(frames[0], first);
    QCOMPARE(frames[1], second);
    QCOMPARE(frames[2], second);
    QCOMPARE(frames[3], fourth);
    QCOMPARE(delays, (std::vector<int>{100, 200, 300, 400}));
}

void TestAnimation::aFrameOfTooManyColoursTakesTheNearest()
{
    // A ramp of 300 greens in one frame: more than a table holds, so the palette's nearest;
    // a frame of 200 colours the palette lacks gets a table of its own and stays exact.
    QImage ramp(300, 2, QImage::Format_RGB32);
    QImage fewer(300, 2, QImage::Format_RGB32);
    for (int x = 0; x < 300; ++x)
        for (int y = 0; y < 2; ++y) {
            ramp.setPixel(x, y, qRgb(0, x * 255 / 299, 0));
            fewer.setPixel(x, y, qRgb(std::min(x, 199), 0, 100));
        }
    std::vector<QRgb> palette;
    for (int g = 0; g < 255; g += 5)
        palette.push_back(qRgb(0, g, 0));
    QByteArray bytes;
    GifEncoder encoder(ramp.size(), palette, [&](const char* data, size_t size) {
        bytes.append(data, static_cast<qsizetype>(size));
        return true;
    });
    QString error;
    QVERIFY(encoder.begin(error));
    QVERIFY(encoder.add(ramp, 10, error));
    QVERIFY(encoder.add(fewer, 10, error));
    QVERIFY(encoder.add(ramp, 10, error)); // the palette's again, after a table of its own
    QVERIFY(encoder.finish(error));
    QCOMPARE(encoder.framesExact(), 1);
    QCOMPARE(encoder.framesWithOwnTable(), 1);
    const std::vector<QImage> frames = decoded(bytes);
    QCOMPARE(frames.size(), size_t(3));
    QCOMPARE(frames[2], frames[0]);
    // The palette's greens are 0, 5, ..., 250: at most 2 off, and 5 above 252.
    for (int x = 0; x < 300; ++x) {
        const int green = qGreen(ramp.pixel(x, 0));
        QVERIFY2(std::abs(qGreen(frames[0].pixel(x, 0)) - green) <= (green > 252 ? 5 : 2),
                 qPrintable(QString::number(x)));
    }
    QCOMPARE(frames[1], fewer);
}

void TestAnimation::framesCountTheStepsOfTheRange_data()
{
    QTest::addColumn<int>("by");
    QTest::addColumn<int>("frames");
    // p0 covers rows 1 to 7 (centres 1.5 .. 7.5 lie in 1 <= y < 8), p1 rows 2 to 8: the run is
    // input, transform, fit, cull, each polygon's shade, edge list and 7 rows, and the image.
    QTest::newRow("by scanline: every step") << int(Granularity::Scanline) << 4 + 9 + 9 + 1;
    QTest::newRow("by stage: shade, edge list, z-buffer each")
        << int(Granularity::Stage) << 4 + 3 + 3 + 1;
    QTest::newRow("by polygon: each one drawn") << int(Granularity::Polygon) << 4 + 1 + 1 + 1;
}

void TestAnimation::framesCountTheStepsOfTheRange()
{
    QFETCH(int, by);
    QFETCH(int, frames);
    const auto trace = twoTriangles();
    QCOMPARE(trace->stepCount, 23);
    AnimationOptions options;
    options.by = static_cast<Granularity>(by);
    Animation animation(trace, options);
    QString error;
    QVERIFY2(animation.check(error), qPrintable(error));
    QCOMPARE(animation.frameCount(), frames);
    QCOMPARE(animation.steps().front(), int64_t(0));
    QCOMPARE(animation.steps().back(), int64_t(22));
    AnimationReport report;
    QCOMPARE(static_cast<int>(decoded(gifOf(animation, report)).size()), frames);
    QCOMPARE(report.frames, frames);
    QCOMPARE(report.exactFrames, frames);

    // A range inside the run: from p0's edge list (step 6) to p1's row 4 (step 4 + 9 + 2 + 2).
    options.from = 5;
    options.to = 16;
    Animation part(trace, options);
    QVERIFY(part.check(error));
    const std::vector<int64_t> scanlines{5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    const std::vector<int64_t> polygons{5, 12, 16}; // p0 finished, then p1's end is past 16
    // A stage step ends where the next stage does: p0's z-buffer, p1's shade and edge list.
    const std::vector<int64_t> stages{5, 12, 13, 14, 16};
    QCOMPARE(part.steps(), by == int(Granularity::Scanline)  ? scanlines
                           : by == int(Granularity::Polygon) ? polygons
                                                             : stages);
}

void TestAnimation::theFramesShowWhatTheStepKnows()
{
    const auto trace = twoTriangles();
    AnimationFrames frames(trace, ViewportView::All, Colormap::Viridis);
    QCOMPARE(frames.factor(), 20); // 12 x 10 made at least 240 wide, as zbuffer.png is
    const QRect image = frames.pictureRect(ViewportView::Image);
    const QRect depth = frames.pictureRect(ViewportView::Depth);
    QCOMPARE(image, QRect(0, 0, 240, 200));
    QCOMPARE(depth.size(), QSize(240, 200));
    QVERIFY(frames.pictureRect(ViewportView::Scene).left() > depth.right());
    QVERIFY(frames.size().height() >= 200 + frames.captionHeight());

    // The input step: nothing drawn, the background grey 0.5 -> 128, the heatmap empty.
    QImage frame = frames.frameAt(0).copy();
    QVERIFY(allOf(frame, image, qRgb(128, 128, 128)));
    for (int y = 0; y < 200; y += 7)
        for (int x = 0; x < 240; x += 7)
            QCOMPARE(frame.pixel(depth.left() + x, y),
                     emptyDepthColour(x, y, emptyCheckerCell(20)));

    // p0's row 4 drawn (step 4 + 2 + 3): the scanline marked across the picture, at y = 4.5
    // window pixels; red pixels of p0 above it; none of p1 yet.
    frame = frames.frameAt(9).copy();
    const QRgb scanline = qRgb(255, 60, 200);
    QVERIFY(frame.pixel(230, 90) == scanline || frame.pixel(230, 89) == scanline);
    QVERIFY(frame.pixel(230, 150) != scanline);
    QCOMPARE(frame.pixel(2 * 20 + 10, 3 * 20 + 10), qRgb(255, 0, 0));     // pixel (2, 3)
    QCOMPARE(frame.pixel(2 * 20 + 10, 6 * 20 + 10), qRgb(128, 128, 128)); // row 6 not yet

    // The image: pixel (2, 6) p0's red, (6, 7) p1's blue in front of p0, (10, 3) neither; and
    // every picture pixel the snapshot's image.png and zbuffer.png heatmap, enlarged.
    frame = frames.frameAt(22).copy();
    QCOMPARE(frame.pixel(2 * 20 + 10, 6 * 20 + 10), qRgb(255, 0, 0));
    QCOMPARE(frame.pixel(6 * 20 + 10, 7 * 20 + 10), qRgb(0, 0, 255));
    QCOMPARE(frame.pixel(10 * 20 + 10, 3 * 20 + 10), qRgb(128, 128, 128));
    const QImage still = sharpEnlarged(colourImage(*trace, trace->finalBuffers), 240);
    QCOMPARE(frame.copy(image), still.convertToFormat(QImage::Format_RGB32));
    const QImage heatmap =
        depthHeatmap(trace->finalBuffers, drawableDepthRange(*trace), Colormap::Viridis, 20);
    QCOMPARE(frame.copy(depth), heatmap);
    QVERIFY(AnimationFrames::stepCaption(*trace, 9).startsWith("Z-buffer, polygon 0 (1 of 2)"));
    QCOMPARE(AnimationFrames::stepCaption(*trace, 3), QString("Cull: 2 of 2 polygons visible"));

    // By polygon, a polygon's last step stands for it drawn whole: captioned so, and its last
    // row (7, at y = 7.5 window pixels) not marked as a scanline being drawn.
    QCOMPARE(AnimationFrames::stepCaption(*trace, 12, true),
             QString("Z-buffer, polygon 0 (1 of 2) drawn"));
    QCOMPARE(AnimationFrames::stepCaption(*trace, 12), QString("Z-buffer, polygon 0 (1 of 2), "
                                                               "scanline 7"));
    QVERIFY(frames.frameAt(12).pixel(230, 150) == scanline);
    frames.showWholePolygons(true);
    QVERIFY(frames.frameAt(12).pixel(230, 150) != scanline);
    QVERIFY(frames.frameAt(9).pixel(230, 90) == scanline); // mid-polygon, still marked

    // Stepping back draws the earlier step whole again.
    QVERIFY(allOf(frames.frameAt(0), image, qRgb(128, 128, 128)));
}

void TestAnimation::theGifPlaysTheRunToItsImage()
{
    const auto trace = twoTriangles();
    AnimationOptions options;
    options.view = ViewportView::Image;
    Animation animation(trace, options);
    AnimationReport report;
    const std::vector<QImage> frames = decoded(gifOf(animation, report));
    QCOMPARE(frames.size(), size_t(7));
    QVERIFY(report.paletteExact);
    const QRect picture(0, 0, 240, 200);
    QVERIFY(allOf(frames.front(), picture, qRgb(128, 128, 128)));
    QCOMPARE(frames.back().copy(picture),
             sharpEnlarged(colourImage(*trace, trace->finalBuffers), 240)
                 .convertToFormat(QImage::Format_RGB32));
}

void TestAnimation::framesKeepTheirRate()
{
    AnimationOptions options;
    options.fps = 3;
    options.holdLast = 1.5;
    options.by = Granularity::Polygon;
    Animation animation(twoTriangles(), options);
    QString error;
    QVERIFY(animation.check(error));
    // 100/3 hundredths each, each frame's end rounded: 33, 67, 100, 133, 167, 200, 233.
    std::vector<int> times;
    for (int k = 0; k < animation.frameCount(); ++k)
        times.push_back(animation.centiseconds(k));
    QCOMPARE(times, (std::vector<int>{33, 34, 33, 33, 34, 33, 33 + 150}));

    options.fps = 51;
    QVERIFY(!Animation(twoTriangles(), options).check(error));
    QVERIFY2(error.contains("1 to 50 frames a second"), qPrintable(error));
}

void TestAnimation::aTurntableFrameIsARunAtItsAngle()
{
    AnimationOptions options;
    options.turntable = Turntable{0, 30, 4}; // 0, 10, 20 and 30 degrees of yaw
    Animation animation(twoTriangles(), options);
    AnimationReport report;
    const std::vector<QImage> frames = decoded(gifOf(animation, report));
    QCOMPARE(frames.size(), size_t(4));
    for (int k = 0; k < 4; ++k) {
        const auto still = twoTriangles(10.0 * k);
        QCOMPARE(frames[k].copy(0, 0, 240, 200),
                 sharpEnlarged(colourImage(*still, still->finalBuffers), 240)
                     .convertToFormat(QImage::Format_RGB32));
    }
    QVERIFY(frames[0] != frames[3]);
}

void TestAnimation::tooManyFramesAreRefused()
{
    // One triangle 6000 rows tall: 6000 scanline steps, 7 polygon steps.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 1}, {0, 6000, 1}, {5, 6000, 1}}, {1, 1, 1});
    Settings settings;
    settings.width = 10;
    settings.height = 6000;
    settings.fit = false;
    const auto trace = run(scene, settings);
    AnimationOptions options;
    options.by = Granularity::Scanline;
    QString error;
    QVERIFY(!Animation(trace, options).check(error));
    QVERIFY2(error.contains("more than 5000 frames") && error.contains("--by polygon"),
             qPrintable(error));
    options.by = Granularity::Polygon;
    Animation coarser(trace, options);
    QVERIFY(coarser.check(error));
    QCOMPARE(coarser.frameCount(), 4 + 1 + 1);
    // Steps 1 to 5000, the most there may be.
    options.by = Granularity::Scanline;
    options.to = 4999;
    Animation shorter(trace, options);
    QVERIFY2(shorter.check(error), qPrintable(error));
    QCOMPARE(shorter.frameCount(), 5000);
}

void TestAnimation::stepsAreReadAsTheTimelineNamesThem()
{
    const auto trace = twoTriangles();
    int64_t index = -1;
    QString error;
    QVERIFY(parseAnimationStep(*trace, "1", index, error));
    QCOMPARE(index, int64_t(0));
    QVERIFY(parseAnimationStep(*trace, "cull", index, error));
    QCOMPARE(index, int64_t(3));
    QVERIFY(parseAnimationStep(*trace, "shade:1", index, error));
    QCOMPARE(index, int64_t(4 + 9));
    QVERIFY(parseAnimationStep(*trace, "z-buffer:0:4", index, error));
    QCOMPARE(index, int64_t(4 + 2 + 3));
    QVERIFY(parseAnimationStep(*trace, "z-buffer:0", index, error)); // p0 drawn
    QCOMPARE(index, int64_t(4 + 2 + 6));
    QVERIFY(parseAnimationStep(*trace, "image", index, error));
    QCOMPARE(index, int64_t(22));
    QVERIFY(!parseAnimationStep(*trace, "24", index, error));
    QVERIFY2(error.contains("1 to 23"), qPrintable(error));
    QVERIFY(!parseAnimationStep(*trace, "z-buffer:0:9", index, error));
    QVERIFY2(error.contains("scanlines 1 to 7"), qPrintable(error));
    QVERIFY(!parseAnimationStep(*trace, "shade", index, error));
    QVERIFY2(error.contains("per polygon"), qPrintable(error));
    QVERIFY(!parseAnimationStep(*trace, "shade:5", index, error));
    QVERIFY2(error.contains("polygons 0 to 1"), qPrintable(error));
    QVERIFY(!parseAnimationStep(*trace, "later", index, error));
    Turntable turntable;
    QVERIFY(parseTurntable("0:360:36", turntable, error));
    QCOMPARE(turntable.frames, 36);
    QVERIFY(!parseTurntable("0:360", turntable, error));
}

QTEST_MAIN(TestAnimation)
#include "tst_animation.moc"
