// SPDX-License-Identifier: MIT
#include "sceneloader.h"

#include "regularfile.h"

#include <QDir>
#include <QFileInfo>

namespace pipestep {

bool loadScene(const QString& path, Scene& scene, LoadError& error, LoadControl* control)
{
    QByteArray bytes;
    QString why;
    if (!readRegularFile(path, maxSceneFileBytes, bytes, why, control, 150)) {
        error = {path, 0, why};
        return false;
    }
    // An OBJ's mtllib names a file beside it, read as every file is.
    const QDir folder = QFileInfo(path).absoluteDir();
    const MaterialSource materials = [&folder](const std::string& name,
                                               std::string& reason) -> std::optional<NamedFile> {
        const QString file = folder.filePath(QString::fromStdString(name));
        QByteArray mtl;
        QString problem;
        if (!readRegularFile(file, maxMaterialFileBytes, mtl, problem)) {
            reason = problem.toStdString();
            return std::nullopt;
        }
        return NamedFile{file.toStdString(), mtl.toStdString()};
    };
    const bool obj = QFileInfo(path).suffix().compare("obj", Qt::CaseInsensitive) == 0;
    ReadError readError;
    if (!readSceneText(std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())),
                       path.toStdString(), obj, materials, scene, readError, control)) {
        error = loadErrorOf(readError);
        return false;
    }
    return true;
}

} // namespace pipestep
