// SPDX-License-Identifier: MIT
#pragma once

#include "folderjournal.h"
#include "outputnames.h"
#include "pathkind.h"
#include "stopsignals.h"
#include "writepieces.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

namespace pipestep {

// Puts a set of files into a folder as one change: afterwards the folder holds the new files, or,
// after any failure, what it held before, never a mix. Only names of the command's own set
// (OutputSet) are written, replaced or deleted; a link, a device or a folder where a file goes
// stops the update, and so does a file that is one of the command's inputs.
//
// The folder is locked while the update lasts (a second writer is refused). Each file is written
// whole to a staging folder beside it first; commit() writes a journal of what it will move, moves
// what it replaces aside, the new files in, and then lets the old ones go. A run stopped half way
// (killed) leaves the journal, and the next update of the folder finishes it first; a stop signal
// removes the staging (cleanUpOnStopSignals).
class FolderUpdate {
public:
    FolderUpdate(QString folder, OutputSet names);
    ~FolderUpdate(); // without a commit, leaves the folder as it was
    FolderUpdate(const FolderUpdate&) = delete;
    FolderUpdate& operator=(const FolderUpdate&) = delete;

    // Writes a file at `path` inside the folder ("image.png", "step-01/image.png") to its
    // staging place now, so the caller need not keep it in memory.
    bool write(const QString& path, const QByteArray& bytes, QString& error);
    // The same for a file too large to hold whole (a million polygons' table): its pieces go
    // to the disk as they are made.
    bool write(const QString& path, const WritePieces& pieces, QString& error);
    // A file an earlier run of PipeStep wrote there: it goes, unless the new set has it. A name
    // outside the command's set is never retired.
    void retire(const QString& path);
    // A file the command reads: if the update would replace or remove it, it is refused.
    void keepInput(const QString& path);
    // Moves the new files into place. `error` names the file and the system's reason.
    bool commit(QString& error);

    const QString& folder() const { return m_folder; }

private:
    bool begin(QString& error);
    bool checkTargets(const QStringList& targets, QString& error) const;
    void discard();

    QString m_folder; // as given, for messages
    OutputSet m_names;
    QString m_resolved; // a link to a folder followed
    FolderPlaces m_places;
    int m_lock = -1; // the folder, open and locked
    std::unique_ptr<StagedForRemoval> m_stagedForRemoval;
    bool m_madeFolder = false;
    bool m_committed = false;
    QStringList m_written;
    QStringList m_retired;
    std::vector<FileIdentity> m_inputs;
};

// A folder's files as one state to read: not while an update holds the folder, nor after one
// was stopped half way (until the next update finishes it). `error` says which, after the name.
class FolderReadLock {
public:
    explicit FolderReadLock(const QString& folder);
    ~FolderReadLock();
    FolderReadLock(const FolderReadLock&) = delete;
    FolderReadLock& operator=(const FolderReadLock&) = delete;
    bool held(QString& error) const;

private:
    int m_fd = -1;
    QString m_error;
};

} // namespace pipestep
