// SPDX-License-Identifier: MIT
#pragma once

#include "animationframes.h"
#include "folderupdate.h"
#include "pipeline.h"

#include <QImage>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace pipestep {

// A turntable: the view's yaw from `fromDegrees` to `toDegrees`, both included, in `frames`
// evenly spaced angles; each frame a whole run at its angle.
struct Turntable {
    double fromDegrees = 0.0;
    double toDegrees = 360.0;
    int frames = 36;
};

struct AnimationOptions {
    int64_t from = 0; // step indices of the run
    int64_t to = -1;  // -1: the run's end
    Granularity by = Granularity::Polygon;
    ViewportView view = ViewportView::Image;
    Colormap colormap = Colormap::Viridis;
    int fps = 10;
    double holdLast = 2.0; // seconds the last frame stays before it plays again
    std::optional<Turntable> turntable;
    RunLimits limits; // a turntable's runs
};

// More frames than a slide can use, and than a GIF of reasonable size holds.
constexpr int kMostAnimationFrames = 5000;
constexpr int kMostFramesPerSecond = 50; // GIF counts in hundredths; browsers slow faster ones
constexpr int64_t kMostFramePixels = 16000000; // a 4000 x 4000 window, or three of 2300 x 2300

// Reads a step as the timeline shows it, "57" (from 1), or as stage:polygon:scanline,
// "z-buffer:4:296", "z-buffer:4" (polygon 4 drawn), "shade:4", "cull", "image".
bool parseAnimationStep(const Trace& trace, const QString& text, int64_t& index, QString& error);
// "FROM:TO:FRAMES", degrees of yaw.
bool parseTurntable(const QString& text, Turntable& turntable, QString& error);

// What a written animation holds.
struct AnimationReport {
    int frames = 0;
    int64_t bytes = 0;
    int exactFrames = 0;      // every pixel in its true colour
    bool paletteExact = true; // the animation's palette holds every colour it showed
    double seconds = 0.0;     // one play, the hold included
};

// Called after each frame with how many are done of how many; false cancels.
using AnimationProgress = std::function<bool(int done, int total)>;

// An animation of a run: its steps from one to another at a granularity, or a turntable of its
// scene and settings, drawn by AnimationFrames and written as a GIF or as a PNG per frame.
class Animation {
public:
    Animation(std::shared_ptr<const Trace> trace, AnimationOptions options);

    // False, with why, when the range is empty or over kMostAnimationFrames, or a setting is
    // out of its range: then nothing can be written.
    bool check(QString& error);
    int frameCount() const { return static_cast<int>(m_count); }
    // The run's steps the frames show (empty for a turntable).
    const std::vector<int64_t>& steps() const { return m_steps; }
    QSize frameSize(); // the first call lays out a frame
    // A frame's time on screen, in hundredths of a second (the last one's with its hold).
    int centiseconds(int frame) const;
    double playSeconds() const; // one play, the hold included

    // Every frame in order, to `frame` (false from it stops); false with `error` when a
    // turntable's run is refused or `progress` cancels.
    bool forEachFrame(const std::function<bool(int k, const QImage& frame)>& frame,
                      const AnimationProgress& progress, QString& error);
    bool writeGif(const WriteSink& sink, const AnimationProgress& progress, AnimationReport& report,
                  QString& error);
    // frame-0001.png ... into `update`'s folder, under `prefix` ("" or "step-03/").
    bool writePngFrames(FolderUpdate& update, const QString& prefix,
                        const AnimationProgress& progress, QString& error);

private:
    std::shared_ptr<const Trace> turntableRun(int frame, QString& error) const;
    double turntableAngle(int frame) const;
    QString turntableCaption(int frame, const Trace& trace) const;

    std::shared_ptr<const Trace> m_trace;
    AnimationOptions m_options;
    std::vector<int64_t> m_steps;
    int64_t m_count = 0;
    bool m_checked = false;
    QSize m_frameSize; // worked out when first asked
};

// frames.json of a folder of PNG frames: the frames in order and each one's time on screen,
// for whoever makes a video of them (and for the next export there, to replace them). A
// snapshot's manifest.json in the same folder is another's and stays.
QByteArray animationFramesManifest(const Animation& animation);
// The files an earlier export of frames wrote into `folder` (frames.json and its frames).
QStringList earlierAnimationFrames(const QString& folder);

// Writes `animation` as a GIF at `path`, whole or not at all (a failure, a cancel or a full
// disk leaves what was there before), making its folder if missing; never over one of the
// command's `inputs` (its scene).
bool writeAnimationFile(Animation& animation, const QString& path,
                        const AnimationProgress& progress, AnimationReport& report, QString& error,
                        const QStringList& inputs = {});

} // namespace pipestep
