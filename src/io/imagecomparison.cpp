// SPDX-License-Identifier: MIT
#include "imagecomparison.h"

#include "colourimage.h"
#include "exportjson.h"
#include "mistakes.h"
#include "pixeldifference.h"
#include "runrules.h"
#include "transforms.h"

#include <QPainter>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace pipestep {

namespace {

// Each verdict's words and key in the enum's order, and the kind of compare mode it looks
// like: the colours compare mode gives the same kinds, so one legend reads for both.
struct ImageVerdictInfo {
    const char* name;
    const char* key;
    PixelDifference looksLike;
};
constexpr ImageVerdictInfo kImageVerdictTable[kImageVerdicts] = {
    {"the same", "same", PixelDifference::Same},
    {"one 8-bit level off (rounding, not a difference)", "rounding", PixelDifference::Same},
    {"a tie (two polygons nearest at exactly the same depth: either may be drawn, not a "
     "difference)",
     "ties", PixelDifference::Same},
    {"a hole (your background where the lecture's draws a polygon)", "holes",
     PixelDifference::OnlyInA},
    {"extra (drawn where the lecture's has background)", "extra", PixelDifference::OnlyInB},
    {"another polygon's colour", "other_polygon", PixelDifference::OtherPolygon},
    {"the right polygon in a wrong colour", "wrong_colour", PixelDifference::OtherColour},
};
static_assert(kImageVerdictTable[kImageVerdicts - 1].key != nullptr, "a row for every kind");

const ImageVerdictInfo& info(ImageVerdict verdict)
{
    return kImageVerdictTable[static_cast<int>(verdict)];
}

} // namespace

const char* imageVerdictName(ImageVerdict verdict)
{
    return info(verdict).name;
}

const char* imageVerdictKey(ImageVerdict verdict)
{
    return info(verdict).key;
}

QRgb imageVerdictColour(ImageVerdict verdict)
{
    return pixelDifferenceColour(info(verdict).looksLike);
}

ReferenceImage referenceOf(const Trace& trace)
{
    return {colourImage(trace, trace.finalBuffers), trace.finalBuffers.owner,
            trace.finalBuffers.tie, static_cast<int>(trace.polygons.size())};
}

ReferenceImage referenceOf(const Frame& frame, const Settings& settings, int polygonCount)
{
    const FrameBuffer& b = frame.buffers;
    QImage image(settings.width, settings.height, QImage::Format_RGB32);
    std::vector<QRgb> palette(frame.polygonColours.size() + 1);
    palette[0] = toRgb(glm::dvec3(backgroundGrey));
    for (size_t p = 0; p < frame.polygonColours.size(); ++p)
        palette[p + 1] = imageRgb(frame.polygonColours[p], frame.buffers.rule);
    for (int y = 0; y < settings.height; ++y) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
        const size_t row = static_cast<size_t>(y) * settings.width;
        for (int x = 0; x < settings.width; ++x)
            line[x] = pixelRgb(b, row + x, palette);
    }
    return {image, b.owner, b.tie, polygonCount};
}

namespace {

QRgb background()
{
    return toRgb(glm::dvec3(backgroundGrey));
}

// The commonest colour of their image where the reference has background: their background,
// the course's grey unless they chose another.
QRgb theirBackground(const ReferenceImage& reference, const QImage& theirs)
{
    std::unordered_map<QRgb, int64_t> seen;
    const int width = theirs.width();
    for (int y = 0; y < theirs.height(); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(theirs.constScanLine(y));
        for (int x = 0; x < width; ++x)
            if (reference.owner[static_cast<size_t>(y) * width + x] < 0)
                ++seen[line[x] | 0xff000000u];
    }
    QRgb most = background();
    int64_t count = 0;
    for (const auto& [colour, n] : seen)
        if (n > count || (n == count && colour < most)) {
            most = colour;
            count = n;
        }
    // A background within a level of the grey is the grey.
    return nearColour(most, background()) ? background() : most;
}

// The median of each channel of some colours (the lower middle of an even count).
QRgb medianColour(std::vector<int>& scratch, const std::vector<QRgb>& colours)
{
    if (colours.empty())
        return 0;
    int channel[3];
    for (int c = 0; c < 3; ++c) {
        scratch.resize(colours.size());
        for (size_t i = 0; i < colours.size(); ++i)
            scratch[i] = (colours[i] >> (16 - 8 * c)) & 0xff;
        const auto middle = scratch.begin() + static_cast<std::ptrdiff_t>((scratch.size() - 1) / 2);
        std::nth_element(scratch.begin(), middle, scratch.end());
        channel[c] = *middle;
    }
    return qRgb(channel[0], channel[1], channel[2]);
}

} // namespace

