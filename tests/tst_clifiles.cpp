// SPDX-License-Identifier: MIT
// pipestep-cli touches only its own files, whole or not at all: a diff into the snapshot it
// reads, a manifest that lists a user's files, links, pipes and devices where an output goes, two
// writers at once, a run killed between its renames or stopped by a signal, a file size limit,
// and snapshot files that never end.
#include "clitest.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

using namespace clitest;

namespace {

// Our housekeeping beside a folder: nothing of it may stay.
QStringList besideEntries(const QString& folder)
{
    const QFileInfo info(folder);
    return QDir(info.absolutePath())
        .entryList({"." + info.fileName() + ".pipestep-*"},
                   QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot);
}

QStringList hiddenInside(const QString& folder)
{
    return QDir(folder).entryList({".*"}, QDir::AllEntries | QDir::Hidden | QDir::System |
                                              QDir::NoDotAndDotDot);
}

// pipestep-cli under `sh -c PREFIX`, as `PREFIX pipestep-cli ARGS` (a limit, strace).
Result shell(const QString& prefix, const QStringList& arguments,
             QProcess::ExitStatus* status = nullptr)
{
    QProcess process;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.remove("DISPLAY");
    process.setProcessEnvironment(environment);
    process.start("sh", QStringList{"-c", prefix + " \"$0\" \"$@\"", PIPESTEP_CLI} + arguments);
    process.waitForFinished(120000);
    if (status)
        *status = process.exitStatus();
    return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
}

} // namespace

class TestCliFiles : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void aDiffKeepsTheSnapshotsItReads();
    void aManifestCannotNameAUsersFiles();
    void aPipeOrADeviceIsNeverReplaced();
    void aLinkNamedLikeAnOutputIsRefused();
    void theOutFolderMayBeALink();
    void aSecondWriterIsRefused();
    void twoWritersAtOnceLeaveOneWholeSnapshot();
    void aRunKilledBetweenRenamesIsFinishedByTheNext();
    void aStopSignalRemovesTheStaging();
    void aFileSizeLimitIsAnErrorLikeAnyOther();
    void snapshotFilesThatNeverEndAreNotRead();

private:
    QString render(const QString& folder, const QStringList& more = {})
    {
        const Result r = cli(QStringList{"render", m_tetras, "--out", folder} + more);
        return r.exitCode == 0 ? QString() : r.err;
    }
    QTemporaryDir m_dir;
    QString m_tetras, m_blocks;
};

void TestCliFiles::initTestCase()
{
    const QString problem = prepareCliTests(m_dir);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    m_tetras = writeTetras(m_dir);
    m_blocks = PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer/blocks.txt";
    QVERIFY(QFileInfo::exists(m_blocks));
}

void TestCliFiles::aDiffKeepsTheSnapshotsItReads()
{
    // diff L mine.png --out L, and diff A B --out A: the snapshots stay byte for byte, diff adds
    // its own three files.
    const QString l = m_dir.filePath("diff-into-snapshot");
    QCOMPARE(render(l), QString());
    QVERIFY(QFile::copy(l + "/image.png", m_dir.filePath("mine.png")));
    const QMap<QString, QByteArray> before = filesUnder(l);
    QCOMPARE(before.size(), snapshotNames.size());
    const Result image = cli({"diff", l, m_dir.filePath("mine.png"), "--out", l});
    QCOMPARE(image.exitCode, 0);
    QMap<QString, QByteArray> after = filesUnder(l);
    for (const char* name : {"diff.png", "diff.csv", "summary.json"})
        QVERIFY2(after.remove(name) == 1, qPrintable(name));
    QCOMPARE(after, before);

    const QString a = m_dir.filePath("diff-a"), b = m_dir.filePath("diff-b");
    QCOMPARE(render(a), QString());
    QCOMPARE(render(b, {"--rotate-y", "20"}), QString());
    const QMap<QString, QByteArray> aBefore = filesUnder(a);
    QCOMPARE(cli({"diff", a, b, "--out", a}).exitCode, 3);
    QMap<QString, QByteArray> aAfter = filesUnder(a);
    for (const char* name : {"diff.png", "diff.csv", "summary.json"})
        aAfter.remove(name);
    QCOMPARE(aAfter, aBefore);
    // A render into that folder later leaves diff's files alone: they are not a snapshot's.
    QCOMPARE(render(a, {"--rotate-y", "40"}), QString());
    QVERIFY(QFileInfo::exists(a + "/summary.json"));
    // An input that is one of the outputs: refused, the input kept.
    const QString scene = m_dir.filePath("named-like-an-output");
    QDir().mkpath(scene);
    QVERIFY(QFile::copy(m_tetras, scene + "/polygons.csv"));
    const Result r = cli({"render", scene + "/polygons.csv", "--out", scene});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("polygons.csv: cannot write: it is one of this command's inputs"),
             qPrintable(r.err));
    QFile kept(scene + "/polygons.csv");
    QVERIFY(kept.open(QIODevice::ReadOnly));
    QVERIFY(kept.readAll().startsWith("0.7 -0.5"));
}

