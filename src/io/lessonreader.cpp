// SPDX-License-Identifier: MIT
#include "lessonreader.h"

#include "lessontext.h"
#include "regularfile.h"

#include <QDir>
#include <QFileInfo>

namespace pipestep {

namespace {
constexpr qint64 maxLessonFileBytes = 16 << 20;
} // namespace

QString lessonFile(const QString& path)
{
    const QFileInfo info(path);
    return info.isDir() ? QDir(path).filePath("lesson.json") : path;
}

bool isLessonPath(const QString& path)
{
    const QFileInfo info(path);
    return (info.isDir() && QFileInfo::exists(QDir(path).filePath("lesson.json"))) ||
           info.fileName().endsWith(".json", Qt::CaseInsensitive);
}

bool readLesson(const QString& path, Lesson& lesson, LoadError& error)
{
    const QString file = lessonFile(path);
    QByteArray text;
    QString why;
    if (!readRegularFile(file, maxLessonFileBytes, text, why)) {
        error = {file, 0, why};
        return false;
    }
    // The scene is a file of the lesson's own folder, wherever a link in it leads.
    const QString folder = QFileInfo(file).absoluteDir().canonicalPath();
    const LessonSceneCheck sceneCheck = [&folder](const std::string& scene) -> std::string {
        const QString name = QString::fromStdString(scene);
        const QString resolved = QFileInfo(QDir(folder).filePath(name)).canonicalFilePath();
        if (!resolved.isEmpty() && !resolved.startsWith(folder + "/"))
            return "the scene '" + scene +
                   "' is outside the lesson's folder; a lesson names only its own files";
        if (resolved.isEmpty())
            return "the scene '" + scene + "' is not in the lesson's folder";
        return {};
    };
    Lesson read;
    ReadError readError;
    if (!readLessonText(std::string_view(text.constData(), static_cast<size_t>(text.size())),
                        file.toStdString(), sceneCheck, read, readError)) {
        error = loadErrorOf(readError);
        return false;
    }
    read.folder = QFileInfo(file).absolutePath().toStdString();
    lesson = std::move(read);
    return true;
}

} // namespace pipestep
