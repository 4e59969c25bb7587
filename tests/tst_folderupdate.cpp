// SPDX-License-Identifier: MIT
// A folder's update touches only its own names, whole or not at all: links, devices and pipes in
// the way are refused and kept, a manifest or a journal decides nothing outside the set, a
// second writer is refused, and a commit stopped at any point is finished by the next update.
#include "folderjournal.h"
#include "folderupdate.h"
#include "outputnames.h"
#include "snapshot.h"
#include "wholefile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>
#include <unistd.h>

using namespace pipestep;

namespace {

void put(const QString& path, const QByteArray& bytes)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(file.write(bytes), bytes.size());
}

QByteArray contents(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray("(none)");
}

// Every entry under a folder, hidden ones too, with what it holds ("->target" for a link).
QMap<QString, QByteArray> entries(const QString& folder)
{
    QMap<QString, QByteArray> all;
    const QDir dir(folder);
    for (const QFileInfo& info :
         dir.entryInfoList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot)) {
        if (info.isSymLink())
            all[info.fileName()] = "->" + info.symLinkTarget().toUtf8();
        else if (info.isDir())
            for (const auto& [name, bytes] : entries(info.filePath()).asKeyValueRange())
                all[info.fileName() + '/' + name] = bytes;
        else if (info.isFile())
            all[info.fileName()] = contents(info.filePath());
        else
            all[info.fileName()] = "(special)";
    }
    return all;
}

// Our housekeeping beside a folder: nothing of it may stay.
QStringList besideEntries(const QString& folder)
{
    const QFileInfo info(folder);
    return QDir(info.absolutePath())
        .entryList({"." + info.fileName() + ".pipestep-*"},
                   QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot);
}

const QStringList newNames{"manifest.json", "matrix.json", "vertices.csv",   "polygons.csv",
                           "depth.npy",     "image.png",   "run-a/image.png"};

} // namespace

class TestFolderUpdate : public QObject {
    Q_OBJECT
private slots:
    void onlyItsOwnNamesAreWritten();
    void aManifestRetiresOnlyTheSetsNames();
    void aLinkInTheWayIsRefusedAndKept();
    void aPipeOrAFolderInTheWayIsRefusedAndKept();
    void theFolderMayBeALinkToAFolder();
    void aSecondWriterIsRefused();
    void nothingIsLeftBesideTheFolder();
    void anInputIsNeverReplaced();
    void aCommitStoppedAnywhereIsFinishedByTheNext();
    void aStagingWithoutItsJournalIsRemoved();
    void aForgedJournalNamesNothingElse();
    void aReaderWaitsForAWriterAndAStoppedCommit();
    void aWholeFileRefusesWhatIsNotAFile();
    void aWholeFileHasOneWriterAtATime();
};

void TestFolderUpdate::onlyItsOwnNamesAreWritten()
{
    QTemporaryDir dir;
    put(dir.filePath("results.csv"), "mine");
    FolderUpdate update(dir.path(), OutputSet::Comparison);
    QString error;
    QVERIFY(!update.write("image.png", QByteArray("x"), error)); // a snapshot's, not diff's
    QVERIFY2(error.contains("not a file this command writes"), qPrintable(error));
    QVERIFY(!update.write("../outside.png", QByteArray("x"), error));
    QVERIFY(update.write("diff.png", QByteArray("new"), error));
    update.retire("results.csv"); // not diff's to retire: ignored
    QVERIFY2(update.commit(error), qPrintable(error));
    QCOMPARE(entries(dir.path()),
             (QMap<QString, QByteArray>{{"diff.png", "new"}, {"results.csv", "mine"}}));
}

void TestFolderUpdate::aManifestRetiresOnlyTheSetsNames()
{
    // A manifest that says it is PipeStep's lists a user's files and one of a snapshot's: only
    // the snapshot's goes.
    QTemporaryDir dir;
    for (const char* name : {"results.csv", "config.json", "holiday.png", "zbuffer.png"})
        put(dir.filePath(name), name);
    put(dir.filePath("manifest.json"),
        R"({"generator":"PipeStep","files":["results.csv","config.json","holiday.png",)"
        R"("zbuffer.png","../x.png","manifest.json"]})");
    QString error;
    QVERIFY2(writeExportFiles(dir.path(), {{"manifest.json", "{}"}, {"image.png", "png"}}, error),
             qPrintable(error));
    QCOMPARE(entries(dir.path()), (QMap<QString, QByteArray>{{"results.csv", "results.csv"},
                                                             {"config.json", "config.json"},
                                                             {"holiday.png", "holiday.png"},
                                                             {"manifest.json", "{}"},
                                                             {"image.png", "png"}}));
}

