// SPDX-License-Identifier: MIT
#include "folderjournal.h"

#include "pathkind.h"
#include "regularfile.h"

#include <QFileInfo>

#include <cerrno>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pipestep {

namespace {

bool moveTo(const QString& from, const QString& to)
{
    return ::rename(nativePath(from).constData(), nativePath(to).constData()) == 0;
}

bool writeAll(int fd, const QByteArray& bytes)
{
    qsizetype done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.constData() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        done += n;
    }
    return true;
}

} // namespace

FolderPlaces FolderPlaces::beside(const QString& folder)
{
    const QFileInfo info(folder);
    const QString start = info.absolutePath() + "/." + info.fileName() + ".pipestep-";
    return {folder, start + "new", start + "old", start + "journal"};
}

FolderPlaces FolderPlaces::inside(const QString& folder)
{
    const QString start = folder + "/.pipestep-";
    return {folder, start + "new", start + "old", start + "journal"};
}

bool writeJournal(const FolderPlaces& places, const FolderJournal& journal, int& why)
{
    QByteArray text = "pipestep-journal 1 " + outputSetName(journal.set).toUtf8() + '\n';
    for (const QString& path : journal.written)
        text += "write " + path.toUtf8() + '\n';
    for (const QString& path : journal.retired)
        text += "retire " + path.toUtf8() + '\n';
    const QString next = places.journal + "-next";
    const int fd = ::open(nativePath(next).constData(),
                          O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) {
        why = errno;
        return false;
    }
    const bool written = writeAll(fd, text) && ::fsync(fd) == 0;
    why = written ? 0 : errno;
    if (::close(fd) != 0 && written)
        why = errno;
    if (why != 0 || !moveTo(next, places.journal)) {
        why = why ? why : errno;
        ::unlink(nativePath(next).constData());
        return false;
    }
    syncFolder(QFileInfo(places.journal).absolutePath());
    return true;
}

bool readJournal(const FolderPlaces& places, FolderJournal& journal)
{
    if (pathKindAt(places.journal) != PathKind::File)
        return false;
    QByteArray bytes;
    QString why;
    if (!readRegularFile(places.journal, 1 << 20, bytes, why))
        return false;
    const QList<QByteArray> lines = bytes.split('\n');
    const QList<QByteArray> head = lines.value(0).split(' ');
    if (head.size() != 3 || head[0] != "pipestep-journal" || head[1] != "1" ||
        !outputSetNamed(QString::fromUtf8(head[2]), journal.set))
        return false;
    journal.written.clear();
    journal.retired.clear();
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const qsizetype space = lines[i].indexOf(' ');
        const QString path = QString::fromUtf8(lines[i].mid(space + 1));
        // A journal names only its set's names: one edited to say "../notes" names nothing.
        if (space < 0 || !isPlainPath(path) || !isOutputName(journal.set, path))
            continue;
        const QByteArray verb = lines[i].left(space);
        if (verb == "write")
            journal.written << path;
        else if (verb == "retire")
            journal.retired << path;
    }
    return true;
}

bool hasJournal(const QString& folder)
{
    return pathKindAt(FolderPlaces::beside(folder).journal) == PathKind::File ||
           pathKindAt(FolderPlaces::inside(folder).journal) == PathKind::File;
}

bool applyJournal(const FolderPlaces& places, const FolderJournal& journal, JournalMoves& moves,
                  QString& failed, int& why)
{
    auto fail = [&](const QString& path) {
        why = errno ? errno : EIO;
        failed = path;
        return false;
    };
    // What is replaced, or retired, goes aside first; the new file comes in after it.
    auto moveAside = [&](const QString& path) {
        const QString target = places.folder + '/' + path;
        if (pathKindAt(target) != PathKind::File ||
            pathKindAt(places.aside + '/' + path) != PathKind::Nothing)
            return true; // nothing there, or moved aside already before a stop
        QStringList made;
        if (pathKindAt(places.aside) == PathKind::Nothing)
            ::mkdir(nativePath(places.aside).constData(), 0777);
        if (!makeFoldersFor(places.aside, path, made) || !moveTo(target, places.aside + '/' + path))
            return fail(path);
        moves.movedAside << path;
        return true;
    };
    for (const QString& path : journal.written) {
        const QString staged = places.staging + '/' + path;
        if (pathKindAt(staged) != PathKind::File)
            continue; // moved in before a stop
        errno = 0;
        if (!moveAside(path))
            return false;
        if (!makeFoldersFor(places.folder, path, moves.madeFolders) ||
            !moveTo(staged, places.folder + '/' + path))
            return fail(path);
        moves.placed << path;
    }
    for (const QString& path : journal.retired)
        if (!journal.written.contains(path) && !moveAside(path))
            return false;
    syncFolder(places.folder);
    return true;
}

bool undoJournal(const FolderPlaces& places, const JournalMoves& moves)
{
    bool undone = true;
    for (const QString& path : moves.placed)
        undone = moveTo(places.folder + '/' + path, places.staging + '/' + path) && undone;
    for (const QString& path : moves.movedAside)
        undone = moveTo(places.aside + '/' + path, places.folder + '/' + path) && undone;
    for (auto it = moves.madeFolders.rbegin(); it != moves.madeFolders.rend(); ++it)
        ::rmdir(nativePath(*it).constData());
    if (undone)
        ::unlink(nativePath(places.journal).constData());
    return undone;
}

void finishJournal(const FolderPlaces& places)
{
    removeWithoutFollowing(places.aside);
    removeWithoutFollowing(places.staging);
    removeWithoutFollowing(places.staging + "-stopping"); // a stop signal's, cut short
    ::unlink(nativePath(places.journal).constData());
    syncFolder(QFileInfo(places.journal).absolutePath());
}

bool recoverFolder(const QString& folder, QString& error)
{
    for (const FolderPlaces& places :
         {FolderPlaces::beside(folder), FolderPlaces::inside(folder)}) {
        ::unlink(nativePath(places.journal + "-next").constData());
        FolderJournal journal;
        if (readJournal(places, journal)) {
            JournalMoves moves;
            QString failed;
            int why = 0;
            if (!applyJournal(places, journal, moves, failed, why)) {
                error = QStringLiteral("%1/%2: cannot finish the write a stopped run left: %3")
                            .arg(folder, failed, systemReason(why));
                return false;
            }
        }
        // A staging without a journal was never committed: the folder holds the earlier files.
        finishJournal(places);
    }
    return true;
}

} // namespace pipestep
