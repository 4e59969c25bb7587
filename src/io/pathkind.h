// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <sys/types.h>

namespace pipestep {

// What stands at a path, without following a link there.
enum class PathKind { Nothing, File, Folder, Link, Other };
PathKind pathKindAt(const QString& path);

// "a link", "a folder", "a device, a pipe or a socket": for a message.
QString pathKindText(PathKind kind);

QByteArray nativePath(const QString& path);

// A path inside a folder that names no place outside it: "a/b.png", never "/a", "../a" or "a//b".
bool isPlainPath(const QString& path);

// Makes the folders `path` (inside `root`) needs, adding the ones it made to `made`; false when a
// link or a file is in the way.
bool makeFoldersFor(const QString& root, const QString& path, QStringList& made);

// Makes a folder and the ones it is in; `error` says why not, in the system's words.
bool makeFolderPath(const QString& folder, QString& error);

// Removes a file or a folder with everything in it, never following a link (a link is removed,
// not what it points to).
bool removeWithoutFollowing(const QString& path);

// The file system's identity of what a path leads to (links followed), to tell one file from
// another whatever it is called; {0, 0} when there is nothing.
struct FileIdentity {
    dev_t device = 0;
    ino_t inode = 0;
    bool operator==(const FileIdentity&) const = default;
};
FileIdentity fileIdentity(const QString& path, bool followLinks = true);

// Writes a folder's entries to the disk (after files are moved in or out of it).
void syncFolder(const QString& folder);

} // namespace pipestep
