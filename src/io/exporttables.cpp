// SPDX-License-Identifier: MIT
#include "exporttables.h"

#include "cursor.h"
#include "edgelist.h"
#include "numbertext.h"

#include <algorithm>
#include <string>

namespace pipestep {

namespace {

// A table's text, made a piece of a megabyte at a time and handed to a sink: a million
// polygons' tables (250 MB) go to the disk without ever being in memory whole, and no string
// is made for a number.
class TableText {
public:
    explicit TableText(const WriteSink& sink) : m_sink(sink), m_piece(1 << 20) {}

    void add(char c)
    {
        room(1);
        m_piece[m_used++] = c;
    }
    void add(std::string_view text)
    {
        room(text.size());
        std::copy(text.begin(), text.end(), m_piece.data() + m_used);
        m_used += text.size();
    }
    void number(double value)
    {
        room(numberTextRoom);
        m_used = writeNumberText(m_piece.data() + m_used, value) - m_piece.data();
    }
    void whole(long long value)
    {
        room(numberTextRoom);
        m_used = writeWholeText(m_piece.data() + m_used, value) - m_piece.data();
    }
    // The last piece out; false if the sink refused any.
    bool finish()
    {
        flush();
        return m_ok;
    }

private:
    void room(size_t size)
    {
        if (m_used + size > m_piece.size())
            flush();
        if (size > m_piece.size())
            m_piece.resize(size);
    }
    void flush()
    {
        if (m_used > 0 && m_ok)
            m_ok = m_sink(m_piece.data(), m_used);
        m_used = 0;
    }

