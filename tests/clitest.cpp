// SPDX-License-Identifier: MIT
// What the pipestep-cli tests share; see clitest.h.
#include "clitest.h"

#include "expectedlocale.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonDocument>
#include <QProcess>

namespace clitest {

Result cli(const QStringList& arguments, const QString& workingDirectory, const QString& locale)
{
    QProcess process;
    process.setWorkingDirectory(workingDirectory);
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        environment.remove(name);
    if (!locale.isEmpty())
        environment.insert("LC_ALL", locale);
    process.setProcessEnvironment(environment);
    process.start(PIPESTEP_CLI, arguments);
    process.waitForFinished(120000);
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
}

QJsonObject json(const QString& path)
{
    QFile file(path);
    file.open(QIODevice::ReadOnly);
    return QJsonDocument::fromJson(file.readAll()).object();
}

QList<QByteArray> lines(const QString& path)
{
    QFile file(path);
    file.open(QIODevice::ReadOnly);
    QList<QByteArray> all = file.readAll().split('\n');
    if (!all.isEmpty() && all.last().isEmpty())
        all.removeLast();
    return all;
}

// The shape and values of a .npy file written by the CLI.
QByteArray npyHeader(const QString& path, QByteArray* data)
{
    QFile file(path);
    file.open(QIODevice::ReadOnly);
    const QByteArray bytes = file.readAll();
    const int length =
        static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
    if (data)
        *data = bytes.mid(10 + length);
    return bytes.mid(10, length);
}

// Every file under a folder, by its path inside it, with its bytes.
QMap<QString, QByteArray> filesUnder(const QString& folder)
{
    QMap<QString, QByteArray> files;
    QDirIterator it(folder, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        QFile file(path);
        file.open(QIODevice::ReadOnly);
        files.insert(QDir(folder).relativeFilePath(path), file.readAll());
    }
    return files;
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& bytes)
{
    const QString path = dir.filePath(name);
    QFile file(path);
    file.open(QIODevice::WriteOnly | QIODevice::Truncate);
    file.write(bytes);
    return path;
}

QString writeTetras(const QTemporaryDir& dir)
{
    // The course's tetrahedra, written out where the tests write.
    return writeFile(dir, "tetras.txt",
                     "0.7 -0.5 -0.509905\r\n"
                     "300.0 20.0 100.0 370.0 200.0 150.0 390.0 110.0 10.0 200 0 0\r\n"
                     "370.0 200.0 150.0 450.0 40.0 50.0 390.0 110.0 10.0 0 200 0\r\n"
                     "450.0 40.0 50.0 300.0 20.0 100.0 390.0 110.0 10.0 0 0 200\r\n"
                     "300.0 20.0 100.0 450.0 40.0 50.0 370.0 200.0 150.0 200 200 0\r\n");
}

QString prepareCliTests(const QTemporaryDir& dir)
{
    const QString locale = expectedLocaleProblem();
    if (!locale.isEmpty())
        return locale;
    return dir.isValid() ? QString() : QStringLiteral("no temporary folder");
}

} // namespace clitest
