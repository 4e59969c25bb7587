// SPDX-License-Identifier: MIT
#include "wholefile.h"

#include "regularfile.h"
#include "stopsignals.h"

#include <QFileInfo>

#include <algorithm>
#include <cerrno>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pipestep {

namespace {

// The staging file, open and locked; -1 when another writer has it or it cannot be made.
int openStaging(const QString& staging, QString& problem)
{
    for (int attempt = 0; attempt < 3; ++attempt) {
        const QByteArray name = nativePath(staging);
        const int fd = ::open(name.constData(), O_WRONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0666);
        if (fd < 0) {
            problem = systemReason(errno);
            return -1;
        }
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            ::close(fd);
            problem = QStringLiteral("another PipeStep is writing this file now: try again once "
                                     "it has finished");
            return -1;
        }
        // Still the file of that name (not one another writer has just moved into place)?
        struct stat opened {
        }, named{};
        if (::fstat(fd, &opened) == 0 && ::lstat(name.constData(), &named) == 0 &&
            opened.st_ino == named.st_ino && opened.st_dev == named.st_dev &&
            S_ISREG(opened.st_mode)) {
            if (::ftruncate(fd, 0) == 0)
                return fd;
            problem = systemReason(errno);
            ::close(fd);
            return -1;
        }
        ::close(fd);
    }
    problem = QStringLiteral("another PipeStep is writing this file now");
    return -1;
}

} // namespace

bool writeWholeFile(const QString& path, const WritePieces& pieces, QString& error,
                    const std::vector<FileIdentity>& inputs)
{
    const PathKind kind = pathKindAt(path);
    if (kind == PathKind::Link) {
        error = QStringLiteral("%1: cannot write: it is a link, and PipeStep replaces no link "
                               "nor writes through one: remove it or write elsewhere")
                    .arg(path);
        return false;
    }
    if (kind != PathKind::Nothing && kind != PathKind::File) {
        error = QStringLiteral("%1: cannot write: %2 of that name is there, not a file")
                    .arg(path, pathKindText(kind));
        return false;
    }
    if (kind == PathKind::File &&
        std::find(inputs.begin(), inputs.end(), fileIdentity(path, false)) != inputs.end()) {
        error = QStringLiteral("%1: cannot write: it is one of this command's inputs: write the "
                               "output elsewhere")
                    .arg(path);
        return false;
    }
    const QFileInfo info(path);
    if (!makeFolderPath(info.absolutePath(), error))
        return false;
    const QString staging = info.absolutePath() + "/." + info.fileName() + ".pipestep-new";
    QString problem;
    const int fd = openStaging(staging, problem);
    if (fd < 0) {
        error = QStringLiteral("%1: cannot write: %2").arg(path, problem);
        return false;
    }
    const StagedForRemoval stagedForRemoval(staging);
    int why = 0;
    bool written = writePiecesTo(fd, pieces, why);
    if (written && ::rename(nativePath(staging).constData(), nativePath(path).constData()) != 0) {
        why = errno;
        written = false;
    }
    if (!written) {
        ::unlink(nativePath(staging).constData());
        if (why != 0) // else the pieces failed for a reason of their own, said in `error`
            error = QStringLiteral("%1: cannot write: %2").arg(path, systemReason(why));
        else if (error.isEmpty())
            error = QStringLiteral("%1: cannot write").arg(path);
    }
    ::close(fd); // after the rename, so that no second writer takes the name in between
    return written;
}

} // namespace pipestep
