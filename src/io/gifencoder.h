// SPDX-License-Identifier: MIT
#pragma once

#include "folderupdate.h"

#include <QImage>
#include <QRect>
#include <QString>

#include <cstdint>
#include <vector>

struct GifFileType;

namespace pipestep {

// Writes an animated GIF frame by frame, never holding more than the last frame. Every frame
// is given whole (RGB32, the animation's size); what is stored is the rectangle around the
// pixels that changed since the frame before, the unchanged ones in it transparent, so that a
// frame in which one polygon was drawn costs that polygon's rectangle.
//
// Colours: the animation's palette (GifPalette) serves every frame it holds exactly. A frame
// with a colour the palette only approximates gets a table of its own when its changed pixels
// have at most 255 colours, so it is still exact; else its colours are the palette's nearest
// (no dithering: a pixel that does not change stays the same from frame to frame).
class GifEncoder {
public:
    GifEncoder(QSize size, std::vector<QRgb> palette, const WriteSink& sink);
    ~GifEncoder();
    GifEncoder(const GifEncoder&) = delete;
    GifEncoder& operator=(const GifEncoder&) = delete;

    // The header, the palette and "play forever".
    bool begin(QString& error);
    // One frame, shown for `centiseconds` (GIF's unit) before the next.
    bool add(const QImage& frame, int centiseconds, QString& error);
    bool finish(QString& error);

    int64_t bytes() const { return m_bytes; }
    int framesStored() const { return m_frames; }
    // Frames stored exact (the palette's or their own table), and with their own table.
    int framesExact() const { return m_framesExact; }
    int framesWithOwnTable() const { return m_framesOwnTable; }
    QRect lastRectangle() const { return m_lastRectangle; }

private:
    static int write(GifFileType* gif, const unsigned char* data, int size);
    bool failed(const char* what, int code, QString& error);
    uint8_t nearest(QRgb colour);
    QRect changed(const QImage& frame) const;
    // m_line's indices of the frame's changed rectangle in the palette (unchanged pixels the
    // index after it); true when the palette holds every changed colour exactly.
    bool paletteIndices(const QImage& frame, QRect rect, bool first);
    // m_line's indices in a table of the frame's own (m_own), if its changed pixels have few
    // enough colours; the transparent index after it. False, m_line as it was, when not.
    bool ownTableIndices(const QImage& frame, QRect rect, uint8_t unchanged);
    // The frame's control block, image descriptor and m_line's rows.
    bool writeFrame(QRect rect, int centiseconds, int transparent, bool own, QString& error);

    QSize m_size;
    std::vector<QRgb> m_palette;
    WriteSink m_sink;
    GifFileType* m_gif = nullptr;
    int64_t m_bytes = 0;
    int m_frames = 0, m_framesExact = 0, m_framesOwnTable = 0;
    QRect m_lastRectangle;
    QImage m_previous;
    // The palette's index of every 24-bit colour met so far: kUnknown until looked up.
    static constexpr uint8_t kUnknown = 255;
    std::vector<uint8_t> m_lookup;
    std::vector<uint8_t> m_line; // one row of indices
    std::vector<QRgb> m_own;     // a frame's own table
};

} // namespace pipestep
