// SPDX-License-Identifier: MIT
#include "pngfile.h"

#include "regularfile.h"
#include "snapshotdiff.h"

namespace pipestep {

bool looksLikePng(const QByteArray& bytes)
{
    return bytes.startsWith("\x89PNG\r\n\x1a\n");
}

bool readPngFile(const QString& path, QImage& image, QString& error)
{
    QByteArray bytes;
    QString why;
    if (!readRegularFile(path, maxSnapshotFileBytes(QStringLiteral("image.png")), bytes, why)) {
        error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
    if (!looksLikePng(bytes)) {
        error = QStringLiteral("%1: is not a PNG image").arg(path);
        return false;
    }
    image = QImage::fromData(bytes, "PNG");
    if (image.isNull()) {
        error = QStringLiteral("%1: cannot be read as a PNG image (its data is damaged or cut "
                               "short)")
                    .arg(path);
        return false;
    }
    return true;
}

} // namespace pipestep