namespace {

// Each polygon's pixels, by a counting sort on their owners: polygon p's are order[start[p]]
// to order[start[p + 1] - 1].
struct PixelsByPolygon {
    std::vector<size_t> start;
    std::vector<uint32_t> order;

    PixelsByPolygon(const ReferenceImage& reference, size_t pixels)
        : start(static_cast<size_t>(reference.polygonCount) + 1, 0)
    {
        const int n = reference.polygonCount;
        for (const int32_t owner : reference.owner)
            if (owner >= 0)
                ++start[owner + 1];
        for (int p = 0; p < n; ++p)
            start[p + 1] += start[p];
        order.resize(start[n]);
        std::vector<size_t> next(start.begin(), start.end() - 1);
        for (size_t i = 0; i < pixels; ++i)
            if (reference.owner[i] >= 0)
                order[next[reference.owner[i]]++] = static_cast<uint32_t>(i);
    }
};

// An image's pixel i, in reading order, opaque.
QRgb pixelAt(const QImage& image, size_t i)
{
    const auto width = static_cast<size_t>(image.width());
    return reinterpret_cast<const QRgb*>(
               image.constScanLine(static_cast<int>(i / width)))[i % width] |
           0xff000000u;
}

// Another polygon's colour: theirs, or within a level of it, is one the reference gave
// another polygon.
bool otherPolygon(const std::unordered_map<QRgb, int>& polygonOfColour, QRgb colour, int owner)
{
    for (int dr = -1; dr <= 1; ++dr)
        for (int dg = -1; dg <= 1; ++dg)
            for (int db = -1; db <= 1; ++db) {
                const int r = qRed(colour) + dr, g = qGreen(colour) + dg, b = qBlue(colour) + db;
                if (r < 0 || g < 0 || b < 0 || r > 255 || g > 255 || b > 255)
                    continue;
                const auto found = polygonOfColour.find(qRgb(r, g, b));
                if (found != polygonOfColour.end() && found->second != owner)
                    return true;
            }
    return false;
}

} // namespace

