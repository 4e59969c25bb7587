// pipestep: the step-through debugger for the z-buffer pipeline.
#include "mainwindow.h"
#include "rerunmemory.h"
#include "runlimits.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QStyleFactory>

#include <cstdio>

int main(int argc, char* argv[])
{
    pipestep::keepFreedMemoryForReRuns();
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
    QString error;
    if (parser.isSet(traceLimit) &&
        !pipestep::readTraceLimit(parser.value(traceLimit), limits, error)) {
        std::fprintf(stderr, "pipestep: error: %s\n", qPrintable(error));
        return 2;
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
