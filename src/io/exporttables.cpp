#include "exporttables.h"

#include "numbertext.h"

namespace pipestep {

namespace {
QByteArray number(float value)
{
    return QByteArray::fromStdString(numberText(value));
}
} // namespace

QByteArray verticesCsv(const Trace& trace)
{
    // Polygons from 0 as everywhere; vertices from 1, the lecture's v1, v2, v3.
    QByteArray csv = "polygon,vertex,x,y,z\n";
    for (int p = 0; p < trace.polygonCount(); ++p) {
        for (int k = 0; k < trace.polygonVertexCount(p); ++k) {
            const glm::dvec3& v = trace.screenVertex(p, k);
            csv += QByteArray::number(p) + ',' + QByteArray::number(k + 1) + ',' + number(v.x) +
                   ',' + number(v.y) + ',' + number(v.z) + '\n';
        }
    }
    return csv;
}

QByteArray polygonsCsv(const Trace& trace, const std::vector<uint32_t>& pixelsDrawn,
                       const std::vector<uint32_t>& pixelsOwned)
{
    QByteArray csv = "polygon,status,nx,ny,nz,cos";
    for (int k = 1; k < trace.lightCount(); ++k)
        csv += ",cos" + QByteArray::number(k + 1);
    csv += ",r,g,b,pixels_drawn,pixels_final\n";
    for (int p = 0; p < trace.polygonCount(); ++p) {
        const PolygonRecord& record = trace.polygons[p];
        const bool visible = record.status == PolygonStatus::Visible;
        csv += QByteArray::number(p) + ',' + QByteArray::fromStdString(statusName(record.status));
        for (int c = 0; c < 3; ++c)
            csv +=
                ',' + (record.status == PolygonStatus::Degenerate ? QByteArray()
                                                                  : number(record.unitNormal()[c]));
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
