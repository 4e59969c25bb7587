// SPDX-License-Identifier: MIT
#include "folderupdate.h"

#include "regularfile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <cstdlib>
#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pipestep {

namespace {

QByteArray native(const QString& path)
{
    return QFile::encodeName(path);
}

// What stands at a path, without following a link there.
enum class Kind { Nothing, File, Folder, Link, Other };
Kind kindAt(const QString& path)
{
    struct stat info {};
    if (::lstat(native(path).constData(), &info) != 0)
        return Kind::Nothing;
    if (S_ISLNK(info.st_mode))
        return Kind::Link;
    if (S_ISDIR(info.st_mode))
        return Kind::Folder;
    return S_ISREG(info.st_mode) ? Kind::File : Kind::Other;
}

bool writePieces(const QString& path, const WritePieces& pieces, int& why)
{
    const int fd = ::open(native(path).constData(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        why = errno;
        return false;
    }
    const WriteSink sink = [&](const char* data, size_t size) {
        size_t done = 0;
        while (done < size) {
            const ssize_t n = ::write(fd, data + done, size - done);
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0) {
                why = n < 0 ? errno : ENOSPC;
                return false;
            }
            done += static_cast<size_t>(n);
        }
        return true;
    };
    if (!pieces(sink)) {
        if (why == 0)
            why = EIO;
        ::close(fd);
        return false;
    }
    // On disk before it is moved into place: a full disk or a failing one shows here.
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        why = errno;
        return false;
    }
    return true;
}

bool moveTo(const QString& from, const QString& to)
{
    return ::rename(native(from).constData(), native(to).constData()) == 0;
}

// The folders inside `root` that `path` needs, made as needed; the ones made are added to
// `made`. Fails on a link or a file in the way.
bool makeFolders(const QString& root, const QString& path, QStringList& made, QString& inTheWay)
{
    const QStringList parts = path.split('/');
    QString at = root;
    for (int i = 0; i + 1 < parts.size(); ++i) {
        at += '/' + parts[i];
        const Kind kind = kindAt(at);
        if (kind == Kind::Folder)
            continue;
        if (kind != Kind::Nothing || ::mkdir(native(at).constData(), 0777) != 0) {
            inTheWay = at;
            return false;
        }
        made << at;
    }
    return true;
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

} // namespace

bool removeWithoutFollowing(const QString& path)
{
    const Kind kind = kindAt(path);
    if (kind == Kind::Nothing)
        return true;
    if (kind != Kind::Folder)
        return ::unlink(native(path).constData()) == 0;
    bool removed = true;
    if (DIR* dir = ::opendir(native(path).constData())) {
        while (const dirent* entry = ::readdir(dir)) {
            const QString name = QFile::decodeName(entry->d_name);
            if (name != "." && name != "..")
                removed = removeWithoutFollowing(path + '/' + name) && removed;
        }
        ::closedir(dir);
    }
    return ::rmdir(native(path).constData()) == 0 && removed;
}

FolderUpdate::FolderUpdate(QString folder) : m_folder(std::move(folder)) {}

FolderUpdate::~FolderUpdate()
{
    if (!m_committed)
        discard();
}

void FolderUpdate::discard()
{
    if (!m_staging.isEmpty())
        removeWithoutFollowing(m_staging);
    m_staging.clear();
    if (m_madeFolder)
        ::rmdir(native(m_folder).constData()); // only if nothing else came to be in it
    m_madeFolder = false;
}

bool FolderUpdate::begin(QString& error)
{
    if (!m_staging.isEmpty())
        return true;
    const Kind kind = kindAt(m_folder);
    if (kind == Kind::Nothing) {
        if (!QDir().mkpath(m_folder)) {
            error = QStringLiteral("%1: cannot create the folder").arg(m_folder);
            return false;
        }
        m_madeFolder = true;
    } else if (!QFileInfo(m_folder).isDir()) { // a link to a folder is the user's choice
        error = QStringLiteral("%1: cannot create the folder: a file of that name is there")
                    .arg(m_folder);
        return false;
    }
    QByteArray pattern = native(m_folder + "/.pipestep-new-XXXXXX");
    if (!::mkdtemp(pattern.data())) {
        error = QStringLiteral("%1: cannot write: %2").arg(m_folder, systemReason(errno));
        discard();
        return false;
    }
    m_staging = QFile::decodeName(pattern);
    return true;
}

QByteArray collectPieces(const WritePieces& pieces)
{
    QByteArray bytes;
    pieces([&bytes](const char* data, size_t size) {
        bytes.append(data, static_cast<qsizetype>(size));
        return true;
    });
    return bytes;
}

