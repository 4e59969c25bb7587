// SPDX-License-Identifier: MIT
#pragma once

#include "mistakes.h"
#include "pipeline.h"

#include <QImage>
#include <QString>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace pipestep {

// How a pixel of a student's image stands against the lecture's: the same (within one 8-bit
// level a channel, "rounding" when off by that level), a tie (another polygon's colour where
// two polygons are nearest at exactly the same depth, so that either may be drawn), a hole
// (their background where the reference drew a polygon), extra (drawn where the reference has
// background), another polygon's colour, or the right polygon in a wrong colour. Neither
// rounding nor a tie is a difference.
enum class ImageVerdict : uint8_t { Same, Rounding, Tie, Hole, Extra, OtherPolygon, WrongColour };
constexpr int kImageVerdicts = 7;
const char* imageVerdictName(ImageVerdict verdict); // "a hole (their background ...)"
const char* imageVerdictKey(ImageVerdict verdict);  // "holes", "extra", ...
QRgb imageVerdictColour(ImageVerdict verdict);      // compare mode's colours, for one legend

// Whether two colours are one 8-bit level apart at most in every channel.
inline bool nearColour(QRgb a, QRgb b)
{
    auto close = [](int x, int y) { return x - y <= 1 && y - x <= 1; };
    return close(qRed(a), qRed(b)) && close(qGreen(a), qGreen(b)) && close(qBlue(a), qBlue(b));
}

// The reference: a run's image and who owns each pixel (-1 for the background).
struct ReferenceImage {
    QImage image; // RGB32, one pixel a pixel
    std::vector<int32_t> owner;
    std::vector<uint8_t> tie; // 1 where the nearest depth was met again exactly (may be empty)
    int polygonCount = 0;
};
// The reference a run makes: traced (its final buffers), or an untraced render's frame.
ReferenceImage referenceOf(const Trace& trace);
ReferenceImage referenceOf(const Frame& frame, const Settings& settings, int polygonCount);

struct ImageComparison {
    int width = 0, height = 0;
    QRgb theirBackground = 0;           // their commonest colour where the reference has background
    std::vector<ImageVerdict> verdicts; // a pixel a pixel, row by row
    std::array<int64_t, kImageVerdicts> counts{};
    // Per polygon that owns pixels in the reference: what became of them in their image.
    struct PolygonRow {
        int polygon = 0;
        int64_t shouldOwn = 0, right = 0, wrong = 0, missing = 0;
        QRgb reference = 0; // its colour in the reference (the median where it varies)
        QRgb drawn = 0;     // the median colour they drew on its pixels
    };
    std::vector<PolygonRow> polygons;

    int64_t total() const { return static_cast<int64_t>(width) * height; }
    // Pixels that differ beyond rounding and ties.
    int64_t differing() const { return counts[3] + counts[4] + counts[5] + counts[6]; }
    bool differs(size_t pixel) const { return verdicts[pixel] > ImageVerdict::Tie; }
};

// Their image against the reference, of the same size (the caller refuses another).
ImageComparison compareImages(const ReferenceImage& reference, const QImage& theirs);

// Whether an image is one colour all over (a renderer that drew nothing, its background): then
// no fit, no convention and no mistake is taken from it.
bool drawsNothing(const QImage& image);

// When their drawing covers another box than the reference's (another fit rule): the scale k
// and translation d with their x = k x + d, estimated from the boxes of the drawn pixels.
struct FitEstimate {
    double scale = 1.0;
    double dx = 0.0, dy = 0.0;
    QRect theirs, reference; // the drawn pixels' boxes
};
std::optional<FitEstimate> estimateFit(const ReferenceImage& reference, const QImage& theirs,
                                       const ImageComparison& comparison);
// The settings that draw the reference moved by the estimate: the fit F replaced by k F + d
// (the fit turned off, the operations ending with the scale and shift it makes).
Settings settingsWithFit(const Trace& reference, const FitEstimate& fit);

// The difference a pixel a pixel: each differing kind in its colour, the rest the reference
// dimmed.
QImage differencePicture(const ReferenceImage& reference, const ImageComparison& comparison);

// The files diff writes: the reference, their image and the difference, with a legend and
// `assumed`, a line saying what the reference was made under.
QImage comparisonPicture(const ReferenceImage& reference, const QImage& theirs,
                         const ImageComparison& comparison, const QString& assumed);
} // namespace pipestep
