// SPDX-License-Identifier: MIT
#pragma once

#include "framebuffer.h"
#include "noinitallocator.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pipestep {

// The depth stage 4c gives a pixel centre of a row: z linear from the row's left end, rounded
// to the z-buffer's float. One function, so a row kept in the log gives back exactly the
// depths the pipeline wrote.
inline float depthAlong(double xL, double zL, double dzdx, double centre)
{
    return static_cast<float>(zL + (centre - xL) * dzdx);
}

// One z-buffer write attempt, as the log gives it back.
struct DepthWrite {
    uint32_t pixel = 0;  // y * width + x
    bool passed = false; // z < depth[x, y] at the time
    float depth = 0.0f;
};

// Stage 4c's write log: every write attempt in the order the pipeline made them, polygon by
// polygon, row by row. A write is known by its position, 0 .. size() - 1.
//
// A polygon whose rows are short keeps an 8-byte record a write. One whose rows average
// kRowsWorthKeeping pixels or more keeps a 40-byte record a row instead: where it starts, how
// many pixels, the row's depth formula (depthAlong gives each depth back) and, only where some
// of its writes passed and some did not, a bit a write (a word a row for rows of up to 64).
// Either way a write costs at most 8 bytes, and a row of a window-covering polygon 40 bytes for
// all its pixels, so a scene that covers the window many times over stays small. Smooth
// shading adds each write's colour.
class WriteLog {
public:
    static constexpr uint64_t kRowsWorthKeeping = 6; // (40 + 8) / 6 = 8 bytes a write
    static bool keepsRows(uint64_t writes, uint64_t rows)
    {
        return writes >= kRowsWorthKeeping * rows;
    }
    // The most bytes a polygon's writes take: its row records need one word of pass bits per
    // 64 pixels of a row at most (`bitWords`).
    static uint64_t mostBytes(uint64_t writes, uint64_t rows, uint64_t bitWords, bool smooth);

    // Building, polygon by polygon in file order, each polygon's rows in scanline order.
    // `height` and `rowsFromBottom` say where scanline y's pixels are (FrameBuffer::rowStart).
    void clear(size_t polygonCount, int width, bool smooth, int height = 0,
               bool rowsFromBottom = false);
    void beginPolygon(bool keepRows) { m_keepingRows = keepRows; }
    bool keepingRows() const { return m_keepingRows; }
    struct PixelRecord {
        uint32_t pixel : 31;
        uint32_t passed : 1;
        float depth;
    };
    // Room for `count` writes of one row kept write by write; the pipeline fills it.
    PixelRecord* addPixels(int count)
    {
        if (m_pixelCount + count > m_pixels.size())
            m_pixels.resize(grownCapacity(m_pixels, m_pixelCount + count));
        PixelRecord* start = m_pixels.data() + m_pixelCount;
        m_pixelCount += count;
        return start;
    }
    // A row kept whole, once drawn: `passed` of its `count` writes passed, and where only
    // some did, passedAt(pixel) tells which.
    template <class PassedAt>
    void addRow(uint32_t firstPixel, int count, double xL, double zL, double dzdx, uint32_t passed,
                PassedAt passedAt);
    glm::vec3* addColours(int count) // smooth shading: each write's colour, in order
    {
        if (m_colourCount + count > m_colours.size())
            m_colours.resize(grownCapacity(m_colours, m_colourCount + count));
        glm::vec3* start = m_colours.data() + m_colourCount;
        m_colourCount += count;
        return start;
    }
    void endPolygon(int polygon);

    // Reading.
    size_t size() const { return m_size; } // so far, while the log is being made
    size_t polygonBegin(int polygon) const { return m_writeOffsets[polygon]; }
    size_t polygonEnd(int polygon) const { return m_writeOffsets[polygon + 1]; }
    int polygonOf(size_t position) const; // the polygon that made write `position`
    DepthWrite at(size_t position) const;
    bool hasColours() const { return m_smooth; }
    glm::vec3 colourAt(size_t position) const { return m_colours[position]; }
    // Where the polygon's writes on rows up to and including `y` end.
    size_t endOfRow(int polygon, int y) const;
    // How many of the polygon's writes before `position` passed.
    uint32_t passedBefore(int polygon, size_t position) const;
    // Puts writes from .. to - 1 that passed into the buffers, as the pipeline did; with
    // `owned` (a count per polygon of the pixels it owns in the buffers), keeps it up to date.
    void replay(FrameBuffer& buffers, size_t from, size_t to, uint32_t* owned = nullptr) const;
    // Calls f(position, polygon, write) for each attempt at `pixel` before `end`, in order.
    template <class F>
    void forEachAttempt(uint32_t pixel, size_t end, F f) const;
    uint64_t bytes() const; // the memory the log holds

private:
    template <bool Count>
    void replayWrites(FrameBuffer& buffers, size_t from, size_t to, uint32_t* owned) const;
    static void take(uint32_t* owned, int32_t before, int32_t polygon)
    {
        if (before >= 0)
            --owned[before];
        ++owned[polygon];
    }

    enum class Passed : uint8_t { None, All, Some };
    struct RowRecord {
        uint32_t firstPixel; // y * width + x of its first write
        uint32_t firstWrite; // within its polygon
        uint32_t firstBits;  // its first word of pass bits, when Some
        uint16_t count;
        Passed passed;
        double xL, zL, dzdx; // depthAlong's terms
    };

