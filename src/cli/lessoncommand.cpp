#include "commands.h"
#include "handout.h"
#include "lessonrun.h"
#include "settingsoptions.h"
#include "snapshot.h"

#include <QCommandLineParser>
#include <QDir>
#include <QRegularExpression>

#include <cstdio>

namespace pipestep {

int lessonCommand(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Writes a snapshot of every step of LESSON (the files of render, one folder a step: "
        "step-01, step-02, ...) and a handout with the narration, the images, the matrices "
        "and tables, and the prompts, answers at the end: handout.html (one file, images "
        "inside) and handout.pdf.");
    parser.addPositionalArgument("LESSON", "A lesson folder (or its lesson.json).");
    parser.addOption({"out", "The folder to write into (created if missing).", "DIR"});
    SettingsOptions::addColormap(parser);
    parser.addOption({"no-pdf", "Write the HTML handout only."});
    parser.addOption({"no-answers", "Leave the answers out: a worksheet for the students."});
    if (const int done = parseCommandLine(parser, "lesson", arguments); done >= 0)
        return done;
    if (parser.positionalArguments().size() != 1)
        return fail("lesson", "give exactly one LESSON (see pipestep-cli lesson --help)");
    if (!parser.isSet("out"))
        return fail("lesson", "--out DIR is required: the folder the handout goes to");
    SnapshotOptions options;
    {
        QString error;
        if (!SettingsOptions::readColormap(parser, options.colormap, error))
            return fail("lesson", error);
    }

    LessonRun run;
    std::vector<LoadError> errors;
    if (!loadLesson(parser.positionalArguments()[0], run, errors)) {
        for (const LoadError& e : errors)
            std::fprintf(stderr, "%s\n", qPrintable(e.message()));
        return BadInput;
    }

    // Everything in memory first: a lesson that cannot be rendered writes nothing.
    QDir out(parser.value("out"));
    std::vector<std::pair<QString, std::vector<ExportFile>>> folders;
    std::vector<HandoutStep> handout;
    for (size_t i = 0; i < run.lesson.steps.size(); ++i) {
        Cursor cursor(run.traces[i]);
        cursor.seek(run.stepIndex[i]);
        folders.emplace_back(QStringLiteral("step-%1").arg(i + 1, 2, 10, QChar('0')),
                             snapshotFiles(cursor, options));
        const LessonStep& step = run.lesson.steps[i];
        handout.push_back(handoutStep(cursor, options.colormap,
                                      step.polygon ? *step.polygon : cursor.step().polygon));
    }
    const bool answers = !parser.isSet("no-answers");
    std::vector<ExportFile> top{
        {"handout.html", handoutHtml(run, handout, {false, answers}).toUtf8()}};
    if (!parser.isSet("no-pdf"))
        top.push_back({"handout.pdf", handoutPdf(run, handout, answers)});

    QString error;
    for (const auto& [name, files] : folders)
        if (!writeExportFiles(out.filePath(name), files, error))
            return fail("lesson", error, IoFailure);
    if (!writeExportFiles(out.path(), top, error))
        return fail("lesson", error, IoFailure);
    // What an earlier, longer lesson (or a run with a PDF) left there would not belong to this
    // handout: its files go once the new ones are in place.
    QStringList removed, kept;
    if (parser.isSet("no-pdf") && out.exists("handout.pdf") && out.remove("handout.pdf"))
        removed << "handout.pdf";
    const std::vector<ExportFile>& ours = folders.front().second;
    const QRegularExpression stepName("^step-(\\d+)$");
    for (const QString& name : out.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QRegularExpressionMatch match = stepName.match(name);
        if (!match.hasMatch() || match.captured(1).toULongLong() <= folders.size())
            continue;
        QDir stale(out.filePath(name));
        for (const ExportFile& file : ours)
            stale.remove(file.name);
        if (out.rmdir(name))
            removed << name;
        else
            kept << name;
    }
    std::printf(
        "handout of \"%s\" written to %s: %s, and %zu step folders%s\n", run.lesson.title.c_str(),
        qPrintable(out.absolutePath()),
        parser.isSet("no-pdf") ? "handout.html" : "handout.html, handout.pdf", folders.size(),
        qPrintable(
            (removed.isEmpty()
                 ? QString()
                 : QStringLiteral("; removed %1 of an earlier run").arg(removed.join(", "))) +
            (kept.isEmpty()
                 ? QString()
                 : QStringLiteral("; kept %1, which holds other files").arg(kept.join(", ")))));
    return Success;
}

} // namespace pipestep
