// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>
#include <QImage>
#include <QString>

namespace pipestep {

// Whether the bytes begin as every PNG file does.
bool looksLikePng(const QByteArray& bytes);
// What other picture the bytes are, by how they begin: "a GIF image", "a JPEG image"; "" when
// none that PipeStep knows.
QString otherImageKind(const QByteArray& bytes);

// A PNG image from a file, read as every file PipeStep reads (a regular file, its size
// bounded). `error` says why not, after the file's name: "is not a PNG image", "cannot be read
// as a PNG image (its data is damaged)".
bool readPngFile(const QString& path, QImage& image, QString& error);

} // namespace pipestep