void TestFolderUpdate::aLinkInTheWayIsRefusedAndKept()
{
    QTemporaryDir dir;
    const QString folder = dir.filePath("out"), target = dir.filePath("precious.txt");
    put(target, "precious");
    put(folder + "/matrix.json", "old");
    QVERIFY(QFile::link(target, folder + "/image.png"));
    const QMap<QString, QByteArray> before = entries(dir.path());
    QString error;
    QVERIFY(!writeExportFiles(folder, {{"matrix.json", "new"}, {"image.png", "new"}}, error));
    QVERIFY2(error.contains("out/image.png: cannot write: it is a link"), qPrintable(error));
    QCOMPARE(entries(dir.path()), before);
    // A link on the way to a file is refused alike: run-a/ leading elsewhere.
    QVERIFY(QFile::remove(folder + "/image.png"));
    QVERIFY(QDir().mkpath(dir.filePath("elsewhere")));
    QVERIFY(QFile::link(dir.filePath("elsewhere"), folder + "/run-a"));
    QVERIFY(!writeExportFiles(folder, {{"run-a/image.png", "new"}}, error));
    QVERIFY2(error.contains("out/run-a: cannot write: it is a link"), qPrintable(error));
    QVERIFY(QDir(dir.filePath("elsewhere")).isEmpty());
}

void TestFolderUpdate::aPipeOrAFolderInTheWayIsRefusedAndKept()
{
    QTemporaryDir dir;
    QVERIFY(::mkfifo(QFile::encodeName(dir.filePath("image.png")).constData(), 0644) == 0);
    QVERIFY(QDir().mkpath(dir.filePath("depth.npy")));
    QString error;
    QVERIFY(!writeExportFiles(dir.path(), {{"image.png", "new"}}, error));
    QVERIFY2(error.contains("image.png: cannot write: a device, a pipe or a socket of that name "
                            "is in the way"),
             qPrintable(error));
    QVERIFY(!writeExportFiles(dir.path(), {{"depth.npy", "new"}}, error));
    QVERIFY2(error.contains("depth.npy: cannot write: a folder of that name is in the way"),
             qPrintable(error));
    QCOMPARE(entries(dir.path()), (QMap<QString, QByteArray>{{"image.png", "(special)"}}));
    QVERIFY(QFileInfo(dir.filePath("depth.npy")).isDir());
    // The folder asked for is itself a pipe: refused, and still a pipe.
    QVERIFY(!writeExportFiles(dir.filePath("image.png"), {{"matrix.json", "new"}}, error));
    QVERIFY2(error.contains("a device, a pipe or a socket of that name is there, not a folder"),
             qPrintable(error));
    QCOMPARE(pathKindAt(dir.filePath("image.png")), PathKind::Other);
}

void TestFolderUpdate::theFolderMayBeALinkToAFolder()
{
    QTemporaryDir dir;
    QVERIFY(QDir().mkpath(dir.filePath("run-2026-12-22")));
    QVERIFY(QFile::link(dir.filePath("run-2026-12-22"), dir.filePath("latest")));
    QString error;
    QVERIFY2(writeExportFiles(dir.filePath("latest"), {{"image.png", "new"}}, error),
             qPrintable(error));
    QCOMPARE(contents(dir.filePath("run-2026-12-22/image.png")), QByteArray("new"));
    QVERIFY(QFileInfo(dir.filePath("latest")).isSymLink());
    QCOMPARE(besideEntries(dir.filePath("run-2026-12-22")), QStringList());
    // A link that leads to no folder is refused.
    QVERIFY(QFile::link(dir.filePath("nowhere"), dir.filePath("dangling")));
    QVERIFY(!writeExportFiles(dir.filePath("dangling"), {{"image.png", "new"}}, error));
    QVERIFY2(error.contains("it is a link, and it leads to no folder"), qPrintable(error));
    QVERIFY(!QFileInfo::exists(dir.filePath("nowhere")));
}

void TestFolderUpdate::aSecondWriterIsRefused()
{
    QTemporaryDir dir;
    QString error;
    FolderUpdate first(dir.path(), OutputSet::Snapshot);
    QVERIFY(first.write("image.png", QByteArray("first"), error));
    {
        FolderUpdate second(dir.path(), OutputSet::Snapshot);
        QVERIFY(!second.write("image.png", QByteArray("second"), error));
        QVERIFY2(error.contains("another PipeStep is writing into this folder now"),
                 qPrintable(error));
    }
    QVERIFY(first.commit(error));
    QCOMPARE(contents(dir.filePath("image.png")), QByteArray("first"));
    FolderUpdate third(dir.path(), OutputSet::Snapshot);
    QVERIFY(third.write("image.png", QByteArray("third"), error)); // the first has finished
    QVERIFY(third.commit(error));
    QCOMPARE(contents(dir.filePath("image.png")), QByteArray("third"));
}