    bool rowPassed(const RowRecord& row, uint32_t k) const
    {
        return row.passed == Passed::All ||
               (row.passed == Passed::Some && (m_bits[row.firstBits + (k >> 6)] >> (k & 63)) & 1);
    }
    float rowDepth(const RowRecord& row, uint32_t k) const
    {
        const uint32_t x = row.firstPixel % static_cast<uint32_t>(m_width);
        return depthAlong(row.xL, row.zL, row.dzdx, x + 0.5 + k);
    }
    // Grown by a fifth at a time, reserved exactly (resize or push_back alone would double):
    // a long log is not copied at every row, and holds at most a fifth more than it needs (8
    // bytes a write become at most 9.6). Returns the new capacity.
    template <class V>
    static size_t grownCapacity(V& v, size_t atLeast)
    {
        if (atLeast > v.capacity())
            v.reserve(std::max(v.capacity() + v.capacity() / 5 + 16, atLeast));
        return v.capacity();
    }
    // The polygon's row holding its write `position`.
    const RowRecord* rowOf(int polygon, size_t position) const;
    bool keepsRowsOf(int polygon) const
    {
        return m_rowOffsets[polygon + 1] > m_rowOffsets[polygon];
    }

    // The scanline a pixel index is on (a y-up run's rows go from the bottom).
    int scanlineOf(uint32_t pixel) const
    {
        const int row = static_cast<int>(pixel / static_cast<uint32_t>(m_width));
        return m_rowsFromBottom ? m_height - 1 - row : row;
    }

    int m_width = 0;
    int m_height = 0;
    bool m_rowsFromBottom = false;
    size_t m_size = 0;
    bool m_smooth = false;
    bool m_keepingRows = false;
    std::vector<size_t> m_writeOffsets; // polygon p's writes: [p] .. [p + 1] - 1
    std::vector<size_t> m_pixelOffsets; // and its write records, when kept write by write
    std::vector<size_t> m_rowOffsets;   // or its row records
    // Records and colours are kept in vectors that only grow, filled up to the counts: a run
    // writes over the last one's memory.
    size_t m_pixelCount = 0;
    size_t m_colourCount = 0;
    std::vector<PixelRecord, NoInitAllocator<PixelRecord>> m_pixels;
    std::vector<RowRecord, NoInitAllocator<RowRecord>> m_rows;
    std::vector<uint64_t, NoInitAllocator<uint64_t>> m_bits;
    std::vector<glm::vec3, NoInitAllocator<glm::vec3>> m_colours;
};

template <class PassedAt>
void WriteLog::addRow(uint32_t firstPixel, int count, double xL, double zL, double dzdx,
                      uint32_t passed, PassedAt passedAt)
{
    grownCapacity(m_rows, m_rows.size() + 1);
    RowRecord& row = m_rows.emplace_back();
    row.firstPixel = firstPixel;
    row.firstWrite = 0; // counted when the polygon ends
    row.firstBits = static_cast<uint32_t>(m_bits.size());
    row.count = static_cast<uint16_t>(count);
    row.xL = xL;
    row.zL = zL;
    row.dzdx = dzdx;
    // The usual case by far: a row wholly in front or wholly hidden needs no bits.
    if (passed == 0 || passed == static_cast<uint32_t>(count)) {
        row.passed = passed == 0 ? Passed::None : Passed::All;
        return;
    }
    row.passed = Passed::Some;
    grownCapacity(m_bits, m_bits.size() + (static_cast<size_t>(count) + 63) / 64);
    for (int k0 = 0; k0 < count; k0 += 64) {
        uint64_t word = 0;
        for (int k = k0; k < std::min(count, k0 + 64); ++k)
            word |= static_cast<uint64_t>(passedAt(firstPixel + k)) << (k - k0);
        m_bits.push_back(word);
    }
}

template <class F>
void WriteLog::forEachAttempt(uint32_t pixel, size_t end, F f) const
{
    const int y = static_cast<int>(pixel / static_cast<uint32_t>(m_width));
    const int polygons = static_cast<int>(m_writeOffsets.size()) - 1;
    for (int p = 0; p < polygons && m_writeOffsets[p] < end; ++p) {
        const size_t begin = m_writeOffsets[p];
        if (keepsRowsOf(p)) {
            // At most one row of the polygon holds the pixel: found by halving.
            const RowRecord* first = m_rows.data() + m_rowOffsets[p];
            const RowRecord* last = m_rows.data() + m_rowOffsets[p + 1];
            const uint32_t rowStart = static_cast<uint32_t>(y) * static_cast<uint32_t>(m_width);
            // The rows are in scanline order: up the buffer in a y-up run.
            const RowRecord* row =
                m_rowsFromBottom ? std::lower_bound(first, last, rowStart,
                                                    [this](const RowRecord& r, uint32_t start) {
                                                        return r.firstPixel >= start + m_width;
                                                    })
                                 : std::lower_bound(first, last, rowStart,
                                                    [](const RowRecord& r, uint32_t start) {
                                                        return r.firstPixel < start;
                                                    });
            if (row == last || pixel < row->firstPixel || pixel >= row->firstPixel + row->count)
                continue;
            const uint32_t k = pixel - row->firstPixel;
            const size_t position = begin + row->firstWrite + k;
            if (position < end)
                f(position, p, DepthWrite{pixel, rowPassed(*row, k), rowDepth(*row, k)});
            continue;
        }
        const size_t stop = std::min(end, m_writeOffsets[p + 1]);
        const PixelRecord* records = m_pixels.data() + m_pixelOffsets[p];
        for (size_t i = begin; i < stop; ++i) {
            const PixelRecord& r = records[i - begin];
            if (r.pixel == pixel)
                f(i, p, DepthWrite{r.pixel, r.passed != 0, r.depth});
        }
    }
}

} // namespace pipestep