ImageComparison compareImages(const ReferenceImage& reference, const QImage& theirsIn)
{
    const QImage theirs = theirsIn.convertToFormat(QImage::Format_RGB32);
    ImageComparison c;
    c.width = reference.image.width();
    c.height = reference.image.height();
    c.theirBackground = theirBackground(reference, theirs);
    const size_t pixels = static_cast<size_t>(c.width) * c.height;
    c.verdicts.assign(pixels, ImageVerdict::Same);
    const PixelsByPolygon byPolygon(reference, pixels);
    const std::vector<size_t>& start = byPolygon.start;
    const std::vector<uint32_t>& order = byPolygon.order;

    // Every polygon's colour in the reference, to tell another polygon's colour from a wrong one.
    std::vector<int> scratch;
    std::vector<QRgb> colours;
    std::unordered_map<QRgb, int> polygonOfColour;
    for (int p = 0; p < reference.polygonCount; ++p) {
        if (start[p + 1] == start[p])
            continue;
        ImageComparison::PolygonRow row;
        row.polygon = p;
        row.shouldOwn = static_cast<int64_t>(start[p + 1] - start[p]);
        colours.clear();
        for (size_t k = start[p]; k < start[p + 1]; ++k)
            colours.push_back(pixelAt(reference.image, order[k]));
        row.reference = medianColour(scratch, colours);
        polygonOfColour.try_emplace(row.reference, p);
        colours.clear();
        for (size_t k = start[p]; k < start[p + 1]; ++k)
            colours.push_back(pixelAt(theirs, order[k]));
        row.drawn = medianColour(scratch, colours);
        c.polygons.push_back(row);
    }

    for (size_t i = 0; i < pixels; ++i) {
        const int32_t owner = reference.owner[i];
        const QRgb t = pixelAt(theirs, i);
        ImageVerdict v = ImageVerdict::Same;
        if (owner < 0) {
            v = t == c.theirBackground             ? ImageVerdict::Same
                : nearColour(t, c.theirBackground) ? ImageVerdict::Rounding
                                                   : ImageVerdict::Extra;
        } else {
            const QRgb r = pixelAt(reference.image, i);
            if (t == r)
                v = ImageVerdict::Same;
            else if (nearColour(t, r))
                v = ImageVerdict::Rounding;
            else if (nearColour(t, c.theirBackground))
                v = ImageVerdict::Hole;
            else if (otherPolygon(polygonOfColour, t, owner))
                v = !reference.tie.empty() && reference.tie[i] ? ImageVerdict::Tie
                                                               : ImageVerdict::OtherPolygon;
            else
                v = ImageVerdict::WrongColour;
        }
        c.verdicts[i] = v;
        ++c.counts[static_cast<int>(v)];
    }
    for (ImageComparison::PolygonRow& row : c.polygons)
        for (size_t k = start[row.polygon]; k < start[row.polygon + 1]; ++k) {
            const ImageVerdict v = c.verdicts[order[k]];
            if (v <= ImageVerdict::Tie)
                ++row.right;
            else if (v == ImageVerdict::Hole)
                ++row.missing;
            else
                ++row.wrong;
        }
    return c;
}

bool drawsNothing(const QImage& image)
{
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    if (rgb.isNull())
        return true;
    const QRgb first = rgb.pixel(0, 0) & 0xffffff;
    for (int y = 0; y < rgb.height(); ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
        for (int x = 0; x < rgb.width(); ++x)
            if ((line[x] & 0xffffff) != first)
                return false;
    }
    return true;
}

std::optional<FitEstimate> estimateFit(const ReferenceImage& reference, const QImage& theirsIn,
                                       const ImageComparison& comparison)
{
    if (drawsNothing(theirsIn))
        return std::nullopt; // nothing to take a fit from
    const QImage theirs = theirsIn.convertToFormat(QImage::Format_RGB32);
    QRect mine, lecture;
    const int width = comparison.width;
    for (int y = 0; y < comparison.height; ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(theirs.constScanLine(y));
        for (int x = 0; x < width; ++x) {
            if (!nearColour(line[x], comparison.theirBackground))
                mine |= QRect(x, y, 1, 1);
            if (reference.owner[static_cast<size_t>(y) * width + x] >= 0)
                lecture |= QRect(x, y, 1, 1);
        }
    }
    if (mine.isEmpty() || lecture.isEmpty())
        return std::nullopt;
    // Within two pixels on every side, the boxes agree: the fit is the same.
    if (std::abs(mine.left() - lecture.left()) <= 2 && std::abs(mine.top() - lecture.top()) <= 2 &&
        std::abs(mine.right() - lecture.right()) <= 2 &&
        std::abs(mine.bottom() - lecture.bottom()) <= 2)
        return std::nullopt;
    FitEstimate fit;
    fit.theirs = mine;
    fit.reference = lecture;
    // Their x = k x + d over the boxes' edges (pixel edges: left and right + 1).
    fit.scale = static_cast<double>(mine.width() + mine.height()) /
                static_cast<double>(lecture.width() + lecture.height());
    fit.dx = mine.left() - fit.scale * lecture.left();
    fit.dy = mine.top() - fit.scale * lecture.top();
    return fit;
}