void TestFolderUpdate::nothingIsLeftBesideTheFolder()
{
    QTemporaryDir dir;
    const QString folder = dir.filePath("out");
    QString error;
    for (int round = 0; round < 2; ++round) {
        std::vector<ExportFile> files;
        for (const QString& name : newNames)
            files.push_back({name, name.toUtf8() + QByteArray::number(round)});
        QVERIFY2(writeExportFiles(folder, files, error), qPrintable(error));
        QCOMPARE(besideEntries(folder), QStringList());
        QCOMPARE(entries(folder).size(), newNames.size()); // nothing hidden inside either
    }
    // A failed update leaves nothing beside it either, and a folder it made goes again.
    QVERIFY(!writeExportFiles(dir.filePath("new"), {{"x/../image.png", "x"}}, error));
    QCOMPARE(besideEntries(dir.filePath("new")), QStringList());
    QVERIFY(!QFileInfo::exists(dir.filePath("new")));
}

void TestFolderUpdate::anInputIsNeverReplaced()
{
    QTemporaryDir dir;
    put(dir.filePath("polygons.csv"), "a scene the user named polygons.csv");
    QString error;
    QVERIFY(!writeExportFiles(dir.path(), {{"polygons.csv", "new"}}, error, OutputSet::Snapshot,
                              {dir.filePath("polygons.csv")}));
    QVERIFY2(error.contains("polygons.csv: cannot write: it is one of this command's inputs"),
             qPrintable(error));
    QCOMPARE(contents(dir.filePath("polygons.csv")),
             QByteArray("a scene the user named polygons.csv"));
}

void TestFolderUpdate::aCommitStoppedAnywhereIsFinishedByTheNext()
{
    // A commit stopped after any number of its moves (each file aside, then the new one in),
    // with the staging beside the folder or inside it: the next update finishes it, and the
    // folder then holds the stopped run's files and the next one's, nothing of the earlier
    // run's, a user's file kept, nothing left beside or inside.
    for (const bool inside : {false, true}) {
        const int moves = static_cast<int>(newNames.size()) * 2;
        for (int stop = 0; stop <= moves; ++stop) {
            QTemporaryDir dir;
            const QString folder = dir.filePath("out");
            for (const QString& name : newNames)
                put(folder + '/' + name, "old " + name.toUtf8());
            put(folder + "/edges.csv", "old, to retire");
            put(folder + "/notes.txt", "mine");
            const FolderPlaces places =
                inside ? FolderPlaces::inside(folder) : FolderPlaces::beside(folder);
            for (const QString& name : newNames)
                put(places.staging + '/' + name, "new " + name.toUtf8());
            int why = 0;
            QVERIFY(writeJournal(places, {OutputSet::Snapshot, newNames, {"edges.csv"}}, why));
            QVERIFY(QDir().mkpath(places.aside + "/run-a"));
            // The moves a stopped run made, in its order.
            for (int m = 0; m < stop; ++m) {
                const QString name = newNames[m / 2];
                const QString from = m % 2 == 0 ? folder + '/' + name : places.staging + '/' + name;
                const QString to = m % 2 == 0 ? places.aside + '/' + name : folder + '/' + name;
                QVERIFY(::rename(QFile::encodeName(from), QFile::encodeName(to)) == 0);
            }
            QString error;
            QVERIFY2(writeExportFiles(folder, {{"zbuffer.png", "next"}}, error), qPrintable(error));
            QMap<QString, QByteArray> expected{{"notes.txt", "mine"}, {"zbuffer.png", "next"}};
            for (const QString& name : newNames)
                expected[name] = "new " + name.toUtf8();
            const QString where =
                QStringLiteral("stopped after %1 moves%2").arg(stop).arg(inside ? " (inside)" : "");
            QVERIFY2(entries(folder) == expected, qPrintable(where));
            QVERIFY2(besideEntries(folder).isEmpty(), qPrintable(where));
        }
    }
}

