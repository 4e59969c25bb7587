// SPDX-License-Identifier: MIT
#pragma once

#include "answerguard.h"
#include "colormap.h"
#include "cursor.h"
#include "folderupdate.h"
#include "outputnames.h"

#include <QByteArray>
#include <QImage>
#include <QString>

#include <optional>
#include <vector>

namespace pipestep {

// A file of a snapshot: its bytes, or, for the tables and arrays, what writes them a piece at a
// time as they go to the disk (valid while the Trace they read lives and the Cursor stays).
struct ExportFile {
    QString name;
    QByteArray bytes;
    WritePieces pieces{};

    bool writeTo(FolderUpdate& update, const QString& path, QString& error) const;
};

struct SnapshotOptions {
    Colormap colormap = Colormap::Viridis;
    std::optional<int> untilPolygon;
    std::vector<std::pair<QString, QImage>> extraImages; // e.g. panels as displayed
    // What a lesson's unanswered questions keep back, as the window hides it.
    AnswerGuard guard;
};

// Every file of a snapshot of the run at the cursor, ready to write: manifest.json, matrix.json,
// vertices.csv, polygons.csv, depth.npy, owner.npy, image.png, zbuffer.png and the extras.
// What the guard withholds is left out: whole files, polygons.csv's cells as "?", the asked
// pixels in depth.npy and owner.npy as NaN and withheldOwner, and in manifest.json the values it
// names, with a "withheld" entry that lists them all.
std::vector<ExportFile> snapshotFiles(const Cursor& cursor, const SnapshotOptions& options);

// The files an earlier snapshot in `folder` consists of, as its manifest.json lists them: only
// names of a snapshot's own set, whatever else a manifest lists.
QStringList earlierSnapshotFiles(const QString& folder);

// Writes a snapshot into `folder` (made if missing) as one change: afterwards it holds the new
// snapshot, the files of an earlier one it replaces gone (its run A's too), or, after any
// failure, what it held before. `error` names the file and the system's reason.
// Files the command read (a scene, an image) are never replaced.
bool writeExportFiles(const QString& folder, const std::vector<ExportFile>& files, QString& error,
                      OutputSet names = OutputSet::Snapshot, const QStringList& inputs = {});

QByteArray pngBytes(const QImage& image);

// owner.npy's value at a pixel a question asks about: neither a polygon nor the background.
constexpr int32_t withheldOwner = -2;

} // namespace pipestep
