// SPDX-License-Identifier: MIT
#pragma once

// What the pipestep-cli tests share: running it as a script would, on a machine with no
// display, and reading what it wrote.

#include <QByteArray>
#include <QJsonObject>
#include <QList>
#include <QMap>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

namespace clitest {

struct Result {
    int exitCode = -1;
    QString out, err;
};

// pipestep-cli with `arguments`, no display, in `workingDirectory`, under LC_ALL=`locale`.
Result cli(const QStringList& arguments, const QString& workingDirectory = {},
           const QString& locale = {});

QJsonObject json(const QString& path);
QList<QByteArray> lines(const QString& path); // without the empty one after the last LF

// The header of a .npy file written by the CLI, and its data.
QByteArray npyHeader(const QString& path, QByteArray* data = nullptr);

// Every file under a folder, by its path inside it, with its bytes.
QMap<QString, QByteArray> filesUnder(const QString& folder);

const QStringList snapshotNames = {"manifest.json", "matrix.json", "vertices.csv",
                                   "polygons.csv",  "edges.csv",   "depth.npy",
                                   "owner.npy",     "image.png",   "zbuffer.png"};

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& bytes);
QString writeTetras(const QTemporaryDir& dir); // the course's tetrahedra, format A

// For initTestCase: the locale the run expects and a folder to write in, or what is wrong.
QString prepareCliTests(const QTemporaryDir& dir);

} // namespace clitest