bool FolderUpdate::write(const QString& path, const QByteArray& bytes, QString& error)
{
    return write(
        path,
        [&bytes](const WriteSink& sink) {
            return sink(bytes.constData(), static_cast<size_t>(bytes.size()));
        },
        error);
}

bool FolderUpdate::write(const QString& path, const WritePieces& pieces, QString& error)
{
    if (!isPlainPath(path)) {
        error = QStringLiteral("%1: not a file inside %2").arg(path, m_folder);
        return false;
    }
    if (!begin(error))
        return false;
    QStringList made;
    QString inTheWay;
    int why = 0;
    if (!makeFolders(m_staging, path, made, inTheWay) ||
        !writePieces(m_staging + '/' + path, pieces, why)) {
        error = QStringLiteral("%1/%2: cannot write: %3")
                    .arg(m_folder, path, systemReason(why ? why : errno));
        return false;
    }
    m_written << path;
    return true;
}

void FolderUpdate::retire(const QString& path)
{
    if (isPlainPath(path) && !m_retired.contains(path))
        m_retired << path;
}

bool FolderUpdate::commit(QString& error)
{
    if (m_staging.isEmpty() && !begin(error))
        return false;
    // Every target is checked before anything moves: a folder where a file goes, or a link on
    // the way to one, stops the whole update.
    QStringList targets = m_written;
    for (const QString& path : m_retired)
        if (!targets.contains(path) && kindAt(m_folder + '/' + path) == Kind::File)
            targets << path; // a link or anything else of that name is not PipeStep's
    for (const QString& path : targets) {
        const QStringList parts = path.split('/');
        QString at = m_folder;
        for (int i = 0; i < parts.size(); ++i) {
            at += '/' + parts[i];
            const Kind kind = kindAt(at);
            const bool last = i + 1 == parts.size();
            if (kind == Kind::Link && !last) {
                error = QStringLiteral("%1: cannot write: it is a link, and PipeStep writes only "
                                       "into folders of its own here")
                            .arg(at);
                return false;
            }
            if (kind == Kind::Nothing)
                break;
            if ((last && kind == Kind::Folder) || (!last && kind != Kind::Folder)) {
                error = QStringLiteral("%1: cannot write: a %2 of that name is in the way")
                            .arg(at, kind == Kind::Folder ? QStringLiteral("folder")
                                                          : QStringLiteral("file"));
                return false;
            }
        }
    }

    QByteArray pattern = native(m_folder + "/.pipestep-old-XXXXXX");
    if (!::mkdtemp(pattern.data())) {
        error = QStringLiteral("%1: cannot write: %2").arg(m_folder, systemReason(errno));
        return false;
    }
    const QString aside = QFile::decodeName(pattern);
    QStringList movedAside, placed, madeFolders, asideFolders;
    QString failed;
    int why = 0;
    auto undo = [&] {
        for (const QString& path : placed)
            ::unlink(native(m_folder + '/' + path).constData());
        for (const QString& path : movedAside)
            moveTo(aside + '/' + path, m_folder + '/' + path);
        for (auto it = madeFolders.rbegin(); it != madeFolders.rend(); ++it)
            ::rmdir(native(*it).constData());
        removeWithoutFollowing(aside);
    };
    // What is replaced, or retired, goes aside first.
    for (const QString& path : targets) {
        if (kindAt(m_folder + '/' + path) == Kind::Nothing)
            continue;
        QString inTheWay;
        if (!makeFolders(aside, path, asideFolders, inTheWay) ||
            !moveTo(m_folder + '/' + path, aside + '/' + path)) {
            why = errno;
            failed = path;
            undo();
            error =
                QStringLiteral("%1/%2: cannot write: %3").arg(m_folder, failed, systemReason(why));
            return false;
        }
        movedAside << path;
    }
    // Then the new files come in.
    for (const QString& path : m_written) {
        QString inTheWay;
        if (!makeFolders(m_folder, path, madeFolders, inTheWay) ||
            !moveTo(m_staging + '/' + path, m_folder + '/' + path)) {
            why = errno;
            undo();
            error =
                QStringLiteral("%1/%2: cannot write: %3").arg(m_folder, path, systemReason(why));
            return false;
        }
        placed << path;
    }
    m_committed = true;
    removeWithoutFollowing(aside);
    removeWithoutFollowing(m_staging);
    m_staging.clear();
    return true;
}

} // namespace pipestep
