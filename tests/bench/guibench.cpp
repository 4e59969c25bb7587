// SPDX-License-Identifier: MIT
// How long a step, a scrub or a drag of the view takes to redraw every visible panel of the
// real window, on a big scene. Offscreen, so it measures the application's own drawing, not a
// display server's.
//   guibench SCENE [WxH]
#include "compareactions.h"
#include "mainwindow.h"
#include "rasterview.h"
#include "rerunmemory.h"
#include "viewportpanel.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTest>

#include <algorithm>
#include <cstdio>
#include <random>

using namespace pipestep;

namespace {

struct Figures {
    double median = 0, p95 = 0, worst = 0;
    double updateMedian = 0; // of which the panels' update, before any painting
};

// Each move until the window is redrawn: what changed, as the event loop redraws it (the
// update requests the move posted), or, with whole, every visible widget of the window.
template <class Move>
Figures time(MainWindow& window, int rounds, bool whole, Move move)
{
    std::vector<double> ms, update;
    for (int i = 0; i < rounds; ++i) {
        QElapsedTimer timer;
        timer.start();
        move(i);
        update.push_back(timer.nsecsElapsed() / 1e6);
        if (whole)
            window.repaint();
        else
            QCoreApplication::sendPostedEvents();
        ms.push_back(timer.nsecsElapsed() / 1e6);
    }
    std::sort(ms.begin(), ms.end());
    std::sort(update.begin(), update.end());
    return {ms[ms.size() / 2], ms[ms.size() * 95 / 100], ms.back(), update[update.size() / 2]};
}

} // namespace

int main(int argc, char* argv[])
{
    // Offscreen, on a desktop's 1920 x 1200 screen: the window keeps the size it is given.
    qputenv("QT_QPA_PLATFORM", "offscreen:configfile=" PIPESTEP_DESKTOP_SCREEN);
    keepFreedMemoryForReRuns(); // as the application's main does
    QApplication app(argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: guibench SCENE [WxH]\n");
        return 2;
    }
    int width = 1920, height = 1080;
    if (argc > 2)
        std::sscanf(argv[2], "%dx%d", &width, &height);

    MainWindow window;
    window.resize(1600, 1000);
    window.show();
    StepController& c = window.controller();
    // Big scenes are read and run on a worker: wait for the first run, then time a re-run at
    // the size asked.
    auto settle = [&] {
        while (c.isRunning() || !c.hasTrace())
            QTest::qWait(1);
    };
    // File > Open until the scene is in the window: read, run at the default size, drawn.
    QElapsedTimer opening;
    opening.start();
    if (!window.openScene(argv[1]))
        return 1;
    settle();
    window.repaint();
    std::printf("polygons=%zu open_ms=%.1f (read, run at %dx%d and drawn)\n",
                c.scene().polygons.size(), opening.nsecsElapsed() / 1e6, c.trace().width(),
                c.trace().height());
    Settings settings = c.settings();
    settings.width = width;
    settings.height = height;
    QElapsedTimer rerun;
    rerun.start();
    c.setSettings(settings);
    settle();
    const double rerunMs = rerun.nsecsElapsed() / 1e6;
    if (c.trace().width() != width || c.trace().height() != height) {
        std::fprintf(stderr, "the re-run has %dx%d, not %dx%d\n", c.trace().width(),
                     c.trace().height(), width, height);
        return 1;
    }

    // A drag of the view: 30 turns of one degree, each until the pipeline has run again and
    // the window is redrawn, as the scene view asks for them when the mouse moves.
    RasterView* sceneView =
        window.viewportPanel()->views().at(static_cast<int>(ViewportView::Scene));
    std::vector<double> drag;
    for (int i = 0; i < 30; ++i) {
        const double yaw = c.settings().viewYawDegrees;
        QElapsedTimer timer;
        timer.start();
        emit sceneView->rotateRequested(-1.0, 0.0);
        settle();
        window.repaint();
        drag.push_back(timer.nsecsElapsed() / 1e6);
        if (c.trace().settings.viewYawDegrees == yaw) {
            std::fprintf(stderr, "the view did not turn\n");
            return 1;
        }
    }
    std::sort(drag.begin(), drag.end());
    std::printf("polygons=%zu size=%dx%d drag_ms=%.1f/%.1f/%.1f (median/p95/max)\n",
                c.scene().polygons.size(), c.trace().width(), c.trace().height(),
                drag[drag.size() / 2], drag[drag.size() * 95 / 100], drag.back());

    std::mt19937_64 random(3);
    for (const ViewportView choice : {ViewportView::Image, ViewportView::All}) {
        window.viewportPanel()->setView(choice);
        c.setGranularity(Granularity::Polygon);
        c.seek(c.stepCount() / 3);
        window.repaint();
        QCoreApplication::sendPostedEvents();
        const Figures step = time(window, 100, false, [&](int) { c.stepForward(); });
        const Figures back = time(window, 100, false, [&](int) { c.stepBack(); });
        auto jump = [&](int) {
            c.seek(static_cast<int64_t>(random() % static_cast<uint64_t>(c.stepCount())));
        };
        const Figures scrub = time(window, 100, false, jump);
        const Figures whole = time(window, 100, true, jump);
        std::printf("polygons=%zu size=%dx%d views=%s rerun_ms=%.1f step_ms=%.2f/%.2f/%.2f "
                    "back_ms=%.2f/%.2f/%.2f scrub_ms=%.2f/%.2f/%.2f (median/p95/max) "
                    "update_ms=%.2f/%.2f/%.2f (step/back/scrub median, before painting) "
                    "whole_window_jump_ms=%.2f/%.2f/%.2f\n",
                    c.scene().polygons.size(), c.trace().width(), c.trace().height(),
                    viewportViewInfo(choice).name, rerunMs, step.median, step.p95, step.worst,
                    back.median, back.p95, back.worst, scrub.median, scrub.p95, scrub.worst,
                    step.updateMedian, back.updateMedian, scrub.updateMedian, whole.median,
                    whole.p95, whole.worst);
    }
    // Compare mode: B Gouraud against A flat, each move making both images and their
    // difference again.
    window.compareActions()->compareWithSettings();
    Settings gouraud = c.settings();
    gouraud.shading = Shading::Gouraud;
    c.setSettings(gouraud);
    settle();
    c.seek(c.stepCount() / 3);
    QCoreApplication::sendPostedEvents();
    const Figures compareStep = time(window, 100, false, [&](int) { c.stepForward(); });
    const Figures compareJump = time(window, 100, false, [&](int) {
        c.seek(static_cast<int64_t>(random() % static_cast<uint64_t>(c.stepCount())));
    });
    std::printf("polygons=%zu size=%dx%d compare_step_ms=%.2f/%.2f/%.2f "
                "compare_jump_ms=%.2f/%.2f/%.2f (median/p95/max)\n",
                c.scene().polygons.size(), c.trace().width(), c.trace().height(),
                compareStep.median, compareStep.p95, compareStep.worst, compareJump.median,
                compareJump.p95, compareJump.worst);
    return 0;
}
