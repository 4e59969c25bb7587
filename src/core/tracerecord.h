// SPDX-License-Identifier: MIT
#pragma once

// What a run records as it goes, for pipeline.cpp alone: nothing (the untraced render), or
// the Trace with its write log and checkpoints, within the memory allowed.
#include "zbufferfill.h"

#include <vector>

namespace pipestep {

// A polygon's rows as the write log will keep them: its writes, the rows that have any, and the
// words of pass bits they could need. `spans`, when given, gets each row's pixels.
struct RowCounts {
    uint64_t writes = 0;
    uint64_t rows = 0;
    uint64_t bitWords = 0;

    uint64_t mostBytes(bool smooth) const
    {
        return WriteLog::mostBytes(writes, rows, bitWords, smooth);
    }
};

inline RowCounts countRows(const std::vector<EdgeRow>& rows, int width, SpanRule rule,
                           std::vector<PixelSpan>* spans = nullptr)
{
    RowCounts counts;
    if (spans)
        spans->resize(rows.size());
    for (size_t r = 0; r < rows.size(); ++r) {
        const PixelSpan covered = coveredPixels(rows[r], width, rule);
        if (spans)
            (*spans)[r] = covered;
        const uint64_t count = static_cast<uint64_t>(covered.count());
        counts.writes += count;
        counts.rows += count > 0;
        counts.bitWords += (count + 63) / 64;
    }
    return counts;
}

// The bytes a copy of the buffers takes a pixel: depth and owner, and the colour when smooth.
inline uint64_t bufferBytesPerPixel(bool smooth)
{
    return sizeof(float) + sizeof(int32_t) + (smooth ? sizeof(glm::vec3) : 0);
}

// Records nothing: the untraced render.
struct NoRecord {
    struct Log {
        static constexpr bool kEachWrite = false;
        static constexpr bool kTracksOwners = false;
        void write(uint32_t, float, bool, glm::vec3) {}
        void overwrite(int32_t, uint32_t) {}
    };
    SpanRule rule = SpanRule::Centres;
    bool room(const std::vector<EdgeRow>&, int) { return true; }
    PixelSpan covered(size_t, const EdgeRow& row, int width)
    {
        return coveredPixels(row, width, rule);
    }
    template <class Draw>
    uint32_t row(int, const FrameBuffer&, uint32_t, int, double, double, double, Draw draw)
    {
        Log log;
        return draw(log);
    }
    void polygon(int, const PolygonRecord&, const double*, const double*) {}
    void polygonDone(int, const FrameBuffer&) {}
};

// The log a row's writes go to, as the pipeline makes them. Where the owners are tracked, a
// drawn pixel changing hands leaves its old owner one pixel fewer at the end; a run that draws
// the window over and over counts the owners at its end instead, as looking each one up costs
// more than a pass over the image.
template <bool TracksOwners>
struct PixelLog {
    static constexpr bool kEachWrite = true;
    static constexpr bool kTracksOwners = TracksOwners;
    WriteLog::PixelRecord* next;
    glm::vec3* colour; // null for flat shading
    PolygonRecord* polygons;

    void write(uint32_t pixel, float depth, bool passed, glm::vec3 c)
    {
        *next++ = WriteLog::PixelRecord{pixel, passed ? 1u : 0u, depth}; // one store, not three
        if (colour)
            *colour++ = c;
    }
    void overwrite(int32_t previousOwner, uint32_t pixels)
    {
        polygons[previousOwner].pixelsFinal -= pixels;
    }
};

// A row kept whole: its depth formula is in the log already, so a write needs nothing more,
// except its colour in smooth shading.
template <bool TracksOwners>
struct RowLog {
    static constexpr bool kEachWrite = false; // flat shading writes nothing at all
    static constexpr bool kTracksOwners = TracksOwners;
    glm::vec3* colour;
    PolygonRecord* polygons;

    void write(uint32_t, float, bool, glm::vec3 c)
    {
        if (colour)
            *colour++ = c;
    }
    void overwrite(int32_t previousOwner, uint32_t pixels)
    {
        polygons[previousOwner].pixelsFinal -= pixels;
    }
};

// Fills the Trace as the pipeline goes, its log and checkpoints never past `allowedBytes`.
struct TraceRecord {
    Trace& trace;
    // Copies of the buffers to write over rather than allocate: the last run's checkpoints,
    // then those thinned out. Let go at the end of the run.
    std::vector<FrameBuffer> spare;
    uint64_t allowedBytes;
    uint64_t checkpointBytes; // a copy of the buffers
    // A checkpoint after every `interval` units of replay work (a write kept write by write, a
    // passed write or a row kept whole), the interval doubling whenever the checkpoints are
    // thinned out to stay within Trace::kMaxCheckpoints.
    uint64_t interval;
    uint64_t work = 0;
    uint64_t lastCheckpointWork = 0;
    bool ownersCountedAtEnd = false;
    std::vector<PixelSpan> spans = {}; // the current polygon's rows' pixels
    uint64_t logBytes = 0;
    bool over = false; // a polygon would have taken the trace past `allowedBytes`

    // The buffers' copies held, in checkpoints or spare.
    uint64_t copiesBytes() const
    {
        return (trace.checkpoints.size() + spare.size()) * checkpointBytes;
    }

