#include "exporttables.h"

#include "cursor.h"
#include "numbertext.h"

namespace pipestep {

// The tables are written field by field into one string: a million polygons' worth of small
// temporary arrays cost more than the numbers.
QByteArray verticesCsv(const Trace& trace, int64_t step)
{
    // Polygons from 0 as everywhere; vertices from 1, the lecture's v1, v2, v3.
    const bool fitted = Cursor::fittedAt(step);
    std::string csv = "polygon,vertex,x,y,z\n";
    csv.reserve(trace.scene->indices.size() * 64);
    for (int p = 0; p < trace.polygonCount(); ++p) {
        for (int k = 0; k < trace.polygonVertexCount(p); ++k) {
            const glm::dvec3& v = trace.screenVertex(p, k);
            appendWholeText(csv, p);
            csv += ',';
            appendWholeText(csv, k + 1);
            csv += ',';
            if (fitted) {
                appendNumberText(csv, v.x);
                csv += ',';
                appendNumberText(csv, v.y);
                csv += ',';
                appendNumberText(csv, v.z);
            } else {
                csv += ",,";
            }
            csv += '\n';
        }
    }
    return QByteArray::fromStdString(csv);
}

QByteArray polygonsCsv(const Trace& trace, int64_t step, const std::vector<uint32_t>& pixelsDrawn,
                       const std::vector<uint32_t>& pixelsOwned)
{
    const bool culled = Cursor::culledAt(step);
    std::string csv = "polygon,status,nx,ny,nz,cos";
    for (int k = 1; k < trace.lightCount(); ++k)
        csv += ",cos" + std::to_string(k + 1);
    csv += ",r,g,b,pixels_drawn,pixels_final\n";
    csv.reserve(trace.polygons.size() * (120 + 20 * trace.lightCount()));
    for (int p = 0; p < trace.polygonCount(); ++p) {
        const PolygonRecord& record = trace.polygons[p];
        const bool visible = Cursor::shadedAt(trace, step, p);
        appendWholeText(csv, p);
        csv += ',';
        if (culled)
            csv += statusName(record.status);
        const bool normal = culled && record.status != PolygonStatus::Degenerate;
        const glm::dvec3 unit = normal ? record.unitNormal() : glm::dvec3(0.0);
        for (int c = 0; c < 3; ++c) {
            csv += ',';
            if (normal)
                appendNumberText(csv, unit[c]);
        }
        for (int k = 0; k < std::max(1, trace.lightCount()); ++k) {
            csv += ',';
            if (visible && k < trace.lightCount())
                appendNumberText(csv, trace.cosine(p, k));
        }
        for (int c = 0; c < 3; ++c) {
            csv += ',';
            if (visible)
                appendNumberText(csv, record.colour[c]);
        }
        csv += ',';
        appendWholeText(csv, pixelsDrawn[p]);
        csv += ',';
        appendWholeText(csv, pixelsOwned[p]);
        csv += '\n';
    }
    return QByteArray::fromStdString(csv);
}

} // namespace pipestep
