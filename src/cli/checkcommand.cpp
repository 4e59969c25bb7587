// SPDX-License-Identifier: MIT
#include "commands.h"
#include "lessonreader.h"
#include "lessonrun.h"
#include "numbertext.h"
#include "scenecheck.h"
#include "sceneloader.h"
#include "settingsoptions.h"
#include "shippedlessons.h"
#include "transforms.h"

#include <QCommandLineParser>

#include <cstdio>

namespace pipestep {

namespace {
QString range(double low, double high)
{
    return QString::fromStdString(significantText(low, 6) + " to " + significantText(high, 6));
}
} // namespace

int checkCommand(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Validates scene files and lessons. For a scene: what it holds (polygons, lights, "
        "bounding box) and warnings. For a lesson (its folder or lesson.json): its JSON, its "
        "scene (a file of its own folder), every step's cursor, every prompt's answer against "
        "the run. Errors as FILE:LINE: error: WHAT; exits with 2 if any file has one.");
    parser.addPositionalArgument("FILE", "Scene files (COMP261 format A or B, or OBJ), or lessons.",
                                 "FILE...");
    SettingsOptions::addTraceLimit(parser);
    if (const int done = parseCommandLine(parser, "check", arguments); done >= 0)
        return done;
    RunLimits limits;
    if (QString error; !SettingsOptions::readTraceLimit(parser, limits, error))
        return fail("check", error);
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty())
        return fail("check", "give at least one FILE to check");

    int result = Success;
    for (const QString& given : files) {
        const QString path = findLesson(given); // a shipped lesson may go by its name
        if (isLessonPath(path)) {
            LessonRun run;
            std::vector<LoadError> errors;
            if (!loadLesson(path, run, errors, limits)) {
                for (const LoadError& e : errors)
                    std::fprintf(stderr, "%s\n", qPrintable(e.message()));
                result = BadInput;
                continue;
            }
            int prompts = 0, comparisons = 0;
            for (const LessonStep& step : run.lesson.steps) {
                prompts += step.prompt.has_value();
                comparisons += step.compare.has_value();
            }
            const std::string compared =
                comparisons ? ", " + std::to_string(comparisons) +
                                  (comparisons == 1 ? " comparison" : " comparisons")
                            : std::string();
            std::printf("%s: lesson \"%s\", %zu steps, %d prompts%s, scene %s with %zu polygon%s\n",
                        qPrintable(lessonFile(path)), run.lesson.title.c_str(),
                        run.lesson.steps.size(), prompts, compared.c_str(),
                        run.lesson.scene.c_str(), run.scene->polygons.size(),
                        run.scene->polygons.size() == 1 ? "" : "s");
            continue;
        }
        Scene scene;
        LoadError error;
        if (!loadScene(path, scene, error)) {
            std::fprintf(stderr, "%s\n", qPrintable(error.message()));
            result = BadInput;
            continue;
        }
        BoundingBox box;
        for (const glm::dvec3& v : scene.vertices)
            box.add(v);
        std::printf("%s: %s, %zu polygons, %zu light%s, x %s, y %s, z %s\n", qPrintable(path),
                    scene.format.c_str(), scene.polygons.size(), scene.lights.size(),
                    scene.lights.size() == 1 ? "" : "s", qPrintable(range(box.min.x, box.max.x)),
                    qPrintable(range(box.min.y, box.max.y)),
                    qPrintable(range(box.min.z, box.max.z)));
        for (const SceneWarning& warning : sceneWarnings(scene))
            std::printf("%s:%d: warning: %s\n", qPrintable(path), warning.line,
                        warning.what.c_str());
    }
    return result;
}

} // namespace pipestep
