// SPDX-License-Identifier: MIT
#include "regularfile.h"

#include <QFile>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <locale.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pipestep {

QString systemReason(int error)
{
    // In the C locale's words, as every other message is, whatever the user's locale.
    static const locale_t c = ::newlocale(LC_ALL_MASK, "C", locale_t(0));
    return QString::fromLocal8Bit(c ? ::strerror_l(error, c) : std::strerror(error));
}

bool readRegularFile(const QString& path, qint64 maxBytes, QByteArray& bytes, QString& error,
                     LoadControl* control, int upTo)
{
    // Non-blocking, so that opening a pipe no one writes to returns at once; what it is comes
    // from the open file itself, not from a name that may change in between.
    const QByteArray name = QFile::encodeName(path);
    const int fd = ::open(name.constData(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        const int why = errno;
        error = QStringLiteral("cannot open the file: %1").arg(systemReason(why));
        return false;
    }
    struct stat info {};
    if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
        error = S_ISDIR(info.st_mode)
                    ? QStringLiteral("is a folder, not a file")
                    : QStringLiteral("is not a regular file (a device, a pipe or a socket), so "
                                     "it is not read");
        ::close(fd);
        return false;
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    QByteArray read;
    if (info.st_size > maxBytes) {
        error = QStringLiteral("the file is %1 bytes, more than the %2 it may be")
                    .arg(static_cast<qint64>(info.st_size))
                    .arg(maxBytes);
        ::close(fd);
        return false;
    }
    read.reserve(static_cast<qsizetype>(info.st_size));
    char chunk[65536];
    while (true) {
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            error = QStringLiteral("cannot read the file: %1").arg(systemReason(errno));
            ::close(fd);
            return false;
        }
        if (n == 0)
            break;
        if (!carryOn(control, 0, upTo, static_cast<size_t>(read.size()),
                     static_cast<size_t>(std::max<off_t>(info.st_size, 1)))) {
            error = QStringLiteral("cancelled");
            ::close(fd);
            return false;
        }
        if (read.size() + n > maxBytes) {
            error = QStringLiteral("the file is more than the %1 bytes it may be").arg(maxBytes);
            ::close(fd);
            return false;
        }
        read.append(chunk, static_cast<qsizetype>(n));
    }
    ::close(fd);
    bytes = std::move(read);
    return true;
}

} // namespace pipestep
