// SPDX-License-Identifier: MIT
#include "shippedlessons.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace pipestep {

QString shippedLessonsFolder()
{
    const QString fromEnvironment = qEnvironmentVariable("PIPESTEP_LESSONS");
    if (!fromEnvironment.isEmpty())
        return fromEnvironment;
    const QString beside =
        QDir(QCoreApplication::applicationDirPath()).filePath("../share/pipestep/lessons");
    if (QFileInfo(beside).isDir())
        return QDir(beside).canonicalPath();
    const QString system = QStandardPaths::locate(
        QStandardPaths::GenericDataLocation, "pipestep/lessons", QStandardPaths::LocateDirectory);
    return system.isEmpty() ? QString() : QDir(system).canonicalPath();
}

QStringList shippedLessons()
{
    const QString folder = shippedLessonsFolder();
    QStringList found;
    if (folder.isEmpty())
        return found;
    const QDir all(folder);
    for (const QString& name : all.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name))
        if (QFileInfo::exists(all.filePath(name + "/lesson.json")))
            found << all.filePath(name);
    return found;
}

QString findLesson(const QString& given)
{
    if (QFileInfo::exists(given) || given.contains('/') || given.isEmpty())
        return given;
    const QString folder = shippedLessonsFolder();
    const QString shipped = QDir(folder).filePath(given);
    if (!folder.isEmpty() && QFileInfo::exists(shipped + "/lesson.json"))
        return shipped;
    return given;
}

QString lessonNotFound(const QString& given)
{
    if (given.contains('/') || QFileInfo::exists(given) || findLesson(given) != given)
        return {};
    QStringList names;
    for (const QString& folder : shippedLessons())
        names << QFileInfo(folder).fileName();
    if (names.isEmpty())
        return QStringLiteral("'%1' is not a lesson folder, and no lessons came with PipeStep "
                              "here to look for it among")
            .arg(given);
    return QStringLiteral("'%1' is neither a lesson folder nor the name of a lesson that comes "
                          "with PipeStep: %2")
        .arg(given, names.join(", "));
}

} // namespace pipestep
