#include "sceneloader.h"

#include "comp261reader.h"
#include "objreader.h"

#include <QFile>
#include <QFileInfo>

namespace pipestep {

namespace {

// Checks that apply to every text format, before any parsing: a NUL byte means binary data,
// and one enormous line means the file is not what it claims to be.
bool checkText(const QByteArray& bytes, const QString& path, LoadError& error)
{
    const qsizetype nul = bytes.indexOf('\0');
    if (nul >= 0) {
        const int line = static_cast<int>(bytes.left(nul).count('\n')) + 1;
        error = {path, line,
                 QStringLiteral("binary data (a NUL byte at offset %1), not a text "
                                "scene file")
                     .arg(nul)};
        return false;
    }
    qsizetype start = 0;
    int line = 1;
    while (start < bytes.size()) {
        qsizetype end = bytes.indexOf('\n', start);
        if (end < 0)
            end = bytes.size();
        if (end - start > maxLineLength) {
            error = {path, line,
                     QStringLiteral("the line is %1 characters long, more than a "
                                    "scene file line can be (%2)")
                         .arg(end - start)
                         .arg(maxLineLength)};
            return false;
        }
        start = end + 1;
        ++line;
    }
    return true;
}

} // namespace

bool loadScene(const QString& path, Scene& scene, LoadError& error)
{
    const QFileInfo info(path);
    if (info.isDir()) {
        error = {path, 0, QStringLiteral("is a folder, not a scene file")};
        return false;
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        error = {path, 0, QStringLiteral("cannot open the file: %1").arg(file.errorString())};
        return false;
    }
    if (file.size() > maxSceneFileBytes) {
        error = {path, 0,
                 QStringLiteral("the file is %1 bytes, more than a scene can be (%2)")
                     .arg(file.size())
                     .arg(maxSceneFileBytes)};
        return false;
    }
    const QByteArray bytes = file.readAll();
    if (file.error() != QFileDevice::NoError) {
        error = {path, 0, QStringLiteral("cannot read the file: %1").arg(file.errorString())};
        return false;
    }
    if (bytes.trimmed().isEmpty()) {
        error = {path, 1, QStringLiteral("the file is empty")};
        return false;
    }
    if (!checkText(bytes, path, error))
        return false;
    const bool obj = info.suffix().compare("obj", Qt::CaseInsensitive) == 0 ||
                     (!looksLikeComp261(bytes) && looksLikeObj(bytes));
    return obj ? readObj(bytes, path, scene, error) : readComp261(bytes, path, scene, error);
}

} // namespace pipestep
