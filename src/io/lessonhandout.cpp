#include "lessonhandout.h"

#include "handout.h"
#include "snapshot.h"

#include <QDir>
#include <QRegularExpression>

namespace pipestep {

bool writeLessonHandout(const LessonRun& run, const QString& folder,
                        const LessonHandoutOptions& options, LessonHandoutReport& report,
                        QString& error)
{
    report = {};
    SnapshotOptions snapshot;
    snapshot.colormap = options.colormap;
    std::vector<std::pair<QString, std::vector<ExportFile>>> folders;
    std::vector<HandoutStep> handout;
    for (size_t i = 0; i < run.lesson.steps.size(); ++i) {
        Cursor cursor = run.cursorAt(i);
        folders.emplace_back(QStringLiteral("step-%1").arg(i + 1, 2, 10, QChar('0')),
                             snapshotFiles(cursor, snapshot));
        const LessonStep& step = run.lesson.steps[i];
        handout.push_back(handoutStep(cursor, options.colormap,
                                      step.polygon ? *step.polygon : cursor.step().polygon));
    }
    std::vector<ExportFile> top{
        {"handout.html", handoutHtml(run, handout, {false, options.answers}).toUtf8()}};
    if (options.pdf)
        top.push_back({"handout.pdf", handoutPdf(run, handout, options.answers)});

    QDir out(folder);
    for (const auto& [name, files] : folders)
        if (!writeExportFiles(out.filePath(name), files, error))
            return false;
    if (!writeExportFiles(out.path(), top, error))
        return false;
    for (const ExportFile& file : top)
        report.written << file.name;
    report.stepFolders = static_cast<int>(folders.size());

    if (!options.pdf && out.exists("handout.pdf") && out.remove("handout.pdf"))
        report.removed << "handout.pdf";
    const std::vector<ExportFile>& ours = folders.front().second;
    static const QRegularExpression stepName("^step-(\\d+)$");
    for (const QString& name : out.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QRegularExpressionMatch match = stepName.match(name);
        if (!match.hasMatch() || match.captured(1).toULongLong() <= folders.size())
            continue;
        QDir stale(out.filePath(name));
        for (const ExportFile& file : ours)
            stale.remove(file.name);
        if (out.rmdir(name))
            report.removed << name;
        else
            report.keptStale << name;
    }
    return true;
}

} // namespace pipestep
