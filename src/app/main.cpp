// pipestep: the step-through debugger for the z-buffer pipeline.
#include "mainwindow.h"
#include "numbertext.h"
#include "runlimits.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QStyleFactory>

#include <cstdio>

int main(int argc, char* argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName("PipeStep");
    QApplication::setOrganizationName("PipeStep");
    QApplication::setApplicationVersion(PIPESTEP_VERSION);
    QApplication::setStyle(QStyleFactory::create("Fusion")); // the same look on every desktop

    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Steps through the z-buffer rendering pipeline of the lecture, showing every number.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("SCENE", "A scene to open: COMP261 format A or B, or OBJ.",
                                 "[SCENE]");
    const QCommandLineOption lesson("lesson", "A lesson to open: its folder.", "FOLDER");
    parser.addOption(lesson);
    const QCommandLineOption traceLimit(
        "trace-limit",
        "The most memory a run's trace may take, in MB (default a quarter of the machine's "
        "memory); a larger run is refused before it starts, and the run shown before stays.",
        "MB");
    parser.addOption(traceLimit);
    parser.process(app);

    pipestep::RunLimits limits = pipestep::defaultRunLimits();
    if (parser.isSet(traceLimit)) {
        long long megabytes = 0;
        if (pipestep::readWholeNumber(parser.value(traceLimit).trimmed().toStdString(),
                                      megabytes) != pipestep::NumberProblem::None ||
            megabytes < 1 || megabytes > 1LL << 40) {
            std::fprintf(stderr,
                         "pipestep: error: --trace-limit must be a whole number of MB, "
                         "1 or more, got '%s'\n",
                         qPrintable(parser.value(traceLimit)));
            return 2;
        }
        limits.maxTraceBytes = static_cast<uint64_t>(megabytes) * 1000000u;
    }

    pipestep::MainWindow window;
    window.controller().setLimits(limits);
    window.show();
    const QStringList files = parser.positionalArguments();
    if (parser.isSet(lesson))
        window.openLesson(parser.value(lesson));
    else if (!files.isEmpty())
        window.openScene(files.first());
    else
        window.openFirstLessonOnFirstStart();
    return app.exec();
}
