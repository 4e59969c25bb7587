// SPDX-License-Identifier: MIT
#include "snapshotdiff.h"

#include "exportjson.h"
#include "folderupdate.h"
#include "numbertext.h"
#include "regularfile.h"
#include "sceneloader.h"
#include "settings.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pipestep {

namespace {

// owner.npy as npyInt32 writes it: version 1.0, '<i4', C order, shape (height, width).
bool readOwners(const QByteArray& bytes, SnapshotTables& t, QString& error)
{
    if (bytes.size() < 10 || !bytes.startsWith("\x93NUMPY") || bytes[6] != 1) {
        error = QStringLiteral("owner.npy: not a NumPy 1.0 file");
        return false;
    }
    const int headerLength =
        static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
    const QString header = QString::fromLatin1(bytes.mid(10, headerLength));
    static const QRegularExpression shape(
        R"('descr':\s*'<i4',\s*'fortran_order':\s*False,\s*'shape':\s*\((\d+),\s*(\d+)\))");
    const QRegularExpressionMatch m = shape.match(header);
    const qsizetype body = 10 + headerLength;
    if (!m.hasMatch()) {
        error = QStringLiteral("owner.npy: not an array of int32 rows (%1)").arg(header.trimmed());
        return false;
    }
    const long long rows = m.captured(1).toLongLong(), columns = m.captured(2).toLongLong();
    if (rows <= 0 || columns <= 0 || rows > 16384 || columns > 16384 ||
        bytes.size() - body != rows * columns * 4) {
        error = QStringLiteral("owner.npy: its shape (%1, %2) is not what it holds")
                    .arg(rows)
                    .arg(columns);
        return false;
    }
    t.height = static_cast<int>(rows);
    t.width = static_cast<int>(columns);
    t.owner.resize(static_cast<size_t>(rows * columns));
    std::memcpy(t.owner.data(), bytes.constData() + body, t.owner.size() * sizeof(int32_t));
    return true;
}

bool readPolygons(const QByteArray& bytes, SnapshotTables& t, QString& error)
{
    const QList<QByteArray> lines = bytes.split('\n');
    if (lines.isEmpty() || !lines[0].startsWith("polygon,")) {
        error = QStringLiteral("polygons.csv: the first line is not its header");
        return false;
    }
    t.columns = QString::fromUtf8(lines[0]).split(',');
    for (qsizetype i = 1; i < lines.size(); ++i) {
        if (lines[i].isEmpty())
            continue;
        const QStringList row = QString::fromUtf8(lines[i]).split(',');
        if (row.size() != t.columns.size()) {
            error = QStringLiteral("polygons.csv:%1: %2 values, the header has %3")
                        .arg(i + 1)
                        .arg(row.size())
                        .arg(t.columns.size());
            return false;
        }
        t.polygons.push_back(row);
    }
    return true;
}

bool readCombined(const QByteArray& bytes, SnapshotTables& t, QString& error)
{
    const QJsonArray rows = QJsonDocument::fromJson(bytes).object()["combined"].toArray();
    bool ok = rows.size() == 4;
    for (int r = 0; ok && r < 4; ++r) {
        const QJsonArray row = rows[r].toArray();
        ok = row.size() == 4;
        for (int c = 0; ok && c < 4; ++c) {
            ok = row[c].isDouble();
            t.combined[r][c] = row[c].toDouble();
        }
    }
    if (!ok)
        error = QStringLiteral("matrix.json: \"combined\" is not a 4 x 4 matrix (a snapshot "
                               "taken before the Fit step has none)");
    return ok;
}

std::optional<double> number(const QString& text)
{
    const QByteArray bytes = text.toUtf8();
    double value = 0;
    if (bytes.isEmpty() ||
        readNumber(std::string_view(bytes.constData(), bytes.size()), value) != NumberProblem::None)
        return std::nullopt;
    return value;
}

QJsonValue json(double value)
{
    return jsonNumber(value);
}

} // namespace

