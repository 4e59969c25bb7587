#include "commands.h"
#include "numbertext.h"
#include "scenecheck.h"
#include "sceneloader.h"
#include "transforms.h"

#include <QCommandLineParser>

#include <cstdio>

namespace pipestep {

namespace {
QString range(float low, float high)
{
    return QString::fromStdString(significantText(low, 6) + " to " + significantText(high, 6));
}
} // namespace

int checkCommand(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Validates scene files: prints what each holds (polygons, lights, bounding box) and "
        "warnings; errors as FILE:LINE: error: WHAT. Exits with 2 if any file has an error.");
    parser.addPositionalArgument("FILE", "Scene files (COMP261 format A or B, or OBJ).", "FILE...");
    if (const int done = parseCommandLine(parser, "check", arguments); done >= 0)
        return done;
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty())
        return fail("check", "give at least one FILE to check");

    int result = Success;
    for (const QString& path : files) {
        Scene scene;
        LoadError error;
        if (!loadScene(path, scene, error)) {
            std::fprintf(stderr, "%s\n", qPrintable(error.message()));
            result = BadInput;
            continue;
        }
        BoundingBox box;
        for (const glm::vec3& v : scene.vertices)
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
