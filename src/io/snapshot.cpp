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

#include <limits>
#include <memory>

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

namespace {

// The depth and owner arrays with the pixels a question asks marked unknown: NaN and -2 (as
// no polygon's number and not the background's -1).
std::vector<ExportFile> withheldArrays(const FrameBuffer& buffers,
                                       const std::vector<std::pair<int, int>>& pixels)
{
    auto depth = std::make_shared<std::vector<float>>(buffers.depth.begin(), buffers.depth.end());
    auto owner = std::make_shared<std::vector<int32_t>>(buffers.owner.begin(), buffers.owner.end());
    for (const auto& [x, y] : pixels)
        if (x >= 0 && y >= 0 && x < buffers.width && y < buffers.height) {
            const size_t i = static_cast<size_t>(y) * buffers.width + x;
            (*depth)[i] = std::numeric_limits<float>::quiet_NaN();
            (*owner)[i] = withheldOwner;
        }
    const int rows = buffers.height, columns = buffers.width;
    return {{"depth.npy",
             {},
             [depth, rows, columns](const WriteSink& sink) {
                 return npyFloat32(depth->data(), rows, columns)(sink);
             }},
            {"owner.npy", {}, [owner, rows, columns](const WriteSink& sink) {
                 return npyInt32(owner->data(), rows, columns)(sink);
             }}};
}

} // namespace

std::vector<ExportFile> snapshotFiles(const Cursor& cursor, const SnapshotOptions& options)
{
    const Trace& trace = cursor.trace();
    const FrameBuffer& buffers = cursor.buffers();
    const AnswerGuard& guard = options.guard;
    // The heatmap's range is known from the Cull step on; before it the z-buffer is empty.
    const DepthRange range = cursor.hasCulled() ? drawableDepthRange(trace) : DepthRange();

    std::vector<uint32_t> drawn(trace.polygons.size());
    for (int p = 0; p < trace.polygonCount(); ++p)
        drawn[p] = cursor.pixelsDrawnSoFar(p);

    // Every file but those a lesson's unanswered question keeps back.
    std::vector<ExportFile> files;
    QStringList withheld;
    auto add = [&](ExportFile file) {
        if (guard.withholdsFile(file.name.toStdString()))
            withheld << file.name;
        else
            files.push_back(std::move(file));
    };
    const int64_t step = cursor.index();
    add({"matrix.json", matrixJson(trace, step)});
    // The tables as they are written, never whole in memory.
    add({"vertices.csv", {}, [&trace, step](const WriteSink& sink) {
             return writeVerticesCsv(trace, step, sink);
         }});
    add({"polygons.csv",
         {},
         [&trace, step, drawn = std::move(drawn), owned = cursor.pixelsOwned(),
          rows = PolygonsCsvRows{{}, guard.ledgerCells()}](const WriteSink& sink) {
             return writePolygonsCsv(trace, step, drawn, owned, rows, sink);
         }});
    add({"edges.csv", {}, [&trace, at = cursor.step()](const WriteSink& sink) {
             return writeEdgesCsv(trace, at, sink);
         }});
    const std::vector<std::pair<int, int>> pixels = guard.hiddenPixels();
    if (pixels.empty()) {
        add({"depth.npy", {}, npyFloat32(buffers.depth.data(), buffers.height, buffers.width)});
        add({"owner.npy", {}, npyInt32(buffers.owner.data(), buffers.height, buffers.width)});
    } else {
        for (ExportFile& file : withheldArrays(buffers, pixels))
            add(std::move(file));
    }
    {
        // Each picture made, encoded and let go before the next: a large window's are hundreds
        // of megabytes each.
        const QImage image = colourImageForFile(trace, buffers);
        add({"image.png", pngBytes(image)});
        // A small window's image for a slide too: enlarged by a whole factor, each pixel a
        // square.
        if (std::max(image.width(), image.height()) < 220)
            add({"image-large.png", pngBytes(sharpEnlarged(image, 220))});
    }
    add({"zbuffer.png", pngBytes(depthHeatmapWithLegend(buffers, range, options.colormap)
                                     .convertToFormat(QImage::Format_RGB888))});
    for (const auto& [name, image] : options.extraImages)
        add({name, pngBytes(image)});

    QStringList names{"manifest.json"};
    for (const ExportFile& f : files)
        names << f.name;
    const SnapshotStep at{cursor.index(), cursor.step(), options.untilPolygon};
    ManifestWithheld kept;
    if (!guard.empty()) {
        kept.guard = &guard;
        kept.files = withheld;
    }
    files.insert(files.begin(),
                 {"manifest.json",
                  manifestJson(trace, at, range, colormapName(options.colormap), names, kept)});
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