bool readSnapshotTables(const QString& name, const SnapshotFile& file, SnapshotTables& t,
                        QString& error)
{
    t = SnapshotTables();
    t.name = name;
    std::optional<QByteArray> owners = file("owner.npy", error);
    if (!owners || !readOwners(*owners, t, error))
        return false;
    std::optional<QByteArray> png = file("image.png", error);
    if (!png)
        return false;
    t.image = QImage::fromData(*png, "PNG").convertToFormat(QImage::Format_RGB32);
    if (t.image.width() != t.width || t.image.height() != t.height) {
        error = QStringLiteral("image.png: %1 x %2, owner.npy says %3 x %4")
                    .arg(t.image.width())
                    .arg(t.image.height())
                    .arg(t.width)
                    .arg(t.height);
        return false;
    }
    std::optional<QByteArray> polygons = file("polygons.csv", error);
    if (!polygons || !readPolygons(*polygons, t, error))
        return false;
    std::optional<QByteArray> matrix = file("matrix.json", error);
    return matrix && readCombined(*matrix, t, error);
}

qint64 maxSnapshotFileBytes(const QString& name)
{
    // As large as the largest window's files can be: 4 bytes a pixel and a header, a PNG never
    // larger than its pixels uncompressed, a row of text per polygon.
    const qint64 pixels = maxWindowPixels;
    if (name.endsWith(".npy"))
        return pixels * 4 + 4096;
    if (name.endsWith(".png"))
        return pixels * 4 + (64 << 20);
    if (name.endsWith(".csv"))
        return qint64(maxScenePolygons) * 512;
    return 64 << 20;
}

bool readSnapshotFolder(const QString& folder, SnapshotTables& tables, QString& error)
{
    const QDir dir(folder);
    if (!dir.exists()) {
        error = QStringLiteral("%1: no such folder").arg(folder);
        return false;
    }
    const FolderReadLock lock(folder);
    if (!lock.held(error))
        return false;
    const bool ok = readSnapshotTables(
        folder,
        [&dir](const QString& name, QString& why) -> std::optional<QByteArray> {
            QByteArray bytes;
            QString reason;
            if (!readRegularFile(dir.filePath(name), maxSnapshotFileBytes(name), bytes, reason)) {
                why = QStringLiteral("%1: %2 (is this a folder pipestep-cli render wrote?)")
                          .arg(name, reason);
                return std::nullopt;
            }
            return bytes;
        },
        tables, error);
    if (!ok)
        error = QDir::toNativeSeparators(dir.path()) + "/" + error;
    return ok;
}

std::optional<QString> compareSnapshots(const SnapshotTables& a, const SnapshotTables& b,
                                        SnapshotDifference& d)
{
    d = SnapshotDifference();
    if (a.width != b.width || a.height != b.height)
        return QStringLiteral("A is %1 x %2 pixels and B %3 x %4: only runs of the same window "
                              "compare pixel by pixel")
            .arg(a.width)
            .arg(a.height)
            .arg(b.width)
            .arg(b.height);
    if (a.polygons.size() != b.polygons.size())
        return QStringLiteral("A has %1 polygons and B %2: only scenes of the same polygon count "
                              "compare polygon by polygon")
            .arg(a.polygons.size())
            .arg(b.polygons.size());

    comparePixels(a.owner.data(), a.image, b.owner.data(), b.image, d.pixels, d.pixelCounts);

    // The columns of either, in A's order then B's own (a shiny run has spec columns).
    QStringList columns = a.columns;
    for (const QString& c : b.columns)
        if (!columns.contains(c))
            columns << c;
    columns.removeAll("polygon");
    for (const QString& c : columns)
        d.largest.push_back({c, 0, 0.0});
    for (size_t p = 0; p < a.polygons.size(); ++p) {
        bool differs = false;
        for (qsizetype c = 0; c < columns.size(); ++c) {
            const qsizetype ia = a.columns.indexOf(columns[c]), ib = b.columns.indexOf(columns[c]);
            const QString va = ia >= 0 ? a.polygons[p][ia] : QString();
            const QString vb = ib >= 0 ? b.polygons[p][ib] : QString();
            if (va == vb)
                continue;
            const std::optional<double> na = number(va), nb = number(vb);
            if (na && nb && *na == *nb) // "1" and "1.0" are one number
                continue;
            differs = true;
            d.fields.push_back({static_cast<int>(p), columns[c], va, vb});
            SnapshotDifference::Largest& most = d.largest[c];
            ++most.polygons;
            if (na && nb)
                most.most = std::max(most.most, std::abs(*na - *nb));
        }
        d.polygonsDiffering += differs;
    }
    std::erase_if(d.largest, [](const auto& l) { return l.polygons == 0; });

    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            if (a.combined[r][c] != b.combined[r][c])
                d.matrix.push_back({r, c, a.combined[r][c], b.combined[r][c]});
    return std::nullopt;
}

