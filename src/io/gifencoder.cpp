// SPDX-License-Identifier: MIT
#include "gifencoder.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <gif_lib.h>

namespace pipestep {

namespace {
// The colour table giflib writes: `colours` padded to a power of two with room for the
// transparent index after them.
ColorMapObject* colourMap(const std::vector<QRgb>& colours)
{
    int size = 2;
    while (size < static_cast<int>(colours.size()) + 1)
        size *= 2;
    std::vector<GifColorType> entries(size, GifColorType{0, 0, 0});
    for (size_t i = 0; i < colours.size(); ++i)
        entries[i] = {static_cast<GifByteType>(qRed(colours[i])),
                      static_cast<GifByteType>(qGreen(colours[i])),
                      static_cast<GifByteType>(qBlue(colours[i]))};
    return GifMakeMapObject(size, entries.data());
}

// A frame's own table while it is made: at most 255 colours, looked up by open addressing.
class OwnTable {
public:
    void clear()
    {
        m_slots.fill(kEmpty);
        m_colours.clear();
    }
    // The colour's index; -1 once it would be the 256th.
    int indexOf(QRgb colour)
    {
        uint32_t slot = (colour * 2654435761u) >> 23; // 9 bits
        while (m_slots[slot] != kEmpty) {
            if (m_colours[m_slots[slot]] == colour)
                return m_slots[slot];
            slot = (slot + 1) & 511;
        }
        if (m_colours.size() == 255)
            return -1;
        m_slots[slot] = static_cast<uint16_t>(m_colours.size());
        m_colours.push_back(colour);
        return m_slots[slot];
    }
    const std::vector<QRgb>& colours() const { return m_colours; }

private:
    static constexpr uint16_t kEmpty = 0xffff;
    std::array<uint16_t, 512> m_slots{};
    std::vector<QRgb> m_colours;
};
} // namespace

GifEncoder::GifEncoder(QSize size, std::vector<QRgb> palette, const WriteSink& sink)
    : m_size(size), m_palette(std::move(palette)), m_sink(sink)
{
    for (QRgb& c : m_palette)
        c &= 0xffffff;
    if (m_palette.empty())
        m_palette.push_back(0);
    m_palette.resize(std::min<size_t>(m_palette.size(), kUnknown));
}

GifEncoder::~GifEncoder()
{
    if (m_gif) {
        // Abandoned: giflib's memory goes, and nothing more goes to the sink.
        m_sink = [](const char*, size_t) { return true; };
        int code = 0;
        EGifCloseFile(m_gif, &code);
    }
}

int GifEncoder::write(GifFileType* gif, const unsigned char* data, int size)
{
    auto* self = static_cast<GifEncoder*>(gif->UserData);
    if (!self->m_sink(reinterpret_cast<const char*>(data), static_cast<size_t>(size)))
        return 0;
    self->m_bytes += size;
    return size;
}

bool GifEncoder::failed(const char* what, int code, QString& error)
{
    if (error.isEmpty())
        error = QStringLiteral("cannot write the GIF's %1: %2").arg(what, GifErrorString(code));
    return false;
}

bool GifEncoder::begin(QString& error)
{
    int code = 0;
    m_gif = EGifOpen(this, &GifEncoder::write, &code);
    if (!m_gif)
        return failed("header", code, error);
    EGifSetGifVersion(m_gif, true);
    ColorMapObject* map = colourMap(m_palette);
    const int put = EGifPutScreenDesc(m_gif, m_size.width(), m_size.height(), 8, 0, map);
    GifFreeMapObject(map);
    if (put == GIF_ERROR)
        return failed("header", m_gif->Error, error);
    // Played over and over, as slides show an animation.
    static const char netscape[] = "NETSCAPE2.0";
    const unsigned char playAgain[] = {1, 0, 0};
    if (EGifPutExtensionLeader(m_gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(m_gif, 11, netscape) == GIF_ERROR ||
        EGifPutExtensionBlock(m_gif, 3, playAgain) == GIF_ERROR ||
        EGifPutExtensionTrailer(m_gif) == GIF_ERROR)
        return failed("header", m_gif->Error, error);
    m_lookup.assign(size_t(1) << 24, kUnknown);
    for (size_t i = 0; i < m_palette.size(); ++i)
        if (m_lookup[m_palette[i]] == kUnknown)
            m_lookup[m_palette[i]] = static_cast<uint8_t>(i);
    m_previous = QImage();
    return true;
}

uint8_t GifEncoder::nearest(QRgb colour)
{
    uint8_t& index = m_lookup[colour];
    if (index != kUnknown)
        return index;
    int best = 0;
    int bestDistance = 1 << 30;
    for (size_t i = 0; i < m_palette.size(); ++i) {
        // Green counts most, blue least, as the eye sees them.
        const int dr = qRed(colour) - qRed(m_palette[i]);
        const int dg = qGreen(colour) - qGreen(m_palette[i]);
        const int db = qBlue(colour) - qBlue(m_palette[i]);
        const int distance = 3 * dr * dr + 4 * dg * dg + 2 * db * db;
        if (distance < bestDistance) {
            bestDistance = distance;
            best = static_cast<int>(i);
        }
    }
    index = static_cast<uint8_t>(best);
    return index;
}

QRect GifEncoder::changed(const QImage& frame) const
{
    if (m_previous.isNull())
        return frame.rect();
    int top = -1, bottom = -1, left = frame.width(), right = -1;
    const size_t rowBytes = static_cast<size_t>(frame.width()) * 4;
    for (int y = 0; y < frame.height(); ++y) {
        const auto* now = reinterpret_cast<const QRgb*>(frame.constScanLine(y));
        const auto* before = reinterpret_cast<const QRgb*>(m_previous.constScanLine(y));
        if (std::memcmp(now, before, rowBytes) == 0)
            continue;
        if (top < 0)
            top = y;
        bottom = y;
        int x = 0;
        while (x < left && now[x] == before[x])
            ++x;
        left = std::min(left, x);
        x = frame.width() - 1;
        while (x > right && now[x] == before[x])
            --x;
        right = std::max(right, x);
    }
    if (top < 0)
        return {};
    return QRect(QPoint(left, top), QPoint(right, bottom));
}

bool GifEncoder::paletteIndices(const QImage& frame, QRect rect, bool first)
{
    const int width = rect.width();
    const uint8_t unchanged = static_cast<uint8_t>(m_palette.size());
    bool exact = true;
    for (int y = rect.top(); y <= rect.bottom(); ++y) {
        const auto* now = reinterpret_cast<const QRgb*>(frame.constScanLine(y)) + rect.left();
        const auto* before =
            first ? nullptr
                  : reinterpret_cast<const QRgb*>(m_previous.constScanLine(y)) + rect.left();
        uint8_t* out = m_line.data() + static_cast<size_t>(y - rect.top()) * width;
        for (int x = 0; x < width; ++x) {
            if (before && now[x] == before[x]) {
                out[x] = unchanged;
                continue;
            }
            const QRgb colour = now[x] & 0xffffff;
            out[x] = nearest(colour);
            exact = exact && m_palette[out[x]] == colour;
        }
    }
    return exact;
}

bool GifEncoder::ownTableIndices(const QImage& frame, QRect rect, uint8_t unchanged)
{
    const int width = rect.width();
    OwnTable table;
    table.clear();
    for (int y = rect.top(); y <= rect.bottom(); ++y) {
        const auto* now = reinterpret_cast<const QRgb*>(frame.constScanLine(y)) + rect.left();
        const uint8_t* indices = m_line.data() + static_cast<size_t>(y - rect.top()) * width;
        for (int x = 0; x < width; ++x)
            if (indices[x] != unchanged && table.indexOf(now[x] & 0xffffff) < 0)
                return false;
    }
    m_own = table.colours();
    const auto transparent = static_cast<uint8_t>(m_own.size());
    for (int y = rect.top(); y <= rect.bottom(); ++y) {
        const auto* now = reinterpret_cast<const QRgb*>(frame.constScanLine(y)) + rect.left();
        uint8_t* indices = m_line.data() + static_cast<size_t>(y - rect.top()) * width;
        for (int x = 0; x < width; ++x)
            indices[x] = indices[x] == unchanged
                             ? transparent
                             : static_cast<uint8_t>(table.indexOf(now[x] & 0xffffff));
    }
    return true;
}

bool GifEncoder::writeFrame(QRect rect, int centiseconds, int transparent, bool own, QString& error)
{
    const int width = rect.width();
    GraphicsControlBlock control;
    control.DisposalMode = DISPOSE_DO_NOT; // the next frame draws over this one
    control.UserInputFlag = false;
    control.DelayTime = std::max(0, centiseconds);
    control.TransparentColor = transparent;
    GifByteType extension[4];
    const size_t length = EGifGCBToExtension(&control, extension);
    if (EGifPutExtension(m_gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension) ==
        GIF_ERROR)
        return failed("frame", m_gif->Error, error);
    ColorMapObject* map = own ? colourMap(m_own) : nullptr;
    // giflib drops the table of the frame before without freeing it when this one has none.
    if (!map && m_gif->Image.ColorMap) {
        GifFreeMapObject(m_gif->Image.ColorMap);
        m_gif->Image.ColorMap = nullptr;
    }
    const int put =
        EGifPutImageDesc(m_gif, rect.left(), rect.top(), width, rect.height(), false, map);
    if (map)
        GifFreeMapObject(map);
    if (put == GIF_ERROR)
        return failed("frame", m_gif->Error, error);
    for (int y = 0; y < rect.height(); ++y)
        if (EGifPutLine(m_gif, m_line.data() + static_cast<size_t>(y) * width, width) == GIF_ERROR)
            return failed("frame", m_gif->Error, error);

    return true;
}

bool GifEncoder::add(const QImage& given, int centiseconds, QString& error)
{
    const QImage frame = given.format() == QImage::Format_RGB32
                             ? given
                             : given.convertToFormat(QImage::Format_RGB32);
    if (frame.size() != m_size) {
        error = QStringLiteral("a frame of %1x%2 in an animation of %3x%4")
                    .arg(frame.width())
                    .arg(frame.height())
                    .arg(m_size.width())
                    .arg(m_size.height());
        return false;
    }
    const bool first = m_previous.isNull();
    QRect rect = changed(frame);
    if (rect.isEmpty())
        rect = QRect(0, 0, 1, 1); // the same picture again: one transparent pixel
    const int width = rect.width();
    const size_t area = static_cast<size_t>(width) * rect.height();
    m_line.resize(area);

    // The palette's indices; whether it holds every changed colour exactly. Not exact: a
    // table of its own if its changed pixels have few enough colours.
    const uint8_t unchanged = static_cast<uint8_t>(m_palette.size());
    const bool exact = paletteIndices(frame, rect, first);
    const bool own = !exact && ownTableIndices(frame, rect, unchanged);
    const uint8_t transparent = own ? static_cast<uint8_t>(m_own.size()) : unchanged;
    if (!writeFrame(rect, centiseconds, first ? NO_TRANSPARENT_COLOR : transparent, own, error))
        return false;
    if (first)
        m_previous = frame.copy();
    else
        for (int y = rect.top(); y <= rect.bottom(); ++y)
            std::memcpy(reinterpret_cast<QRgb*>(m_previous.scanLine(y)) + rect.left(),
                        reinterpret_cast<const QRgb*>(frame.constScanLine(y)) + rect.left(),
                        static_cast<size_t>(width) * 4);
    ++m_frames;
    m_framesExact += exact || own;
    m_framesOwnTable += own;
    m_lastRectangle = rect;
    return true;
}

bool GifEncoder::finish(QString& error)
{
    int code = 0;
    GifFileType* gif = m_gif;
    m_gif = nullptr;
    if (EGifCloseFile(gif, &code) == GIF_ERROR)
        return failed("end", code, error);
    return true;
}

} // namespace pipestep
