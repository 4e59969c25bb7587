// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>
#include <QHash>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace pipestep {

// A table a student's renderer wrote, as comma-separated values with a header line: each row
// with the line it came from, so that a finding can name "polygons.csv:14".
struct StudentTable {
    QString file;           // its path, for messages
    QHash<QString, int> at; // column name -> index
    struct Row {
        int line = 0;
        QStringList cells;
    };
    std::vector<Row> rows;
    // The cell of column `name` as a number, when the row has one there ("", "?" and words
    // are none).
    std::optional<double> number(const Row& row, const QString& name) const;
    QString text(const Row& row, const QString& name) const;
    bool has(const QString& name) const { return at.contains(name); }
};

// depth.npy: a float array of shape (height, width), as NumPy writes it (little- or big-endian,
// 4 or 8 bytes a value).
struct StudentDepth {
    QString file;
    int width = 0, height = 0;
    std::vector<double> values; // y * width + x
};

// The numbers a student's renderer wrote into a folder of its own (not a PipeStep snapshot):
// any of polygons.csv, edges.csv, depth.npy and image.png; the formats are the README's.
struct StudentFiles {
    QString folder;
    std::optional<StudentTable> polygons, edges;
    std::optional<StudentDepth> depth;
    QString image; // image.png's path when it is there
    bool empty() const { return !polygons && !edges && !depth && image.isEmpty(); }
};

// The same from a file's bytes (`path` for messages): false, with the line and what is wrong.
bool parseStudentTable(const QString& path, const QByteArray& bytes, StudentTable& table,
                       QString& error);
bool parseStudentDepth(const QString& path, const QByteArray& bytes, StudentDepth& depth,
                       QString& error);

// Whether `folder` is a student's: a folder without PipeStep's manifest.json.
bool isStudentFolder(const QString& folder);
// Reads what is there; false, with the file, its line and what is wrong in `error`, when a
// file is there but cannot be read, or none of the four is.
bool readStudentFiles(const QString& folder, StudentFiles& files, QString& error);

} // namespace pipestep
