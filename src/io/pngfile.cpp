// SPDX-License-Identifier: MIT
#include "pngfile.h"

#include "regularfile.h"
#include "snapshotdiff.h"

namespace pipestep {

bool looksLikePng(const QByteArray& bytes)
{
    return bytes.startsWith("\x89PNG\r\n\x1a\n");
}

QString otherImageKind(const QByteArray& bytes)
{
    if (bytes.startsWith("GIF87a") || bytes.startsWith("GIF89a"))
        return QStringLiteral("a GIF image");
    if (bytes.startsWith("\xFF\xD8\xFF"))
        return QStringLiteral("a JPEG image");
    if (bytes.startsWith("BM"))
        return QStringLiteral("a BMP image");
    if (bytes.startsWith("RIFF") && bytes.mid(8, 4) == "WEBP")
        return QStringLiteral("a WebP image");
    if (bytes.startsWith("P6") || bytes.startsWith("P3"))
        return QStringLiteral("a PPM image");
    return {};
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
        const QString kind = otherImageKind(bytes);
        error = kind.isEmpty() ? QStringLiteral("%1: is not a PNG image").arg(path)
                               : QStringLiteral("%1: is not a PNG image but %2: save your "
                                                "image as PNG")
                                     .arg(path, kind);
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
