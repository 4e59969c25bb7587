// SPDX-License-Identifier: MIT
#include "writelog.h"

#include <algorithm>

namespace pipestep {

uint64_t WriteLog::mostBytes(uint64_t writes, uint64_t rows, uint64_t bitWords, bool smooth)
{
    const uint64_t colours = smooth ? writes * sizeof(glm::vec3) : 0;
    if (keepsRows(writes, rows))
        return rows * sizeof(RowRecord) + bitWords * sizeof(uint64_t) + colours;
    return writes * sizeof(PixelRecord) + colours;
}

void WriteLog::clear(size_t polygonCount, int width, bool smooth, int height, bool rowsFromBottom)
{
    m_width = width;
    m_height = height;
    m_rowsFromBottom = rowsFromBottom;
    m_size = 0;
    m_smooth = smooth;
    m_keepingRows = false;
    // Every polygon's offsets are written as it ends, so these need the right size only.
    m_writeOffsets.resize(polygonCount + 1);
    m_pixelOffsets.resize(polygonCount + 1);
    m_rowOffsets.resize(polygonCount + 1);
    m_writeOffsets[0] = m_pixelOffsets[0] = m_rowOffsets[0] = 0;
    m_pixelCount = m_colourCount = 0;
    m_rows.clear();
    m_bits.clear();
}

void WriteLog::endPolygon(int polygon)
{
    // The rows' first writes, counted now the polygon's rows are all known.
    uint32_t writes = 0;
    for (size_t r = m_rowOffsets[polygon]; r < m_rows.size(); ++r) {
        m_rows[r].firstWrite = writes;
        writes += m_rows[r].count;
    }
    const size_t pixels = m_pixelCount - m_pixelOffsets[polygon];
    m_writeOffsets[polygon + 1] = m_writeOffsets[polygon] + pixels + writes;
    m_size = m_writeOffsets[polygon + 1];
    m_pixelOffsets[polygon + 1] = m_pixelCount;
    m_rowOffsets[polygon + 1] = m_rows.size();
    m_keepingRows = false;
}

int WriteLog::polygonOf(size_t position) const
{
    const auto after = std::upper_bound(m_writeOffsets.begin(), m_writeOffsets.end(), position);
    return static_cast<int>(after - m_writeOffsets.begin()) - 1;
}

const WriteLog::RowRecord* WriteLog::rowOf(int polygon, size_t position) const
{
    const uint32_t local = static_cast<uint32_t>(position - m_writeOffsets[polygon]);
    const RowRecord* first = m_rows.data() + m_rowOffsets[polygon];
    const RowRecord* last = first + (m_rowOffsets[polygon + 1] - m_rowOffsets[polygon]);
    const RowRecord* after = std::upper_bound(
        first, last, local, [](uint32_t w, const RowRecord& r) { return w < r.firstWrite; });
    return after - 1;
}

DepthWrite WriteLog::at(size_t position) const
{
    const int p = polygonOf(position);
    if (!keepsRowsOf(p)) {
        const PixelRecord& r = m_pixels[m_pixelOffsets[p] + (position - m_writeOffsets[p])];
        return {r.pixel, r.passed != 0, r.depth};
    }
    const RowRecord& row = *rowOf(p, position);
    const uint32_t k = static_cast<uint32_t>(position - m_writeOffsets[p]) - row.firstWrite;
    return {row.firstPixel + k, rowPassed(row, k), rowDepth(row, k)};
}

size_t WriteLog::endOfRow(int polygon, int y) const
{
    const size_t begin = m_writeOffsets[polygon], end = m_writeOffsets[polygon + 1];
    if (keepsRowsOf(polygon)) {
        const RowRecord* first = m_rows.data() + m_rowOffsets[polygon];
        const RowRecord* last = m_rows.data() + m_rowOffsets[polygon + 1];
        const RowRecord* after = std::partition_point(
            first, last, [&](const RowRecord& r) { return scanlineOf(r.firstPixel) <= y; });
        return after == last ? end : begin + after->firstWrite;
    }
    const PixelRecord* first = m_pixels.data() + m_pixelOffsets[polygon];
    const PixelRecord* last = first + (end - begin);
    const PixelRecord* after = std::partition_point(
        first, last, [&](const PixelRecord& r) { return scanlineOf(r.pixel) <= y; });
    return begin + static_cast<size_t>(after - first);
}

uint32_t WriteLog::passedBefore(int polygon, size_t position) const
{
    const size_t begin = m_writeOffsets[polygon];
    position = std::min(position, m_writeOffsets[polygon + 1]);
    uint32_t passed = 0;
    if (position <= begin)
        return 0;
    if (!keepsRowsOf(polygon)) {
        const PixelRecord* records = m_pixels.data() + m_pixelOffsets[polygon];
        for (size_t i = 0; i < position - begin; ++i)
            passed += records[i].passed;
        return passed;
    }
    const uint32_t local = static_cast<uint32_t>(position - begin);
    for (size_t r = m_rowOffsets[polygon]; r < m_rowOffsets[polygon + 1]; ++r) {
        const RowRecord& row = m_rows[r];
        if (row.firstWrite >= local)
            break;
        const uint32_t n = std::min<uint32_t>(row.count, local - row.firstWrite);
        if (row.passed == Passed::All)
            passed += n;
        else if (row.passed == Passed::Some)
            for (uint32_t k = 0; k < n; ++k)
                passed += rowPassed(row, k);
    }
    return passed;
}

void WriteLog::replay(FrameBuffer& buffers, size_t from, size_t to, uint32_t* owned) const
{
    if (owned)
        replayWrites<true>(buffers, from, to, owned);
    else
        replayWrites<false>(buffers, from, to, nullptr);
}

// Counting, each write that passes takes its pixel from the owner before: the counts follow the
// buffers without a look at every pixel.
template <bool Count>
void WriteLog::replayWrites(FrameBuffer& buffers, size_t from, size_t to, uint32_t* owned) const
{
    to = std::min(to, size());
    float* depth = buffers.depth.data();
    int32_t* owner = buffers.owner.data();
    glm::vec3* colour = buffers.colour.empty() ? nullptr : buffers.colour.data();
    for (int p = from < to ? polygonOf(from) : 0; from < to; ++p) {
        const size_t begin = m_writeOffsets[p];
        const size_t end = std::min(to, m_writeOffsets[p + 1]);
        if (!keepsRowsOf(p)) {
            const PixelRecord* records = m_pixels.data() + m_pixelOffsets[p];
            for (size_t i = from; i < end; ++i) {
                const PixelRecord& r = records[i - begin];
                if (!r.passed)
                    continue;
                depth[r.pixel] = r.depth;
                if constexpr (Count)
                    take(owned, owner[r.pixel], p);
                owner[r.pixel] = p;
                if (colour)
                    colour[r.pixel] = m_colours[i];
            }
            from = end;
            continue;
        }
        const RowRecord* last = m_rows.data() + m_rowOffsets[p + 1];
        for (const RowRecord* row = from < end ? rowOf(p, from) : last; row != last && from < end;
             ++row) {
            const size_t rowBegin = begin + row->firstWrite;
            const uint32_t k0 = static_cast<uint32_t>(from - rowBegin);
            const uint32_t k1 =
                static_cast<uint32_t>(std::min(end, rowBegin + row->count) - rowBegin);
            from = rowBegin + k1;
            if (row->passed == Passed::None)
                continue;
            const double first = row->firstPixel % static_cast<uint32_t>(m_width) + 0.5;
            const double xL = row->xL, zL = row->zL, dzdx = row->dzdx;
            float* rowDepth = depth + row->firstPixel;
            int32_t* rowOwner = owner + row->firstPixel;
            if (row->passed == Passed::All) {
                // Most of a deep scene's replay: a plain loop the compiler keeps tight.
                double centre = first + k0;
                for (uint32_t k = k0; k < k1; ++k, centre += 1.0) {
                    rowDepth[k] = depthAlong(xL, zL, dzdx, centre);
                    if constexpr (Count)
                        take(owned, rowOwner[k], p);
                    rowOwner[k] = p;
                }
            } else {
                for (uint32_t k = k0; k < k1; ++k) {
                    if (rowPassed(*row, k)) {
                        rowDepth[k] = depthAlong(xL, zL, dzdx, first + k);
                        if constexpr (Count)
                            take(owned, rowOwner[k], p);
                        rowOwner[k] = p;
                    }
                }
            }
            if (colour)
                for (uint32_t k = k0; k < k1; ++k)
                    if (rowPassed(*row, k))
                        colour[row->firstPixel + k] = m_colours[rowBegin + k];
        }
        from = end;
    }
}

uint64_t WriteLog::bytes() const
{
    return m_writeOffsets.capacity() * sizeof(size_t) * 3 +
           m_pixels.capacity() * sizeof(PixelRecord) + m_rows.capacity() * sizeof(RowRecord) +
           m_bits.capacity() * sizeof(uint64_t) + m_colours.capacity() * sizeof(glm::vec3);
}

} // namespace pipestep
