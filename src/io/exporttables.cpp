#include "exporttables.h"

#include "cursor.h"
#include "numbertext.h"

namespace pipestep {

namespace {
QByteArray number(double value)
{
    return QByteArray::fromStdString(numberText(value));
}
} // namespace

QByteArray verticesCsv(const Trace& trace, int64_t step)
{
    // Polygons from 0 as everywhere; vertices from 1, the lecture's v1, v2, v3.
    const bool fitted = Cursor::fittedAt(step);
    QByteArray csv = "polygon,vertex,x,y,z\n";
    for (int p = 0; p < trace.polygonCount(); ++p) {
        for (int k = 0; k < trace.polygonVertexCount(p); ++k) {
            const glm::dvec3& v = trace.screenVertex(p, k);
            csv += QByteArray::number(p) + ',' + QByteArray::number(k + 1) + ',';
            csv += fitted ? number(v.x) + ',' + number(v.y) + ',' + number(v.z) : QByteArray(",,");
            csv += '\n';
        }
    }
    return csv;
}

QByteArray polygonsCsv(const Trace& trace, int64_t step, const std::vector<uint32_t>& pixelsDrawn,
                       const std::vector<uint32_t>& pixelsOwned)
{
    const bool culled = Cursor::culledAt(step);
    QByteArray csv = "polygon,status,nx,ny,nz,cos";
    for (int k = 1; k < trace.lightCount(); ++k)
        csv += ",cos" + QByteArray::number(k + 1);
    csv += ",r,g,b,pixels_drawn,pixels_final\n";
    for (int p = 0; p < trace.polygonCount(); ++p) {
        const PolygonRecord& record = trace.polygons[p];
        const bool visible = Cursor::shadedAt(trace, step, p);
        csv += QByteArray::number(p) + ',' +
               (culled ? QByteArray::fromStdString(statusName(record.status)) : QByteArray());
        const bool normal = culled && record.status != PolygonStatus::Degenerate;
        for (int c = 0; c < 3; ++c)
            csv += ',' + (normal ? number(record.unitNormal()[c]) : QByteArray());
        for (int k = 0; k < std::max(1, trace.lightCount()); ++k)
            csv += ',' +
                   (visible && k < trace.lightCount() ? number(trace.cosine(p, k)) : QByteArray());
        for (int c = 0; c < 3; ++c)
            csv += ',' + (visible ? number(record.colour[c]) : QByteArray());
        csv += ',' + QByteArray::number(pixelsDrawn[p]) + ',' + QByteArray::number(pixelsOwned[p]) +
               '\n';
    }
    return csv;
}

} // namespace pipestep
