#include "exporttables.h"

#include "cursor.h"
#include "numbertext.h"

namespace pipestep {

namespace {

// Appended where they are written: no string is made for a number, and the table is not
// copied once it is done (a million polygons' tables are 250 MB).
void appendNumber(QByteArray& out, double value)
{
    char text[numberTextRoom];
    out.append(text, writeNumberText(text, value) - text);
}

void appendWhole(QByteArray& out, long long value)
{
    char text[numberTextRoom];
    out.append(text, writeWholeText(text, value) - text);
}

} // namespace

// The tables are written field by field into one array: a million polygons' worth of small
// temporary arrays cost more than the numbers.
QByteArray verticesCsv(const Trace& trace, int64_t step)
{
    // Polygons from 0 as everywhere; vertices from 1, the lecture's v1, v2, v3.
    const bool fitted = Cursor::fittedAt(step);
    QByteArray csv = "polygon,vertex,x,y,z\n";
    csv.reserve(trace.scene->indices.size() * 64);
    for (int p = 0; p < trace.polygonCount(); ++p) {
        for (int k = 0; k < trace.polygonVertexCount(p); ++k) {
            const glm::dvec3& v = trace.screenVertex(p, k);
            appendWhole(csv, p);
            csv += ',';
            appendWhole(csv, k + 1);
            csv += ',';
            if (fitted) {
                appendNumber(csv, v.x);
                csv += ',';
                appendNumber(csv, v.y);
                csv += ',';
                appendNumber(csv, v.z);
            } else {
                csv += ",,";
            }
            csv += '\n';
        }
    }
    return csv;
}

QByteArray polygonsCsv(const Trace& trace, int64_t step, const std::vector<uint32_t>& pixelsDrawn,
                       const std::vector<uint32_t>& pixelsOwned, const PolygonsCsvRows& rows)
{
    auto withheld = [&](int p, unsigned part) {
        for (const auto& [polygon, parts] : rows.withheld)
            if (polygon == p && (parts & part))
                return true;
        return false;
    };
    QByteArray csv = "polygon,status,nx,ny,nz,cos";
    // A number, or "?" where a question keeps it back.
    auto number = [&csv](bool held, double value) {
        if (held)
            csv += '?';
        else
            appendNumber(csv, value);
    };
    auto whole = [&csv](bool held, long long value) {
        if (held)
            csv += '?';
        else
            appendWhole(csv, value);
    };
    const bool culled = Cursor::culledAt(step);
    for (int k = 1; k < trace.lightCount(); ++k)
        csv += (",cos" + std::to_string(k + 1)).c_str();
    csv += ",r,g,b,pixels_drawn,pixels_final\n";
    csv.reserve(trace.polygons.size() * (120 + 20 * trace.lightCount()));
    const int count =
        rows.polygons.empty() ? trace.polygonCount() : static_cast<int>(rows.polygons.size());
    for (int row = 0; row < count; ++row) {
        const int p = rows.polygons.empty() ? row : rows.polygons[row];
        const PolygonRecord& record = trace.polygons[p];
        const bool visible = Cursor::shadedAt(trace, step, p);
        appendWhole(csv, p);
        csv += ',';
        if (culled)
            csv += statusName(record.status).c_str();
        const bool normal = culled && record.status != PolygonStatus::Degenerate;
        const glm::dvec3 unit = normal ? record.unitNormal() : glm::dvec3(0.0);
        const bool normalWithheld = withheld(p, CsvNormal);
        for (int c = 0; c < 3; ++c) {
            csv += ',';
            if (normal)
                number(normalWithheld, unit[c]);
        }
        const bool cosineWithheld = withheld(p, CsvCosine);
        for (int k = 0; k < std::max(1, trace.lightCount()); ++k) {
            csv += ',';
            if (visible && k < trace.lightCount())
                number(cosineWithheld, trace.cosine(p, k));
        }
        const bool colourWithheld = withheld(p, CsvColour);
        for (int c = 0; c < 3; ++c) {
            csv += ',';
            if (visible)
                number(colourWithheld, record.colour[c]);
        }
        csv += ',';
        whole(withheld(p, CsvDrawn), pixelsDrawn[p]);
        csv += ',';
        whole(withheld(p, CsvKept), pixelsOwned[p]);
        csv += '\n';
    }
    return csv;
}

} // namespace pipestep