Settings settingsWithFit(const Trace& reference, const FitEstimate& fit)
{
    // F' = k F + d, a scale k s and a shift k t + d. With the fit off, M = V Ops', and
    // V X = F' V needs X = V^-1 F' V: the scale (a uniform one turns with V unchanged), then the
    // shift turned back by V^-1 = V^T.
    Settings s = reference.settings;
    const double scale = fit.scale * reference.fit[0][0];
    const glm::dvec3 shift(fit.scale * reference.fit[3][0] + fit.dx,
                           fit.scale * reference.fit[3][1] + fit.dy, 0.0);
    const glm::dmat3 back = glm::transpose(glm::dmat3(reference.view));
    s.fit = false;
    s.operations.push_back(Operation::scale(glm::dvec3(scale)));
    s.operations.push_back(Operation::translate(back * shift));
    return s;
}

namespace {

// The three pictures' scale: a small window enlarged by a whole factor to about 400 pixels.
int pictureFactor(int width, int height)
{
    return std::max(1, 400 / std::max(width, height));
}

} // namespace

QImage differencePicture(const ReferenceImage& reference, const ImageComparison& c)
{
    QImage image(c.width, c.height, QImage::Format_RGB32);
    for (int y = 0; y < c.height; ++y) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
        const auto* lecture = reinterpret_cast<const QRgb*>(reference.image.constScanLine(y));
        for (int x = 0; x < c.width; ++x) {
            const ImageVerdict v = c.verdicts[static_cast<size_t>(y) * c.width + x];
            if (v > ImageVerdict::Tie) {
                line[x] = imageVerdictColour(v);
            } else {
                const int grey = qGray(lecture[x]) / 3 + 40; // the same, dimmed
                line[x] = qRgb(grey, grey, grey);
            }
        }
    }
    return image;
}

QImage comparisonPicture(const ReferenceImage& reference, const QImage& theirs,
                         const ImageComparison& c, const QString& assumed)
{
    const int f = pictureFactor(c.width, c.height);
    const int w = c.width * f, h = c.height * f, gap = 16, caption = 28;
    const int line = 22, legendHeight = line * kImageVerdicts + 12;
    QImage image(3 * w + 4 * gap, caption + h + legendHeight + gap, QImage::Format_RGB32);
    image.fill(qRgb(255, 255, 255));
    QPainter painter(&image);
    QFont font = painter.font();
    font.setPixelSize(15);
    painter.setFont(font);
    painter.setPen(Qt::black);
    const QImage pictures[3] = {reference.image, theirs.convertToFormat(QImage::Format_RGB32),
                                differencePicture(reference, c)};
    const QString captions[3] = {QStringLiteral("The lecture's pipeline"),
                                 QStringLiteral("Your image"), QStringLiteral("The difference")};
    for (int k = 0; k < 3; ++k) {
        const int left = gap + k * (w + gap);
        painter.drawText(QRect(left, 0, w, caption), Qt::AlignLeft | Qt::AlignVCenter, captions[k]);
        painter.drawImage(QRect(left, caption, w, h), pictures[k]);
    }
    for (int k = 1; k < kImageVerdicts; ++k) {
        const auto v = static_cast<ImageVerdict>(k);
        const int top = caption + h + 6 + (k - 1) * line;
        const QRect box(gap, top + 3, 14, 14);
        if (v == ImageVerdict::Rounding || v == ImageVerdict::Tie)
            painter.fillRect(box, QColor(80, 80, 80));
        else
            painter.fillRect(box, QColor(imageVerdictColour(v)));
        painter.drawRect(box);
        painter.drawText(QRect(gap + 22, top, image.width() - gap - 28, line), Qt::AlignVCenter,
                         QStringLiteral("%1: %2 pixels%3")
                             .arg(QString::fromLatin1(imageVerdictName(v)))
                             .arg(c.counts[k])
                             .arg(v == ImageVerdict::Rounding || v == ImageVerdict::Tie
                                      ? QStringLiteral(", shown as the same")
                                      : QString()));
    }
    // What the lecture's run was made under, so that the picture says what it compares.
    painter.drawText(
        QRect(gap, caption + h + 6 + (kImageVerdicts - 1) * line, image.width() - 2 * gap, line),
        Qt::AlignVCenter, assumed);
    return image;
}

} // namespace pipestep
