// SPDX-License-Identifier: MIT
#pragma once

#include "pixeldifference.h"

#include <QByteArray>
#include <QImage>
#include <QString>
#include <QStringList>

#include <glm/mat4x4.hpp>

#include <array>
#include <functional>
#include <optional>
#include <vector>

namespace pipestep {

// What two snapshots are compared by: each pixel's owner and 8-bit colour, each polygon's row
// of polygons.csv, and the combined matrix, as `render` wrote them.
struct SnapshotTables {
    QString name; // the folder or scene it came from, for messages
    int width = 0, height = 0;
    std::vector<int32_t> owner; // -1 where nothing is drawn
    QImage image;               // the image, one pixel a pixel
    QStringList columns;        // polygons.csv's header
    std::vector<QStringList> polygons;
    glm::dmat4 combined{1.0}; // in maths form: combined[row][column]
};

// Reads a snapshot's files, given by name ("owner.npy", ...) by `file`, which says what is
// wrong when one is missing. `error` names the file and what is wrong with it.
using SnapshotFile = std::function<std::optional<QByteArray>(const QString& name, QString& error)>;
bool readSnapshotTables(const QString& name, const SnapshotFile& file, SnapshotTables& tables,
                        QString& error);
// The same from a folder `render` wrote.
bool readSnapshotFolder(const QString& folder, SnapshotTables& tables, QString& error);
// The most a file of a snapshot may hold, by its name: what the largest window writes.
qint64 maxSnapshotFileBytes(const QString& name);

// Everything that differs between two snapshots of the same window and polygon count.
// Differences are exact: a colour when its 8-bit value differs, a number when it differs at all.
struct SnapshotDifference {
    std::vector<PixelDifference> pixels; // a pixel a pixel, row by row
    std::array<int64_t, kPixelDifferences> pixelCounts{};
    struct Field {
        int polygon;
        QString field; // polygons.csv's column name
        QString a, b;  // as the files write them, empty where one has no value
    };
    std::vector<Field> fields;
    int polygonsDiffering = 0;
    // Per column: how many polygons differ in it, and by how much at most where both are numbers.
    struct Largest {
        QString field;
        int polygons = 0;
        double most = 0.0;
    };
    std::vector<Largest> largest;
    struct Entry {
        int row, column; // from 0, maths form
        double a, b;
    };
    std::vector<Entry> matrix;

    int64_t pixelsDiffering() const { return total() - pixelCounts[0]; } // all but Same
    int64_t total() const { return static_cast<int64_t>(pixels.size()); }
    bool identical() const
    {
        return pixelsDiffering() == 0 && polygonsDiffering == 0 && matrix.empty();
    }
};

// A and B compared; an error (nothing compared) when their windows or polygon counts differ.
std::optional<QString> compareSnapshots(const SnapshotTables& a, const SnapshotTables& b,
                                        SnapshotDifference& difference);

// diff.png: the pixels that differ coloured by kind over A's image greyed, enlarged by a whole
// factor for a small window, and a legend with each kind's count below.
QImage differenceImage(const SnapshotTables& a, const SnapshotDifference& difference);
// diff.csv: polygon,field,a,b for every value of a polygon that differs.
QByteArray differenceCsv(const SnapshotDifference& difference);
// summary.json: the counts per kind, per field and the matrices' differing entries.
QByteArray differenceSummary(const SnapshotTables& a, const SnapshotTables& b,
                             const SnapshotDifference& difference);

} // namespace pipestep
