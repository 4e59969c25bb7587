// SPDX-License-Identifier: MIT
#include "folderupdate.h"

#include "regularfile.h"

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cerrno>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pipestep {

namespace {

bool writePieces(const QString& path, const WritePieces& pieces, int& why)
{
    const int fd =
        ::open(nativePath(path).constData(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        why = errno;
        return false;
    }
    const bool written = writePiecesTo(fd, pieces, why);
    if (!written && why == 0)
        why = EIO;
    if (::close(fd) != 0 && written) {
        why = errno;
        return false;
    }
    return written;
}

dev_t deviceOf(const QString& path)
{
    struct stat info {};
    return ::stat(nativePath(path).constData(), &info) == 0 ? info.st_dev : 0;
}

} // namespace

bool writePiecesTo(int fd, const WritePieces& pieces, int& why)
{
    why = 0;
    const WriteSink sink = [&](const char* data, size_t size) {
        size_t done = 0;
        while (done < size) {
            const ssize_t n = ::write(fd, data + done, size - done);
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0) {
                why = n < 0 ? errno : ENOSPC; // EFBIG past `ulimit -f`, SIGXFSZ ignored
                return false;
            }
            done += static_cast<size_t>(n);
        }
        return true;
    };
    if (!pieces(sink))
        return false; // `why` 0: the pieces failed for a reason of their own

    // On disk before it is moved into place: a full disk or a failing one shows here.
    if (::fsync(fd) != 0) {
        why = errno;
        return false;
    }
    return true;
}

FolderUpdate::FolderUpdate(QString folder, OutputSet names)
    : m_folder(std::move(folder)), m_names(names)
{
}

FolderUpdate::~FolderUpdate()
{
    if (!m_committed)
        discard();
    if (m_lock >= 0)
        ::close(m_lock); // and with it the lock
}

void FolderUpdate::discard()
{
    if (!m_places.staging.isEmpty())
        removeWithoutFollowing(m_places.staging);
    m_stagedForRemoval.reset();
    if (m_madeFolder)
        ::rmdir(nativePath(m_resolved).constData()); // only if nothing else came to be in it
    m_madeFolder = false;
}

bool FolderUpdate::begin(QString& error)
{
    if (m_lock >= 0)
        return true;
    if (m_folder.isEmpty()) {
        error = QStringLiteral("no folder given");
        return false;
    }
    const PathKind kind = pathKindAt(m_folder);
    if (kind == PathKind::Nothing) {
        if (!makeFolderPath(m_folder, error))
            return false;
        m_madeFolder = true;
    } else if (!QFileInfo(m_folder).isDir()) { // a link to a folder is the user's choice
        error = kind == PathKind::Link
                    ? QStringLiteral("%1: cannot write: it is a link, and it leads to no folder")
                          .arg(m_folder)
                    : QStringLiteral("%1: cannot write: %2 of that name is there, not a folder")
                          .arg(m_folder, pathKindText(kind));
        return false;
    }
    m_resolved = QFileInfo(m_folder).canonicalFilePath();
    m_lock = ::open(nativePath(m_resolved).constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (m_lock < 0) {
        error = QStringLiteral("%1: cannot write: %2").arg(m_folder, systemReason(errno));
        discard();
        return false;
    }
    if (::flock(m_lock, LOCK_EX | LOCK_NB) != 0) {
        error = errno == EWOULDBLOCK
                    ? QStringLiteral("%1: another PipeStep is writing into this folder now: try "
                                     "again once it has finished")
                          .arg(m_folder)
                    : QStringLiteral("%1: cannot lock the folder: %2")
                          .arg(m_folder, systemReason(errno));
        ::close(m_lock);
        m_lock = -1;
        // The folder this one made is the other writer's now: removed, it would be gone from
        // under that writer's lock.
        m_madeFolder = false;
        discard();
        return false;
    }
    if (!recoverFolder(m_resolved, error)) {
        discard();
        return false;
    }
    // Beside the folder where its parent takes our files and is on the same disk (a rename
    // moves a file only within one); inside it otherwise.
    const QString parent = QFileInfo(m_resolved).absolutePath();
    m_places = FolderPlaces::beside(m_resolved);
    bool made = parent != m_resolved && deviceOf(parent) == deviceOf(m_resolved) &&
                ::mkdir(nativePath(m_places.staging).constData(), 0777) == 0;
    if (!made) {
        m_places = FolderPlaces::inside(m_resolved);
        made = ::mkdir(nativePath(m_places.staging).constData(), 0777) == 0;
    }
    if (!made) {
        error = QStringLiteral("%1: cannot write: %2").arg(m_folder, systemReason(errno));
        m_places = {};
        discard();
        return false;
    }
    m_stagedForRemoval = std::make_unique<StagedForRemoval>(m_places.staging);
    return true;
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
    if (!isPlainPath(path) || !isOutputName(m_names, path)) {
        error = QStringLiteral("%1: not a file this command writes into %2").arg(path, m_folder);
        return false;
    }
    if (!begin(error))
        return false;
    QStringList made;
    int why = 0;
    if (m_written.contains(path) || !makeFoldersFor(m_places.staging, path, made) ||
        !writePieces(m_places.staging + '/' + path, pieces, why)) {
        error = QStringLiteral("%1/%2: cannot write: %3")
                    .arg(m_folder, path, systemReason(why ? why : errno));
        return false;
    }
    m_written << path;
    return true;
}

void FolderUpdate::retire(const QString& path)
{
    if (isPlainPath(path) && isOutputName(m_names, path) && !m_retired.contains(path))
        m_retired << path;
}

void FolderUpdate::keepInput(const QString& path)
{
    if (const FileIdentity id = fileIdentity(path); id != FileIdentity())
        m_inputs.push_back(id);
}

bool FolderUpdate::checkTargets(const QStringList& targets, QString& error) const
{
    for (const QString& path : targets) {
        const QStringList parts = path.split('/');
        QString at = m_resolved;
        for (int i = 0; i < parts.size(); ++i) {
            at += '/' + parts[i];
            const QString shown = m_folder + '/' + parts.mid(0, i + 1).join('/');
            const PathKind kind = pathKindAt(at);
            const bool last = i + 1 == parts.size();
            if (kind == PathKind::Nothing)
                break;
            if (kind == PathKind::Link) {
                error = QStringLiteral("%1: cannot write: it is a link, and PipeStep replaces "
                                       "no link nor writes through one: remove it or write "
                                       "elsewhere")
                            .arg(shown);
                return false;
            }
            if ((last && kind != PathKind::File) || (!last && kind != PathKind::Folder)) {
                error = QStringLiteral("%1: cannot write: %2 of that name is in the way")
                            .arg(shown, pathKindText(kind));
                return false;
            }
            if (last && std::find(m_inputs.begin(), m_inputs.end(), fileIdentity(at, false)) !=
                            m_inputs.end()) {
                error = QStringLiteral("%1: cannot write: it is one of this command's inputs: "
                                       "write the output elsewhere")
                            .arg(shown);
                return false;
            }
        }
    }
    return true;
}

bool FolderUpdate::commit(QString& error)
{
    if (!begin(error))
        return false;
    FolderJournal journal{m_names, m_written, {}};
    QStringList targets = m_written;
    for (const QString& path : m_retired)
        if (!m_written.contains(path) && pathKindAt(m_resolved + '/' + path) == PathKind::File) {
            journal.retired << path;
            targets << path; // a link or anything else of that name is not PipeStep's
        }
    // Every target is checked before anything moves.
    if (!checkTargets(targets, error))
        return false;

    const StopSignalsWait wait; // a stop signal now waits until the files are in place
    syncFolder(m_places.staging);
    int why = 0;
    if (!writeJournal(m_places, journal, why)) {
        error = QStringLiteral("%1: cannot write: %2").arg(m_folder, systemReason(why));
        return false;
    }
    JournalMoves moves;
    QString failed;
    if (!applyJournal(m_places, journal, moves, failed, why)) {
        // Put back as it was; where even that fails, the journal stays, and the next update
        // of the folder finishes this one.
        error = QStringLiteral("%1/%2: cannot write: %3").arg(m_folder, failed, systemReason(why));
        if (!undoJournal(m_places, moves)) {
            error += QStringLiteral("; the next write into the folder finishes this one");
            m_committed = true; // its staging is the journal's to finish, not to remove
            m_stagedForRemoval.reset();
        }
        return false;
    }
    finishJournal(m_places);
    m_committed = true;
    m_stagedForRemoval.reset();
    ::close(m_lock); // the next writer may come
    m_lock = -1;
    return true;
}

FolderReadLock::FolderReadLock(const QString& folder)
{
    const QString resolved = QFileInfo(folder).canonicalFilePath();
    if (resolved.isEmpty())
        return; // nothing there: the reader says so
    m_fd = ::open(nativePath(resolved).constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (m_fd < 0)
        return;
    if (::flock(m_fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK)
        m_error = QStringLiteral("%1: another PipeStep is writing into this folder now: try "
                                 "again once it has finished")
                      .arg(folder);
    else if (hasJournal(resolved))
        m_error = QStringLiteral("%1: a write into this folder was stopped half way: the next "
                                 "write into it (render, the window's export) finishes it")
                      .arg(folder);
}

FolderReadLock::~FolderReadLock()
{
    if (m_fd >= 0)
        ::close(m_fd);
}

bool FolderReadLock::held(QString& error) const
{
    if (m_error.isEmpty())
        return true;
    error = m_error;
    return false;
}

} // namespace pipestep