void TestCliFiles::aManifestCannotNameAUsersFiles()
{
    // A manifest.json that merely says it is PipeStep's names a user's files: none goes.
    const QByteArray forged =
        R"({"generator":"PipeStep","files":["results.csv","config.json","holiday.png"]})";
    const QString out = m_dir.filePath("forged");
    QDir().mkpath(out + "/step-01");
    for (const QString& folder : {out, out + "/step-01"}) {
        for (const char* name : {"results.csv", "config.json", "holiday.png"}) {
            QFile file(folder + '/' + name);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(name);
        }
        QFile manifest(folder + "/manifest.json");
        QVERIFY(manifest.open(QIODevice::WriteOnly));
        manifest.write(forged);
    }
    QFile frames(out + "/frames.json");
    QVERIFY(frames.open(QIODevice::WriteOnly));
    frames.write(R"({"generator":"PipeStep","frames":["results.csv","holiday.png"]})");
    frames.close();
    QCOMPARE(render(out), QString());
    QCOMPARE(cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/01-homogeneous-coordinates", "--out", out,
                  "--no-pdf"})
                 .exitCode,
             0);
    QCOMPARE(cli({"animate", m_tetras, "--frames", out, "--to", "cull"}).exitCode, 0);
    for (const QString& folder : {out, out + "/step-01"})
        for (const char* name : {"results.csv", "config.json", "holiday.png"}) {
            QFile file(folder + '/' + name);
            QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(folder + '/' + name));
            QCOMPARE(file.readAll(), QByteArray(name));
        }
}