void TestFolderUpdate::aStagingWithoutItsJournalIsRemoved()
{
    // Stopped before its journal was written: the folder never changed, and the staging goes.
    QTemporaryDir dir;
    const QString folder = dir.filePath("out");
    put(folder + "/image.png", "old");
    const FolderPlaces places = FolderPlaces::beside(folder);
    put(places.staging + "/image.png", "half written");
    QString error;
    QVERIFY2(writeExportFiles(folder, {{"matrix.json", "next"}}, error), qPrintable(error));
    QCOMPARE(entries(folder),
             (QMap<QString, QByteArray>{{"matrix.json", "next"}, {"image.png", "old"}}));
    QCOMPARE(besideEntries(folder), QStringList());
}

void TestFolderUpdate::aForgedJournalNamesNothingElse()
{
    QTemporaryDir dir;
    const QString folder = dir.filePath("out");
    put(folder + "/holiday.png", "mine");
    put(folder + "/image.png", "old");
    const FolderPlaces places = FolderPlaces::beside(folder);
    put(places.journal, "pipestep-journal 1 snapshot\nretire holiday.png\nretire ../out/"
                        "holiday.png\nwrite ../../etc/passwd\nretire image.png\n");
    QString error;
    QVERIFY2(writeExportFiles(folder, {{"matrix.json", "next"}}, error), qPrintable(error));
    QCOMPARE(entries(folder),
             (QMap<QString, QByteArray>{{"matrix.json", "next"}, {"holiday.png", "mine"}}));
}

void TestFolderUpdate::aReaderWaitsForAWriterAndAStoppedCommit()
{
    QTemporaryDir dir;
    QString error;
    {
        FolderUpdate writing(dir.path(), OutputSet::Snapshot);
        QVERIFY(writing.write("image.png", QByteArray("x"), error));
        QVERIFY(!FolderReadLock(dir.path()).held(error));
        QVERIFY2(error.contains("another PipeStep is writing into this folder now"),
                 qPrintable(error));
    }
    QVERIFY(FolderReadLock(dir.path()).held(error));
    int why = 0;
    QVERIFY(writeJournal(FolderPlaces::beside(dir.path()), {OutputSet::Snapshot, {}, {}}, why));
    QVERIFY(!FolderReadLock(dir.path()).held(error));
    QVERIFY2(error.contains("a write into this folder was stopped half way"), qPrintable(error));
}

void TestFolderUpdate::aWholeFileRefusesWhatIsNotAFile()
{
    QTemporaryDir dir;
    const auto bytes = [](const WriteSink& sink) { return sink("GIF89a", 6); };
    QString error;
    put(dir.filePath("precious.txt"), "precious");
    QVERIFY(QFile::link(dir.filePath("precious.txt"), dir.filePath("link.gif")));
    QVERIFY(::mkfifo(QFile::encodeName(dir.filePath("fifo.gif")).constData(), 0644) == 0);
    QVERIFY(QDir().mkpath(dir.filePath("folder.gif")));
    const QMap<QString, QByteArray> before = entries(dir.path());
    for (const char* name : {"link.gif", "fifo.gif", "folder.gif", "/dev/null"}) {
        const QString path = name[0] == '/' ? QString(name) : dir.filePath(name);
        QVERIFY2(!writeWholeFile(path, bytes, error), name);
        QVERIFY2(error.contains("cannot write: "), qPrintable(error));
    }
    QCOMPARE(entries(dir.path()), before);
    QVERIFY(QFileInfo("/dev/null").isSymLink() || !QFileInfo("/dev/null").isFile());
    QVERIFY2(writeWholeFile(dir.filePath("a.gif"), bytes, error), qPrintable(error));
    QCOMPARE(contents(dir.filePath("a.gif")), QByteArray("GIF89a"));
    QCOMPARE(entries(dir.path()).size(), before.size() + 1); // no staging left
}

void TestFolderUpdate::aWholeFileHasOneWriterAtATime()
{
    QTemporaryDir dir;
    const QString path = dir.filePath("a.gif");
    put(path, "earlier");
    QString error, inner;
    bool innerWritten = true;
    const bool written = writeWholeFile(
        path,
        [&](const WriteSink& sink) {
            innerWritten = writeWholeFile(
                path, [](const WriteSink& s) { return s("second", 6); }, inner);
            return sink("first", 5);
        },
        error);
    QVERIFY(written);
    QVERIFY(!innerWritten);
    QVERIFY2(inner.contains("another PipeStep is writing this file now"), qPrintable(inner));
    QCOMPARE(contents(path), QByteArray("first"));
    // A file that cannot be made whole leaves the earlier one.
    QVERIFY(!writeWholeFile(
        path, [](const WriteSink& sink) { return sink("par", 3) && false; }, error));
    QCOMPARE(contents(path), QByteArray("first"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
             QStringList{"a.gif"});
}

QTEST_APPLESS_MAIN(TestFolderUpdate)
#include "tst_folderupdate.moc"
