// SPDX-License-Identifier: MIT
#include "commands.h"
#include "lessonhandout.h"
#include "settingsoptions.h"
#include "shippedlessons.h"

#include <QCommandLineParser>
#include <QDir>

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
    SettingsOptions::addTraceLimit(parser);
    parser.addOption({"no-pdf", "Write the HTML handout only."});
    parser.addOption({"no-answers", "Leave the answers out: a worksheet for the students."});
    parser.addOption({"mistake",
                      "Make every run of the lesson with a classic mistake on purpose, "
                      "repeatable (see render --help); the answers are that run's.",
                      "NAME"});
    if (const int done = parseCommandLine(parser, "lesson", arguments); done >= 0)
        return done;
    if (parser.positionalArguments().size() != 1)
        return fail("lesson", "give exactly one LESSON (see pipestep-cli lesson --help)");
    if (!parser.isSet("out"))
        return fail("lesson", "--out DIR is required: the folder the handout goes to");
    LessonHandoutOptions options;
    RunLimits limits;
    {
        QString error;
        if (!SettingsOptions::readColormap(parser, options.colormap, error) ||
            !SettingsOptions::readTraceLimit(parser, limits, error))
            return fail("lesson", error);
    }
    options.pdf = !parser.isSet("no-pdf");
    options.answers = !parser.isSet("no-answers");

    Mistakes mistakes = 0;
    {
        QString error;
        if (!SettingsOptions::readMistakes(parser, mistakes, error))
            return fail("lesson", error);
    }
    if (const QString why = lessonNotFound(parser.positionalArguments()[0]); !why.isEmpty())
        return fail("lesson", why);
    LessonRun run;
    std::vector<LoadError> errors;
    if (!loadLesson(findLesson(parser.positionalArguments()[0]), run, errors, limits, mistakes)) {
        for (const LoadError& e : errors)
            std::fprintf(stderr, "%s\n", qPrintable(e.message()));
        return BadInput;
    }
    LessonHandoutReport report;
    QString error;
    if (!writeLessonHandout(run, parser.value("out"), options, report, error))
        return fail("lesson", error, IoFailure);
    QString also;
    if (!report.removed.isEmpty())
        also += QStringLiteral("; removed %1 of an earlier run").arg(report.removed.join(", "));
    if (!report.keptStale.isEmpty())
        also +=
            QStringLiteral("; kept %1, which holds other files").arg(report.keptStale.join(", "));
    std::printf("handout of \"%s\" written to %s: %s, and %d step folders%s\n",
                run.lesson.title.c_str(), qPrintable(QDir(parser.value("out")).absolutePath()),
                qPrintable(report.written.join(", ")), report.stepFolders, qPrintable(also));
    return Success;
}

} // namespace pipestep
