// SPDX-License-Identifier: MIT
// fuzz_snapshot: any bytes as the four files pipestep-cli diff reads of a snapshot, in turn
// owner.npy, image.png, polygons.csv and matrix.json, cut apart at "\n--8<--\n" (a file not
// given is missing). What reads is compared with itself: it must be identical, and nothing may
// crash, hang or read out of bounds.
#include "snapshotdiff.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QList<QByteArray> files;
    const QByteArray cut("\n--8<--\n");
    for (qsizetype from = 0; from <= bytes.size() && files.size() < 4;) {
        const qsizetype at = bytes.indexOf(cut, from);
        files << bytes.mid(from, at < 0 ? -1 : at - from);
        if (at < 0)
            break;
        from = at + cut.size();
    }
    const QStringList names = {"owner.npy", "image.png", "polygons.csv", "matrix.json"};
    pipestep::SnapshotTables tables;
    QString error;
    const bool read = pipestep::readSnapshotTables(
        "fuzz",
        [&](const QString& name, QString& why) -> std::optional<QByteArray> {
            const qsizetype i = names.indexOf(name);
            if (i < files.size())
                return files[i];
            why = name + ": missing";
            return std::nullopt;
        },
        tables, error);
    if (!read) {
        if (error.isEmpty()) // a refusal says why
            std::abort();
        return 0;
    }
    pipestep::SnapshotDifference difference;
    if (pipestep::compareSnapshots(tables, tables, difference) || !difference.identical())
        std::abort();
    pipestep::differenceCsv(difference);
    pipestep::differenceSummary(tables, tables, difference);
    pipestep::differencePicture(tables.image, difference.pixels);
    return 0;
}