QImage differenceImage(const SnapshotTables& a, const SnapshotDifference& d)
{
    // A small window is enlarged by a whole factor, as zbuffer.png is, to about 600 pixels.
    const int factor = std::max(1, 600 / std::max(a.width, a.height));
    const int width = a.width * factor, height = a.height * factor;
    const QImage picture = differencePicture(a.image, d.pixels);
    const int line = 22, legendHeight = line * (kPixelDifferences - 1) + 12;
    QImage image(std::max(width, 360), height + legendHeight, QImage::Format_RGB32);
    image.fill(qRgb(255, 255, 255));
    QPainter painter(&image);
    painter.drawImage(QRect(0, 0, width, height), picture);
    QFont font = painter.font();
    font.setPixelSize(14);
    painter.setFont(font);
    for (int k = 1; k < kPixelDifferences; ++k) {
        const auto kind = static_cast<PixelDifference>(k);
        const int top = height + 6 + (k - 1) * line;
        painter.fillRect(QRect(8, top + 3, 14, 14), QColor(pixelDifferenceColour(kind)));
        painter.drawRect(QRect(8, top + 3, 14, 14));
        painter.setPen(Qt::black);
        painter.drawText(QRect(30, top, image.width() - 36, line), Qt::AlignVCenter,
                         QStringLiteral("%1: %2 pixels")
                             .arg(QString::fromLatin1(pixelDifferenceName(kind)))
                             .arg(d.pixelCounts[k]));
    }
    return image;
}

QByteArray differenceCsv(const SnapshotDifference& d)
{
    QByteArray csv("polygon,field,a,b\n");
    for (const SnapshotDifference::Field& f : d.fields)
        csv += QByteArray::number(f.polygon) + ',' + f.field.toUtf8() + ',' + f.a.toUtf8() + ',' +
               f.b.toUtf8() + '\n';
    return csv;
}

QByteArray differenceSummary(const SnapshotTables& a, const SnapshotTables& b,
                             const SnapshotDifference& d)
{
    QJsonObject pixels{{"total", static_cast<qint64>(d.total())},
                       {"differ", static_cast<qint64>(d.pixelsDiffering())}};
    for (int k = 1; k < kPixelDifferences; ++k)
        pixels[pixelDifferenceKey(static_cast<PixelDifference>(k))] =
            static_cast<qint64>(d.pixelCounts[k]);
    QJsonObject fields;
    for (const SnapshotDifference::Largest& l : d.largest) {
        QJsonObject field{{"polygons", l.polygons}};
        field["largest_difference"] = l.most > 0 ? QJsonValue(json(l.most)) : QJsonValue();
        fields[l.field] = field;
    }
    QJsonArray entries;
    for (const SnapshotDifference::Entry& e : d.matrix)
        entries.append(QJsonObject{
            {"row", e.row + 1}, {"column", e.column + 1}, {"a", json(e.a)}, {"b", json(e.b)}});
    const QJsonObject summary{
        {"a", a.name},
        {"b", b.name},
        {"identical", d.identical()},
        {"window", QJsonArray{a.width, a.height}},
        {"pixels", pixels},
        {"polygons", QJsonObject{{"total", static_cast<qint64>(a.polygons.size())},
                                 {"differ", d.polygonsDiffering},
                                 {"fields", fields}}},
        {"matrices_differ", !d.matrix.empty()},
        {"combined_entries", entries},
        {"convention", "pixels differ when their owner or 8-bit colour does; a polygon's value "
                       "when it differs at all; largest_difference is |a - b| at most, null "
                       "where a value is not a number (a status, one side empty)"}};
    return QJsonDocument(summary).toJson();
}

} // namespace pipestep
