// SPDX-License-Identifier: MIT
#include "pathkind.h"

#include "regularfile.h"

#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pipestep {

QByteArray nativePath(const QString& path)
{
    return QFile::encodeName(path);
}

PathKind pathKindAt(const QString& path)
{
    struct stat info {};
    if (::lstat(nativePath(path).constData(), &info) != 0)
        return PathKind::Nothing;
    if (S_ISLNK(info.st_mode))
        return PathKind::Link;
    if (S_ISDIR(info.st_mode))
        return PathKind::Folder;
    return S_ISREG(info.st_mode) ? PathKind::File : PathKind::Other;
}

QString pathKindText(PathKind kind)
{
    switch (kind) {
    case PathKind::Nothing:
        return QStringLiteral("nothing");
    case PathKind::File:
        return QStringLiteral("a file");
    case PathKind::Folder:
        return QStringLiteral("a folder");
    case PathKind::Link:
        return QStringLiteral("a link");
    case PathKind::Other:
        break;
    }
    return QStringLiteral("a device, a pipe or a socket");
}

bool isPlainPath(const QString& path)
{
    if (path.isEmpty() || path.startsWith('/'))
        return false;
    for (const QString& part : path.split('/'))
        if (part.isEmpty() || part == "." || part == "..")
            return false;
    return true;
}

bool makeFoldersFor(const QString& root, const QString& path, QStringList& made)
{
    const QStringList parts = path.split('/');
    QString at = root;
    for (int i = 0; i + 1 < parts.size(); ++i) {
        at += '/' + parts[i];
        const PathKind kind = pathKindAt(at);
        if (kind == PathKind::Folder)
            continue;
        if (kind != PathKind::Nothing || ::mkdir(nativePath(at).constData(), 0777) != 0)
            return false;
        made << at;
    }
    return true;
}

bool makeFolderPath(const QString& folder, QString& error)
{
    const QString absolute = QFileInfo(folder).absoluteFilePath();
    QString at;
    for (const QString& part : absolute.split('/', Qt::SkipEmptyParts)) {
        at += '/' + part;
        if (QFileInfo(at).isDir())
            continue;
        if (::mkdir(nativePath(at).constData(), 0777) != 0 && errno != EEXIST) {
            error =
                QStringLiteral("%1: cannot create the folder: %2").arg(folder, systemReason(errno));
            return false;
        }
    }
    return true;
}

bool removeWithoutFollowing(const QString& path)
{
    const PathKind kind = pathKindAt(path);
    if (kind == PathKind::Nothing)
        return true;
    if (kind != PathKind::Folder)
        return ::unlink(nativePath(path).constData()) == 0;
    bool removed = true;
    if (DIR* dir = ::opendir(nativePath(path).constData())) {
        while (const dirent* entry = ::readdir(dir)) {
            const QString name = QFile::decodeName(entry->d_name);
            if (name != "." && name != "..")
                removed = removeWithoutFollowing(path + '/' + name) && removed;
        }
        ::closedir(dir);
    }
    return ::rmdir(nativePath(path).constData()) == 0 && removed;
}

FileIdentity fileIdentity(const QString& path, bool followLinks)
{
    struct stat info {};
    const QByteArray name = nativePath(path);
    if ((followLinks ? ::stat(name.constData(), &info) : ::lstat(name.constData(), &info)) != 0)
        return {};
    return {info.st_dev, info.st_ino};
}

void syncFolder(const QString& folder)
{
    const int fd = ::open(nativePath(folder).constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

} // namespace pipestep