void TestCliFiles::aPipeOrADeviceIsNeverReplaced()
{
    const QString fifo = m_dir.filePath("pipe.gif");
    QVERIFY(::mkfifo(QFile::encodeName(fifo).constData(), 0644) == 0);
    QStringList places{fifo, QStringLiteral("/dev/null")};
    // A device node of the user's own, where the system lets this user make one.
    const QString device = m_dir.filePath("devfull.gif");
    if (::mknod(QFile::encodeName(device).constData(), S_IFCHR | 0644, makedev(1, 7)) == 0)
        places << device;
    for (const QString& place : places) {
        const Result r = cli({"animate", m_tetras, "--out", place, "--to", "cull"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(place + ": cannot write: a device, a pipe or a socket of that "
                                        "name is there, not a file"),
                 qPrintable(r.err));
        struct stat info {};
        QVERIFY(::lstat(QFile::encodeName(place).constData(), &info) == 0);
        QVERIFY2(S_ISFIFO(info.st_mode) || S_ISCHR(info.st_mode), qPrintable(place));
    }
    // A pipe where a snapshot's file goes, and a pipe as the folder itself.
    const QString out = m_dir.filePath("pipe-inside");
    QCOMPARE(render(out), QString());
    const QMap<QString, QByteArray> before = filesUnder(out);
    QVERIFY(QFile::remove(out + "/owner.npy"));
    QVERIFY(::mkfifo(QFile::encodeName(out + "/owner.npy").constData(), 0644) == 0);
    Result r = cli({"render", m_tetras, "--out", out, "--rotate-y", "10"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("owner.npy: cannot write: a device, a pipe or a socket"),
             qPrintable(r.err));
    QMap<QString, QByteArray> after = filesUnder(out);
    QCOMPARE(after.size() + 1, before.size());
    r = cli({"render", m_tetras, "--out", fifo});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("is there, not a folder"), qPrintable(r.err));
}

void TestCliFiles::aLinkNamedLikeAnOutputIsRefused()
{
    const QString out = m_dir.filePath("link-inside");
    QCOMPARE(render(out), QString());
    const QString precious = m_dir.filePath("precious.png");
    QFile file(precious);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("precious");
    file.close();
    QVERIFY(QFile::remove(out + "/image.png"));
    QVERIFY(QFile::link(precious, out + "/image.png"));
    const QMap<QString, QByteArray> before = filesUnder(out);
    const Result r = cli({"render", m_tetras, "--out", out, "--rotate-y", "10"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("image.png: cannot write: it is a link, and PipeStep replaces no "
                            "link nor writes through one"),
             qPrintable(r.err));
    QCOMPARE(filesUnder(out), before);
    QCOMPARE(QFileInfo(out + "/image.png").symLinkTarget(), precious);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(file.readAll(), QByteArray("precious"));
    // The GIF named by a link: refused too.
    QVERIFY(QFile::link(precious, m_dir.filePath("link.gif")));
    QCOMPARE(
        cli({"animate", m_tetras, "--out", m_dir.filePath("link.gif"), "--to", "cull"}).exitCode,
        1);
    QVERIFY(QFileInfo(m_dir.filePath("link.gif")).isSymLink());
}

void TestCliFiles::theOutFolderMayBeALink()
{
    // A "latest" link to the folder of the day: followed, the link kept.
    const QString day = m_dir.filePath("2026-12-22"), latest = m_dir.filePath("latest");
    QDir().mkpath(day);
    QVERIFY(QFile::link(day, latest));
    QCOMPARE(render(latest), QString());
    QCOMPARE(filesUnder(day).size(), snapshotNames.size());
    QVERIFY(QFileInfo(latest).isSymLink());
    QCOMPARE(besideEntries(day), QStringList());
    QCOMPARE(besideEntries(latest), QStringList());
}

void TestCliFiles::aSecondWriterIsRefused()
{
    // While another holds the folder (as a render writing it does), a render is refused and
    // changes nothing.
    const QString out = m_dir.filePath("held");
    QCOMPARE(render(out), QString());
    const QMap<QString, QByteArray> before = filesUnder(out);
    const int fd = ::open(QFile::encodeName(out).constData(), O_RDONLY | O_DIRECTORY);
    QVERIFY(fd >= 0 && ::flock(fd, LOCK_EX) == 0);
    const Result r = cli({"render", m_tetras, "--out", out, "--rotate-y", "10"});
    ::close(fd);
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("held: another PipeStep is writing into this folder now: try again "
                            "once it has finished"),
             qPrintable(r.err));
    QCOMPARE(filesUnder(out), before);
    QCOMPARE(besideEntries(out), QStringList());
}

void TestCliFiles::twoWritersAtOnceLeaveOneWholeSnapshot()
{
    // Two renders of different scenes into one folder at once, again and again: each time the
    // folder holds one of them whole (its manifest, its polygons, its image agree), or the one
    // refused left the other's. Every other round the folder is not there yet: the one that
    // makes it and loses the lock leaves it to the other.
    const QString out = m_dir.filePath("race");
    for (int round = 0; round < 12; ++round) {
        if (round % 2 == 0)
            QVERIFY(QDir(out).removeRecursively());
        QProcess a, b;
        a.start(PIPESTEP_CLI, {"render", m_tetras, "--out", out});
        b.start(PIPESTEP_CLI, {"render", m_blocks, "--out", out});
        QVERIFY(a.waitForFinished(60000) && b.waitForFinished(60000));
        QVERIFY(a.exitCode() == 0 || b.exitCode() == 0);
        const QJsonObject manifest = json(out + "/manifest.json");
        const QString scene = manifest["scene"].toObject()["path"].toString();
        const bool tetras = scene.endsWith("tetras.txt");
        const int polygons = tetras ? 4 : 24, corners = 3;
        QCOMPARE(lines(out + "/polygons.csv").size(), polygons + 1);
        QCOMPARE(lines(out + "/vertices.csv").size() - 1, polygons * corners);
        QCOMPARE(hiddenInside(out), QStringList());
        QCOMPARE(besideEntries(out), QStringList());
    }
}

void TestCliFiles::aRunKilledBetweenRenamesIsFinishedByTheNext()
{
    // Killed at the 12th rename (the journal's, then five files moved aside and in, the sixth
    // aside): a diff of the folder is refused until the next render finishes the killed one and
    // writes its own; then the folder is that render's, whole, and nothing is left beside it.
    if (QProcess::execute("sh", {"-c", "command -v strace >/dev/null"}) != 0)
        QFAIL("strace is not installed: ./build.sh test installs it");
    const QString out = m_dir.filePath("killed");
    QCOMPARE(render(out), QString());
    QProcess::ExitStatus status = QProcess::NormalExit;
    shell("strace -f -o /dev/null -e trace=rename -e inject=rename:signal=KILL:when=12",
          {"render", m_blocks, "--out", out}, &status);
    QVERIFY(!besideEntries(out).isEmpty()); // the journal, and what it moves
    Result r = cli({"diff", out, out, "--out", m_dir.filePath("killed-diff")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("killed: a write into this folder was stopped half way"),
             qPrintable(r.err));
    const QString fresh = m_dir.filePath("killed-fresh");
    QCOMPARE(render(fresh, {"--rotate-y", "30"}), QString());
    QCOMPARE(render(out, {"--rotate-y", "30"}), QString());
    QCOMPARE(besideEntries(out), QStringList());
    QMap<QString, QByteArray> written = filesUnder(out), expected = filesUnder(fresh);
    written.remove("manifest.json"); // it names its own folder
    expected.remove("manifest.json");
    QCOMPARE(written, expected);
}

void TestCliFiles::aStopSignalRemovesTheStaging()
{
    // SIGTERM, SIGINT or SIGHUP while the files are written (here at the third file's fsync):
    // the staging goes, the folder is as it was, and the program ends as the signal ends it.
    if (QProcess::execute("sh", {"-c", "command -v strace >/dev/null"}) != 0)
        QFAIL("strace is not installed: ./build.sh test installs it");
    const QString out = m_dir.filePath("stopped");
    QCOMPARE(render(out), QString());
    const QMap<QString, QByteArray> before = filesUnder(out);
    for (const char* signal : {"TERM", "INT", "HUP"}) {
        QProcess::ExitStatus status = QProcess::NormalExit;
        const Result r = shell(QStringLiteral("strace -f -o /dev/null -e trace=fsync -e "
                                              "inject=fsync:signal=%1:when=3")
                                   .arg(signal),
                               {"render", m_blocks, "--out", out, "--size", "1200x1200"}, &status);
        QVERIFY2(r.exitCode != 0, signal);
        QCOMPARE(filesUnder(out), before);
        QVERIFY2(besideEntries(out).isEmpty(), qPrintable(besideEntries(out).join(", ")));
    }
}

void TestCliFiles::aFileSizeLimitIsAnErrorLikeAnyOther()
{
    // ulimit -f 300 (300 KB): depth.npy is 1.4 MB. Not a death by SIGXFSZ: the system's reason,
    // exit 1, the folder unchanged, no staging left.
    const QString out = m_dir.filePath("limited");
    QCOMPARE(render(out, {"--until-polygon", "1"}), QString());
    const QMap<QString, QByteArray> before = filesUnder(out);
    const Result r = shell("ulimit -f 300; exec", {"render", m_tetras, "--out", out});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(": cannot write: File too large"), qPrintable(r.err));
    QCOMPARE(filesUnder(out), before);
    QCOMPARE(besideEntries(out), QStringList());
    // The GIF too.
    const Result gif =
        shell("ulimit -f 4; exec", {"animate", m_tetras, "--out", m_dir.filePath("limited.gif")});
    QCOMPARE(gif.exitCode, 1);
    QVERIFY2(gif.err.contains("limited.gif: cannot write: File too large"), qPrintable(gif.err));
    QVERIFY(
        QDir(m_dir.path()).entryList({"*limited.gif*"}, QDir::AllEntries | QDir::Hidden).isEmpty());
}

void TestCliFiles::snapshotFilesThatNeverEndAreNotRead()
{
    // owner.npy a link to /dev/zero, image.png a pipe no one writes to, polygons.csv a link to
    // /dev/urandom: each refused at once, by name.
    const QString a = m_dir.filePath("endless-a"), b = m_dir.filePath("endless-b");
    QCOMPARE(render(a), QString());
    struct Case {
        const char* name;
        const char* target; // empty: a pipe
    };
    for (const Case& c : {Case{"owner.npy", "/dev/zero"}, Case{"image.png", ""},
                          Case{"polygons.csv", "/dev/urandom"}, Case{"matrix.json", "/dev/zero"}}) {
        QDir(b).removeRecursively();
        QCOMPARE(render(b), QString());
        const QString path = b + '/' + c.name;
        QVERIFY(QFile::remove(path));
        if (*c.target)
            QVERIFY(QFile::link(c.target, path));
        else
            QVERIFY(::mkfifo(QFile::encodeName(path).constData(), 0644) == 0);
        QElapsedTimer timer;
        timer.start();
        const Result r = cli({"diff", a, b, "--out", m_dir.filePath("endless-diff")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("%1: is not a regular file").arg(c.name)),
                 qPrintable(r.err));
        QVERIFY2(timer.elapsed() < 20000, c.name);
    }
    // B an image that never ends: not taken for a PNG, nor read.
    QVERIFY(QFile::link("/dev/zero", m_dir.filePath("zero.png")));
    const Result r = cli({"diff", a, m_dir.filePath("zero.png"), "--out", m_dir.filePath("z")});
    QCOMPARE(r.exitCode, 2);
}

QTEST_APPLESS_MAIN(TestCliFiles)
#include "tst_clifiles.moc"
