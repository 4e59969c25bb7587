// SPDX-License-Identifier: MIT
#include "studentfiles.h"

#include "regularfile.h"
#include "snapshotdiff.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

#include <cstring>

namespace pipestep {

std::optional<double> StudentTable::number(const Row& row, const QString& name) const
{
    const int column = at.value(name, -1);
    if (column < 0 || column >= row.cells.size())
        return std::nullopt;
    bool ok = false;
    const double value = row.cells[column].toDouble(&ok); // the C locale's '.', always
    if (!ok)
        return std::nullopt;
    return value;
}

QString StudentTable::text(const Row& row, const QString& name) const
{
    const int column = at.value(name, -1);
    return column >= 0 && column < row.cells.size() ? row.cells[column] : QString();
}

namespace {

// A file read whole, at most what a snapshot's file of that name may hold.
bool readWhole(const QString& path, QByteArray& bytes, QString& error)
{
    if (readRegularFile(path, maxSnapshotFileBytes(QFileInfo(path).fileName()), bytes, error))
        return true;
    error = path + ": " + error;
    return false;
}

} // namespace

bool parseStudentTable(const QString& path, const QByteArray& bytes, StudentTable& table,
                       QString& error)
{
    table.file = path;
    const QList<QByteArray> lines = bytes.split('\n');
    bool header = true;
    for (int i = 0; i < lines.size(); ++i) {
        const QString line = QString::fromUtf8(lines[i]).trimmed(); // CRLF too
        if (line.isEmpty())
            continue;
        QStringList cells = line.split(',');
        for (QString& c : cells)
            c = c.trimmed();
        if (header) {
            for (int k = 0; k < cells.size(); ++k)
                table.at.insert(cells[k].toLower(), k);
            header = false;
            continue;
        }
        table.rows.push_back({i + 1, cells});
    }
    if (header) {
        error = path + ": empty: the first line is the header (polygon,status,...)";
        return false;
    }
    if (!table.has("polygon")) {
        error = path + ":1: no column 'polygon' in the header: the first line names the columns";
        return false;
    }
    return true;
}

// NumPy's header: {'descr': '<f4', 'fortran_order': False, 'shape': (H, W), }
bool parseStudentDepth(const QString& path, const QByteArray& bytes, StudentDepth& depth,
                       QString& error)
{
    depth.file = path;
    auto refuse = [&](const QString& why) {
        error = path + ": " + why;
        return false;
    };
    if (bytes.size() < 10 || !bytes.startsWith("\x93NUMPY"))
        return refuse("not a NumPy .npy file (it does not start with \\x93NUMPY)");
    const int major = static_cast<unsigned char>(bytes[6]);
    qsizetype headerLength = 0, start = 0;
    if (major == 1) {
        headerLength =
            static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
        start = 10;
    } else if (major == 2 || major == 3) {
        if (bytes.size() < 12)
            return refuse("its header is cut short");
        for (int k = 3; k >= 0; --k)
            headerLength = (headerLength << 8) | static_cast<unsigned char>(bytes[8 + k]);
        start = 12;
    } else
        return refuse(QStringLiteral("NumPy format version %1, not 1, 2 or 3").arg(major));
    if (start + headerLength > bytes.size())
        return refuse("its header is cut short");
    const QString header = QString::fromLatin1(bytes.mid(start, headerLength));
    const QRegularExpressionMatch descr =
        QRegularExpression(QStringLiteral("'descr'\\s*:\\s*'([<>=|])f([48])'")).match(header);
    if (!descr.hasMatch())
        return refuse("its values are not floats ('descr' '<f4' or '<f8'): " + header.trimmed());
    if (QRegularExpression(QStringLiteral("'fortran_order'\\s*:\\s*True")).match(header).hasMatch())
        return refuse("written in Fortran order: write it row by row, a[y][x]");
    const QRegularExpressionMatch shape =
        QRegularExpression(
            QStringLiteral("'shape'\\s*:\\s*\\(\\s*(\\d+)\\s*,\\s*(\\d+)\\s*,?\\s*\\)"))
            .match(header);
    if (!shape.hasMatch())
        return refuse("its shape is not (height, width): " + header.trimmed());
    const qint64 height = shape.captured(1).toLongLong(), width = shape.captured(2).toLongLong();
    const int size = descr.captured(2).toInt();
    const bool big = descr.captured(1) == QLatin1String(">");
    if (height > 1 << 15 || width > 1 << 15)
        return refuse(
            QStringLiteral("%1 x %2 values: larger than any window").arg(width).arg(height));
    const qsizetype data = start + headerLength;
    if (bytes.size() - data != height * width * size)
        return refuse(QStringLiteral("%1 bytes of values where a %2 x %3 array of %4-byte floats "
                                     "has %5")
                          .arg(bytes.size() - data)
                          .arg(width)
                          .arg(height)
                          .arg(size)
                          .arg(height * width * size));
    depth.width = static_cast<int>(width);
    depth.height = static_cast<int>(height);
    depth.values.resize(static_cast<size_t>(width * height));
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.constData() + data);
    for (size_t i = 0; i < depth.values.size(); ++i, p += size) {
        unsigned char b[8];
        for (int k = 0; k < size; ++k)
            b[k] = big ? p[size - 1 - k] : p[k]; // this machine is little-endian, as x86 and ARM
        if (size == 4) {
            float f;
            std::memcpy(&f, b, 4);
            depth.values[i] = f;
        } else
            std::memcpy(&depth.values[i], b, 8);
    }
    return true;
}

bool isStudentFolder(const QString& folder)
{
    return QFileInfo(folder).isDir() &&
           !QFileInfo::exists(QDir(folder).filePath(QStringLiteral("manifest.json")));
}

bool readStudentFiles(const QString& folder, StudentFiles& files, QString& error)
{
    const QDir dir(folder);
    files.folder = folder;
    auto there = [&](const char* name) { return QFileInfo::exists(dir.filePath(name)); };
    QByteArray bytes;
    auto table = [&](const char* name, std::optional<StudentTable>& into) {
        return !there(name) ||
               (readWhole(dir.filePath(name), bytes, error) &&
                parseStudentTable(dir.filePath(name), bytes, into.emplace(), error));
    };
    if (!table("polygons.csv", files.polygons) || !table("edges.csv", files.edges))
        return false;
    if (there("depth.npy") &&
        (!readWhole(dir.filePath("depth.npy"), bytes, error) ||
         !parseStudentDepth(dir.filePath("depth.npy"), bytes, files.depth.emplace(), error)))
        return false;
    if (there("image.png"))
        files.image = dir.filePath("image.png");
    if (files.empty()) {
        error = folder + ": none of polygons.csv, edges.csv, depth.npy or image.png is there (a "
                         "folder of your renderer's numbers; see the README's \"Your renderer "
                         "stage by stage\")";
        return false;
    }
    return true;
}

} // namespace pipestep
