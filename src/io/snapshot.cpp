// SPDX-License-Identifier: MIT
#include "snapshot.h"

#include "colourimage.h"
#include "depthheatmap.h"
#include "exportjson.h"
#include "exporttables.h"
#include "folderupdate.h"
#include "npy.h"
#include "regularfile.h"

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace pipestep {

QByteArray pngBytes(const QImage& image)
{
    // A picture Qt could not make is a null image: out of memory, as a failed new is.
    if (image.isNull())
        throw std::bad_alloc();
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
    // The heatmap's range is known from the Cull step on; before it the z-buffer is empty.
    const DepthRange range = cursor.hasCulled() ? drawableDepthRange(trace) : DepthRange();

    std::vector<uint32_t> drawn(trace.polygons.size());
    for (int p = 0; p < trace.polygonCount(); ++p)
        drawn[p] = cursor.pixelsDrawnSoFar(p);

    std::vector<ExportFile> files;
    const int64_t step = cursor.index();
    files.push_back({"matrix.json", matrixJson(trace, step)});
    // The tables as they are written, never whole in memory.
    files.push_back({"vertices.csv", {}, [&trace, step](const WriteSink& sink) {
                         return writeVerticesCsv(trace, step, sink);
                     }});
    files.push_back({"polygons.csv",
                     {},
                     [&trace, step, drawn = std::move(drawn),
                      owned = cursor.pixelsOwned()](const WriteSink& sink) {
                         return writePolygonsCsv(trace, step, drawn, owned, {}, sink);
                     }});
    files.push_back({"edges.csv", {}, [&trace, at = cursor.step()](const WriteSink& sink) {
                         return writeEdgesCsv(trace, at, sink);
                     }});
    files.push_back(
        {"depth.npy", {}, npyFloat32(buffers.depth.data(), buffers.height, buffers.width)});
    files.push_back(
        {"owner.npy", {}, npyInt32(buffers.owner.data(), buffers.height, buffers.width)});
    {
        // Each picture made, encoded and let go before the next: a large window's are hundreds
        // of megabytes each.
        const QImage image = colourImageForFile(trace, buffers);
        files.push_back({"image.png", pngBytes(image)});
        // A small window's image for a slide too: enlarged by a whole factor, each pixel a
        // square.
        if (std::max(image.width(), image.height()) < 220)
            files.push_back({"image-large.png", pngBytes(sharpEnlarged(image, 220))});
    }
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

QStringList earlierSnapshotFiles(const QString& folder)
{
    QByteArray bytes;
    QString why;
    if (!readRegularFile(QDir(folder).filePath("manifest.json"), 1 << 20, bytes, why))
        return {};
    const QJsonObject manifest = QJsonDocument::fromJson(bytes).object();
    if (!manifest["generator"].toString().startsWith("PipeStep"))
        return {};
    QStringList files;
    for (const QJsonValue& name : manifest["files"].toArray())
        if (isOutputName(OutputSet::Snapshot, name.toString()))
            files << name.toString();
    return files;
}

bool writeExportFiles(const QString& folder, const std::vector<ExportFile>& files, QString& error,
                      OutputSet names, const QStringList& inputs)
{
    FolderUpdate update(folder, names);
    for (const QString& input : inputs)
        update.keepInput(input);
    const QString runA = QDir(folder).filePath(runAFolder);
    const bool linked = QFileInfo(runA).isSymLink(); // not PipeStep's, wherever it leads
    if (names == OutputSet::Snapshot) {
        for (const QString& earlier : earlierSnapshotFiles(folder))
            update.retire(earlier);
        // An earlier comparison's run A goes with it: beside another B it would mislead.
        if (!linked)
            for (const QString& earlier : earlierSnapshotFiles(runA))
                update.retire(runAFolder + '/' + earlier);
    }
    bool comparing = false;
    for (const ExportFile& file : files) {
        if (!file.writeTo(update, file.name, error))
            return false;
        comparing = comparing || file.name.startsWith(runAFolder + '/');
    }
    if (!update.commit(error))
        return false;
    if (names == OutputSet::Snapshot && !comparing && !linked)
        QDir(folder).rmdir(runAFolder); // once empty; a folder of other files stays
    return true;
}

bool ExportFile::writeTo(FolderUpdate& update, const QString& path, QString& error) const
{
    return pieces ? update.write(path, pieces, error) : update.write(path, bytes, error);
}

} // namespace pipestep
