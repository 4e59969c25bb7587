// SPDX-License-Identifier: MIT
#pragma once

#include "outputnames.h"

#include <QString>
#include <QStringList>

namespace pipestep {

// Where a folder's update keeps its staging, what it moves aside and its journal: beside the
// folder (".NAME.pipestep-new", ...), so that a finished folder holds only its files; inside it
// (".pipestep-new", ...) where the folder's parent takes no files of ours (a home folder's
// parent, a mount point).
struct FolderPlaces {
    QString folder, staging, aside, journal;
    static FolderPlaces beside(const QString& folder);
    static FolderPlaces inside(const QString& folder);
};

// The plan of a commit, on the disk before anything in the folder moves: the next update of the
// folder finds it and finishes the commit of a run that was stopped half way.
struct FolderJournal {
    OutputSet set = OutputSet::Snapshot;
    QStringList written; // staged, to move in
    QStringList retired; // PipeStep's earlier files, to go
};

// Written whole (beside its place first) and on the disk when it returns true.
bool writeJournal(const FolderPlaces& places, const FolderJournal& journal, int& why);
// The journal there, if any: only the names of its set are taken.
bool readJournal(const FolderPlaces& places, FolderJournal& journal);
// Whether an interrupted commit's journal is beside or inside the folder.
bool hasJournal(const QString& folder);

// What applying a journal moved, to put it back.
struct JournalMoves {
    QStringList placed, movedAside, madeFolders;
};

// Moves each replaced and retired file aside and each new one in, skipping what is done
// already: the same whether for the first time or again after a stop. On a failure, `failed`
// names the file and `why` the system's reason.
bool applyJournal(const FolderPlaces& places, const FolderJournal& journal, JournalMoves& moves,
                  QString& failed, int& why);
// Puts back what applyJournal moved (a failure other than a stop).
bool undoJournal(const FolderPlaces& places, const JournalMoves& moves);
// Once the commit is whole: what was moved aside goes, then the staging, then the journal.
void finishJournal(const FolderPlaces& places);

// At the start of an update (the folder locked): finishes the commit a stopped run left, and
// removes any staging without a journal. False when a journal's commit cannot be finished.
bool recoverFolder(const QString& folder, QString& error);

} // namespace pipestep
