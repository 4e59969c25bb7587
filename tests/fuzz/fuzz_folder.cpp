// SPDX-License-Identifier: MIT
// fuzz_folder: a small file system of the fuzzer's making (files, folders, links inside and out,
// pipes; forged manifests and journals, a stopped run's staging), then a command's update of the
// folder and a read of it as a snapshot. Whatever it holds:
// - nothing outside the command's set of names changes (a user's file, a link and what it leads
//   to, a file outside the folder), and a refused update changes nothing at all;
// - a committed update leaves its files whole and nothing of ours beside or inside the folder.
// The bytes: a count of entries, then per entry a name, a kind and its contents; then the set,
// the names to write, and the new files' contents.
#include "folderupdate.h"
#include "outputnames.h"
#include "snapshot.h"
#include "snapshotdiff.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMap>
#include <QTemporaryDir>

#include <cstdint>
#include <cstdlib>
#include <sys/stat.h>
#include <unistd.h>

using namespace pipestep;

namespace {

const char* const names[] = {
    "manifest.json",
    "image.png",
    "depth.npy",
    "polygons.csv",
    "run-a",
    "run-a/image.png",
    "holiday.png",
    "results.csv",
    "frames.json",
    "frame-0001.png",
    "diff.png",
    "summary.json",
    "step-01",
    "step-01/manifest.json",
    "step-01/image.png",
    "step-01/notes.txt",
    "handout.html",
    ".pipestep-new",
    ".pipestep-new/image.png",
    ".pipestep-journal",
    "../.out.pipestep-new",
    "../.out.pipestep-new/image.png",
    "../.out.pipestep-old",
    "../.out.pipestep-journal",
    "../outside.txt",
    "step-02.gif",
};
constexpr int nameCount = sizeof names / sizeof names[0];

struct Bytes {
    const uint8_t* data;
    size_t size;
    size_t at = 0;
    uint8_t next() { return at < size ? data[at++] : 0; }
    QByteArray take(size_t most)
    {
        const size_t n = std::min<size_t>(next() % (most + 1), size - std::min(at, size));
        const QByteArray taken(reinterpret_cast<const char*>(data + at), static_cast<qsizetype>(n));
        at += n;
        return taken;
    }
};

// What stands at each place under `root`: a file's bytes, "dir", "link:TARGET", "special".
QMap<QString, QByteArray> tree(const QString& root, const QString& below = {})
{
    QMap<QString, QByteArray> all;
    const QDir dir(below.isEmpty() ? root : root + '/' + below);
    for (const QString& name :
         dir.entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot)) {
        const QString relative = below.isEmpty() ? name : below + '/' + name;
        const QString path = root + '/' + relative;
        struct stat info {};
        ::lstat(QFile::encodeName(path).constData(), &info);
        if (S_ISLNK(info.st_mode)) {
            all[relative] = "link:" + QFile::encodeName(QFile::symLinkTarget(path));
        } else if (S_ISDIR(info.st_mode)) {
            all[relative] = "dir";
            all.insert(tree(root, relative));
        } else if (S_ISREG(info.st_mode)) {
            QFile file(path);
            file.open(QIODevice::ReadOnly);
            all[relative] = file.readAll();
        } else {
            all[relative] = "special";
        }
    }
    return all;
}

bool ours(const QString& relative)
{
    return relative.startsWith(".out.pipestep-") || relative.startsWith("out/.pipestep-");
}

void make(const QString& root, Bytes& in)
{
    const QString path = root + "/out/" + names[in.next() % nameCount];
    QDir().mkpath(QFileInfo(path).absolutePath());
    switch (in.next() % 5) {
    case 0:
        QDir().mkpath(path);
        break;
    case 1:
        QFile::link(root + "/outside.txt", path);
        break;
    case 2:
        QFile::link(QStringLiteral("nowhere"), path);
        break;
    case 3:
        ::mkfifo(QFile::encodeName(path).constData(), 0644);
        break;
    default: {
        // (Not through a pipe or a device the fuzzer made there: opening one would wait.)
        if (QFileInfo::exists(path) && !QFileInfo(path).isFile())
            break;
        QFile file(path);
        if (file.open(QIODevice::WriteOnly))
            file.write(in.take(200)); // a forged manifest, journal or frames.json as it comes
    }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    QTemporaryDir dir;
    const QString root = dir.path(), out = root + "/out";
    QDir().mkpath(out);
    {
        QFile outside(root + "/outside.txt");
        outside.open(QIODevice::WriteOnly);
        outside.write("outside");
    }
    Bytes in{data, size};
    for (int n = in.next() % 10; n > 0; --n)
        make(root, in);
    const OutputSet sets[] = {OutputSet::Snapshot, OutputSet::Comparison, OutputSet::Frames,
                              OutputSet::Handout};
    const OutputSet set = sets[in.next() % 4];
    std::vector<ExportFile> files;
    for (int n = 1 + in.next() % 4; n > 0; --n) {
        const QString name = names[in.next() % nameCount];
        if (isOutputName(set, name) &&
            std::none_of(files.begin(), files.end(),
                         [&](const ExportFile& f) { return f.name == name; }))
            files.push_back({name, in.take(16)});
    }
    const bool journalled = QFileInfo::exists(root + "/.out.pipestep-journal") ||
                            QFileInfo::exists(out + "/.pipestep-journal");
    const QMap<QString, QByteArray> before = tree(root);

    QString error;
    const bool written = writeExportFiles(out, files, error, set);
    const QMap<QString, QByteArray> after = tree(root);
    // Nothing outside the set changed; without a stopped run to finish, a refusal changed
    // nothing at all.
    for (const auto& [path, bytes] : before.asKeyValueRange()) {
        if (ours(path))
            continue;
        const QString inside = path.startsWith("out/") ? path.mid(4) : QString();
        const bool setName = !inside.isEmpty() && isOutputName(set, inside);
        bool anySet = false; // a stopped run's journal may be of another command
        for (const OutputSet s : sets)
            anySet = anySet || (!inside.isEmpty() && isOutputName(s, inside));
        const bool finished = journalled && anySet;
        if ((!setName && !finished) || (!written && !journalled))
            if (after.value(path, "(gone)") != bytes && bytes != "dir")
                std::abort();
    }
    if (written) {
        for (const ExportFile& f : files)
            if (after.value("out/" + f.name) != f.bytes)
                std::abort();
        // Nothing of ours that it made stays (what the fuzzer put under our names, a folder
        // called .pipestep-journal, is not ours to remove).
        for (const QString& path : after.keys())
            if (ours(path) && !before.contains(path))
                std::abort();
    } else if (error.isEmpty()) {
        std::abort(); // a refusal says why
    }
    // And read as a snapshot: refused with a reason, never stuck on a pipe nor crashed.
    SnapshotTables tables;
    if (!readSnapshotFolder(out, tables, error) && error.isEmpty())
        std::abort();
    return 0;
}
