// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstddef>
#include <functional>

namespace pipestep {

// Where a file's bytes go as it is written, a piece at a time; false when they could not be
// written (the caller stops).
using WriteSink = std::function<bool(const char* data, size_t size)>;
// What writes a file in pieces into a sink; false when the sink said no.
using WritePieces = std::function<bool(const WriteSink& sink)>;
// The pieces made into one array, for a file wanted whole (the clipboard, a test).
QByteArray collectPieces(const WritePieces& pieces);

// Puts a set of files into a folder as one change, so that after any failure the folder holds
// what it held before and never a mix of two snapshots. Each file is written whole beside its
// place first (in a hidden folder inside the target, on the same file system); commit() then
// moves what it replaces aside, moves the new files in, and only then lets the old ones go,
// putting everything back if a step fails. It follows no link out of the folder, and removes
// nothing but what it is told PipeStep wrote there before.
class FolderUpdate {
public:
    explicit FolderUpdate(QString folder);
    ~FolderUpdate(); // without a commit, leaves the folder as it was
    FolderUpdate(const FolderUpdate&) = delete;
    FolderUpdate& operator=(const FolderUpdate&) = delete;

    // Writes a file at `path` inside the folder ("image.png", "step-01/image.png") to its
    // staging place now, so the caller need not keep it in memory.
    bool write(const QString& path, const QByteArray& bytes, QString& error);
    // The same for a file too large to hold whole (a million polygons' table): its pieces go
    // to the disk as they are made.
    bool write(const QString& path, const WritePieces& pieces, QString& error);
    // A file an earlier run of PipeStep wrote there: it goes, unless the new set has it.
    void retire(const QString& path);
    // Moves the new files into place. `error` names the file and the system's reason.
    bool commit(QString& error);

    const QString& folder() const { return m_folder; }

private:
    bool begin(QString& error);
    void discard();

    QString m_folder;
    QString m_staging; // empty until the first write
    bool m_madeFolder = false;
    bool m_committed = false;
    QStringList m_written;
    QStringList m_retired;
};

// Removes a file or a folder with everything in it, never following a link (a link is removed,
// not what it points to).
bool removeWithoutFollowing(const QString& path);

} // namespace pipestep
