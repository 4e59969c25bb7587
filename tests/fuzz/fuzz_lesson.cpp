// SPDX-License-Identifier: MIT
// fuzz_lesson: any bytes as a lesson.json beside two small scenes, read and checked as
// `pipestep-cli check` does: every step's run made (within a small limit), every prompt's
// quantity evaluated against it; and, for small windows, each step's snapshot as a worksheet
// writes it, with what the questions keep back left out.
#include "lessonanimations.h"
#include "lessonrun.h"
#include "snapshot.h"

#include <QDir>
#include <QFile>
#include <QGuiApplication>
#include <QTemporaryDir>

#include <cstdint>

namespace {

QString folder()
{
    static QTemporaryDir dir;
    static bool made = false;
    if (!made) {
        made = true;
        QFile scene(dir.filePath("scene.txt"));
        scene.open(QIODevice::WriteOnly);
        scene.write("0 0 -1\n0 0 5 10 0 5 0 10 5 200 100 50\n2 2 1 12 2 9 2 12 9 50 100 200\n");
        QFile obj(dir.filePath("scene.obj"));
        obj.open(QIODevice::WriteOnly);
        obj.write("v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 1\nf 1 2 3 4\n");
    }
    return dir.path();
}

// A step's animation draws its captions and legend in a font: that takes a GUI application
// (offscreen), made once, before the first input.
void guiApplication()
{
    if (QCoreApplication::instance())
        return;
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "fuzz_lesson";
    static char* argv[] = {name, nullptr};
    static QGuiApplication app(argc, argv);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    guiApplication();
    const QString path = folder();
    QFile lesson(QDir(path).filePath("lesson.json"));
    if (!lesson.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return 0;
    lesson.write(reinterpret_cast<const char*>(data), static_cast<qint64>(size));
    lesson.close();
    pipestep::LessonRun run;
    std::vector<pipestep::LoadError> errors;
    pipestep::RunLimits limits;
    limits.maxTraceBytes = 64 << 20;
    if (pipestep::loadLesson(path, run, errors, limits))
        for (size_t i = 0; i < run.lesson.steps.size(); ++i) {
            pipestep::Cursor cursor = run.cursorAt(i);
            cursor.buffers();
            if (cursor.trace().width() * cursor.trace().height() <= 128 * 128) {
                // Every question open, as on a worksheet: its files made, each drained.
                pipestep::SnapshotOptions snapshot;
                const pipestep::LessonStep& step = run.lesson.steps[i];
                pipestep::AnswerGuard::Shown shown{step.polygon.value_or(-1), step.pixel};
                snapshot.guard = run.guardAt(i, {}, shown);
                for (const pipestep::ExportFile& file : pipestep::snapshotFiles(cursor, snapshot))
                    if (file.pieces)
                        file.pieces([](const char*, size_t) { return true; });
            }
            // A step's animation drawn and encoded, for windows small enough to stay quick.
            pipestep::AnimationOptions options;
            const auto trace = run.trace(i);
            if (trace && trace->width() * trace->height() <= 128 * 128 &&
                pipestep::lessonAnimationOptions(run, i, pipestep::Colormap::Viridis, options)) {
                pipestep::Animation animation(trace, options);
                pipestep::AnimationReport report;
                QString error;
                animation.writeGif([](const char*, size_t) { return true; }, {}, report, error);
            }
        }
    return 0;
}