    // Whether the log has room for a polygon's rows; once it has not, the run stops. Decides
    // too how the log keeps them.
    bool room(const std::vector<EdgeRow>& rows, int width)
    {
        const RowCounts counts = countRows(rows, width, trace.rules.span, &spans);
        const uint64_t more = counts.mostBytes(trace.log.hasColours());
        over = logBytes + more + copiesBytes() > allowedBytes;
        logBytes += more;
        trace.log.beginPolygon(WriteLog::keepsRows(counts.writes, counts.rows));
        return !over;
    }

    // The pixels of the polygon's row `r`, as room() found them.
    PixelSpan covered(size_t r, const EdgeRow&, int) const { return spans[r]; }

    template <class Draw>
    uint32_t row(int polygon, const FrameBuffer& buffers, uint32_t firstPixel, int count, double xL,
                 double zL, double dzdx, Draw draw)
    {
        WriteLog& log = trace.log;
        glm::vec3* colour = log.hasColours() ? log.addColours(count) : nullptr;
        PolygonRecord* polygons = trace.polygons.data();
        if (!log.keepingRows()) {
            WriteLog::PixelRecord* records = log.addPixels(count);
            if (ownersCountedAtEnd) {
                PixelLog<false> pixels{records, colour, polygons};
                return draw(pixels);
            }
            PixelLog<true> pixels{records, colour, polygons};
            return draw(pixels);
        }
        uint32_t passed = 0;
        if (ownersCountedAtEnd) {
            RowLog<false> row{colour, polygons};
            passed = draw(row);
        } else {
            RowLog<true> row{colour, polygons};
            passed = draw(row);
        }
        // Which writes passed is needed only where some did and some did not, rarely: those
        // are the pixels the polygon owns now, as no polygon writes a pixel twice in a row.
        log.addRow(firstPixel, count, xL, zL, dzdx, static_cast<uint32_t>(passed),
                   [&](uint32_t pixel) { return buffers.owner[pixel] == polygon; });
        return passed;
    }

    // Stage 5: what each polygon still owns in the image, counted there when it was not kept
    // count of.
    void finish(const FrameBuffer& buffers)
    {
        if (!ownersCountedAtEnd)
            return;
        for (PolygonRecord& record : trace.polygons)
            record.pixelsFinal = 0;
        // Run by run: neighbouring pixels mostly have one owner.
        int32_t current = -1;
        uint32_t run = 0;
        for (const int32_t owner : buffers.owner) {
            if (owner != current) {
                if (current >= 0)
                    trace.polygons[current].pixelsFinal += run;
                current = owner;
                run = 0;
            }
            ++run;
        }
        if (current >= 0)
            trace.polygons[current].pixelsFinal += run;
    }

    void polygon(int p, const PolygonRecord& record, const double* cosines,
                 const double* reflections)
    {
        ++trace.statusCounts[static_cast<int>(record.status)];
        if (record.status == PolygonStatus::Visible) {
            // The timeline: Input, Transform, Fit, Cull; then Shade, Edge list and one Z-buffer
            // step per scanline (at least one) for every visible polygon; then Image.
            trace.visiblePolygons.push_back(p);
            trace.visibleFirstStep.push_back(trace.stepCount);
            trace.stepCount += 2 + std::max(1, record.rowCount);
        }
        trace.polygons[p] = record;
        trace.polygons[p].pixelsFinal = record.pixelsDrawn; // until later polygons take some
        std::copy(cosines, cosines + trace.viewLights.size(),
                  trace.cosines.begin() + p * trace.viewLights.size());
        if (!trace.reflections.empty())
            std::copy(reflections, reflections + trace.viewLights.size(),
                      trace.reflections.begin() + p * trace.viewLights.size());
    }

    void polygonDone(int p, const FrameBuffer& buffers)
    {
        const bool keptRows = trace.log.keepingRows();
        trace.log.endPolygon(p);
        const PolygonRecord& record = trace.polygons[p];
        work += keptRows ? record.pixelsDrawn + static_cast<uint64_t>(record.rowCount)
                         : trace.log.polygonEnd(p) - trace.log.polygonBegin(p);
        if (work - lastCheckpointWork < interval)
            return;
        auto& checkpoints = trace.checkpoints;
        if (checkpoints.size() == Trace::kMaxCheckpoints) {
            // Every second one stays, so they are still evenly spread, twice as far apart.
            size_t kept = 0;
            for (size_t i = 0; i < checkpoints.size(); ++i) {
                if (i % 2 == 1)
                    checkpoints[kept++] = std::move(checkpoints[i]);
                else
                    spare.push_back(std::move(checkpoints[i].buffers));
            }
            checkpoints.resize(kept);
            interval *= 2;
            if (work - lastCheckpointWork < interval)
                return;
        }
        lastCheckpointWork = work;
        // Near the limit a checkpoint is left out: steps there replay further, nothing more.
        if (spare.empty() && logBytes + copiesBytes() + checkpointBytes > allowedBytes)
            return;
        Checkpoint checkpoint;
        checkpoint.logPosition = trace.log.size();
        if (!spare.empty()) {
            // Written over rather than allocated: fresh memory costs more than the copy.
            checkpoint.buffers = std::move(spare.back());
            spare.pop_back();
        }
        checkpoint.buffers = buffers;
        checkpoints.push_back(std::move(checkpoint));
    }
};

} // namespace pipestep
