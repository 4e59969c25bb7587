#include "snapshot.h"

#include "atomicfile.h"
#include "colourimage.h"
#include "depthheatmap.h"
#include "exportjson.h"
#include "exporttables.h"
#include "npy.h"

#include <QBuffer>
#include <QDir>

namespace pipestep {

QByteArray pngBytes(const QImage& image)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return bytes;
}

std::vector<ExportFile> snapshotFiles(Cursor& cursor, const SnapshotOptions& options)
{
    const Trace& trace = cursor.trace();
    const FrameBuffer& buffers = cursor.buffers();
    const DepthRange range = depthRange(trace.finalBuffers);

    std::vector<uint32_t> drawn(trace.polygons.size());
    for (int p = 0; p < trace.polygonCount(); ++p)
        drawn[p] = cursor.pixelsDrawnSoFar(p);

    std::vector<ExportFile> files;
    files.push_back({"matrix.json", matrixJson(trace)});
    files.push_back({"vertices.csv", verticesCsv(trace)});
    files.push_back({"polygons.csv", polygonsCsv(trace, drawn, cursor.pixelsOwned())});
    files.push_back({"depth.npy", npyFloat32(buffers.depth.data(), buffers.height, buffers.width)});
    files.push_back({"owner.npy", npyInt32(buffers.owner.data(), buffers.height, buffers.width)});
    files.push_back({"image.png",
                     pngBytes(colourImage(trace, buffers).convertToFormat(QImage::Format_RGB888))});
    files.push_back(
        {"zbuffer.png", pngBytes(depthHeatmapWithLegend(buffers, range, options.colormap)
                                     .convertToFormat(QImage::Format_RGB888))});
    for (const auto& [name, image] : options.extraImages)
        files.push_back({name, pngBytes(image)});

    QStringList names{"manifest.json"};
    for (const ExportFile& f : files)
        names << f.name;
    const SnapshotStep at{cursor.index(), cursor.step(), options.untilPolygon};
    files.insert(
        files.begin(),
        {"manifest.json", manifestJson(trace, at, range, colormapName(options.colormap), names)});
    return files;
}

bool writeExportFiles(const QString& folder, const std::vector<ExportFile>& files, QString& error)
{
    if (!QDir().mkpath(folder)) {
        error = QStringLiteral("%1: cannot create the folder").arg(folder);
        return false;
    }
    const QDir dir(folder);
    for (const ExportFile& file : files)
        if (!writeFileAtomically(dir.filePath(file.name), file.bytes, error))
            return false;
    return true;
}

} // namespace pipestep