    const WriteSink& m_sink;
    std::vector<char> m_piece;
    size_t m_used = 0;
    bool m_ok = true;
};

} // namespace

// The tables are written field by field into one array: a million polygons' worth of small
// temporary arrays cost more than the numbers.
bool writeVerticesCsv(const Trace& trace, int64_t step, const WriteSink& sink)
{
    // Polygons from 0 as everywhere; vertices from 1, the lecture's v1, v2, v3.
    const bool fitted = Cursor::fittedAt(step);
    TableText csv(sink);
    csv.add("polygon,vertex,x,y,z\n");
    for (int p = 0; p < trace.polygonCount(); ++p) {
        for (int k = 0; k < trace.polygonVertexCount(p); ++k) {
            const glm::dvec3& v = trace.screenVertex(p, k);
            csv.whole(p);
            csv.add(',');
            csv.whole(k + 1);
            csv.add(',');
            if (fitted) {
                csv.number(v.x);
                csv.add(',');
                csv.number(v.y);
                csv.add(',');
                csv.number(v.z);
            } else {
                csv.add(",,");
            }
            csv.add('\n');
        }
    }
    return csv.finish();
}

bool writeEdgesCsv(const Trace& trace, const Step& step, const WriteSink& sink)
{
    TableText csv(sink);
    csv.add("polygon,y,xL,zL,xR,zR\n");
    // The polygons are drawn in file order: those before the step's are done, its own up to
    // the step's scanline, none after it (nor any before the first is drawn).
    const bool all = step.stage == Stage::Image;
    const EdgeListRule rule = trace.rules.edgeList;
    std::vector<EdgeRow> rows;
    for (const int p : trace.visiblePolygons) {
        const bool current = !all && p == step.polygon;
        if (!all && (step.stage < Stage::Shade || p > step.polygon ||
                     (current && step.stage != Stage::ZBuffer)))
            break;
        const Polygon& polygon = trace.scene->polygons[p];
        const PolygonCorners screen{trace.screenVertices.data(),
                                    &trace.scene->indices[polygon.firstIndex],
                                    static_cast<int>(polygon.vertexCount)};
        edgeList(screen, trace.height(), rows, nullptr, rule);
        for (const EdgeRow& row : rows) {
            if (current && step.scanline >= 0 && row.y > step.scanline)
                break;
            csv.whole(p);
            csv.add(',');
            csv.whole(row.y);
            for (const double v : {row.xL, row.zL, row.xR, row.zR}) {
                csv.add(',');
                csv.number(v);
            }
            csv.add('\n');
        }
    }
    return csv.finish();
}

QByteArray edgesCsv(const Trace& trace, const Step& step)
{
    return collectPieces([&](const WriteSink& sink) { return writeEdgesCsv(trace, step, sink); });
}

QByteArray verticesCsv(const Trace& trace, int64_t step)
{
    return collectPieces(
        [&](const WriteSink& sink) { return writeVerticesCsv(trace, step, sink); });
}

bool writePolygonsCsv(const Trace& trace, int64_t step, const std::vector<uint32_t>& pixelsDrawn,
                      const std::vector<uint32_t>& pixelsOwned, const PolygonsCsvRows& rows,
                      const WriteSink& sink)
{
    auto withheld = [&](int p, unsigned part) {
        for (const auto& [polygon, parts] : rows.withheld)
            if (polygon == p && (parts & part))
                return true;
        return false;
    };
    TableText csv(sink);
    csv.add("polygon,status,nx,ny,nz,cos");
    // A number, or "?" where a question keeps it back.
    auto number = [&csv](bool held, double value) {
        if (held)
            csv.add('?');
        else
            csv.number(value);
    };
    auto whole = [&csv](bool held, long long value) {
        if (held)
            csv.add('?');
        else
            csv.whole(value);
    };
    const bool culled = Cursor::culledAt(step);
    for (int k = 1; k < trace.lightCount(); ++k)
        csv.add(",cos" + std::to_string(k + 1));
    // Shiny surfaces: each light's max(0, r_k . v)^p, its highlight being ks I_k times it.
    const bool shiny = trace.shiny();
    for (int k = 0; shiny && k < std::max(1, trace.lightCount()); ++k)
        csv.add(k ? ",spec" + std::to_string(k + 1) : std::string(",spec"));
    csv.add(",r,g,b,pixels_drawn,pixels_final\n");
    const int count =
        rows.polygons.empty() ? trace.polygonCount() : static_cast<int>(rows.polygons.size());
    for (int row = 0; row < count; ++row) {
        const int p = rows.polygons.empty() ? row : rows.polygons[row];
        const PolygonRecord& record = trace.polygons[p];
        const bool visible = Cursor::shadedAt(trace, step, p);
        csv.whole(p);
        csv.add(',');
        if (culled)
            csv.add(statusName(record.status));
        const bool normal = culled && record.status != PolygonStatus::Degenerate;
        const glm::dvec3 unit = normal ? record.unitNormal() : glm::dvec3(0.0);
        const bool normalWithheld = withheld(p, CsvNormal);
        for (int c = 0; c < 3; ++c) {
            csv.add(',');
            if (normal)
                number(normalWithheld, unit[c]);
        }
        const bool cosineWithheld = withheld(p, CsvCosine);
        for (int k = 0; k < std::max(1, trace.lightCount()); ++k) {
            csv.add(',');
            if (visible && k < trace.lightCount())
                number(cosineWithheld, trace.cosine(p, k));
        }
        for (int k = 0; shiny && k < std::max(1, trace.lightCount()); ++k) {
            csv.add(',');
            if (visible && k < trace.lightCount())
                number(cosineWithheld, trace.highlightPower(p, k));
        }
        const bool colourWithheld = withheld(p, CsvColour);
        for (int c = 0; c < 3; ++c) {
            csv.add(',');
            if (visible)
                number(colourWithheld, record.colour[c]);
        }
        csv.add(',');
        whole(withheld(p, CsvDrawn), pixelsDrawn[p]);
        csv.add(',');
        whole(withheld(p, CsvKept), pixelsOwned[p]);
        csv.add('\n');
    }
    return csv.finish();
}

QByteArray polygonsCsv(const Trace& trace, int64_t step, const std::vector<uint32_t>& pixelsDrawn,
                       const std::vector<uint32_t>& pixelsOwned, const PolygonsCsvRows& rows)
{
    return collectPieces([&](const WriteSink& sink) {
        return writePolygonsCsv(trace, step, pixelsDrawn, pixelsOwned, rows, sink);
    });
}

} // namespace pipestep
