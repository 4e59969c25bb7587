// SPDX-License-Identifier: MIT
#include "animation.h"

#include "colourimage.h"
#include "gifencoder.h"
#include "gifpalette.h"
#include "outputnames.h"
#include "regularfile.h"
#include "snapshot.h"
#include "wholefile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cerrno>
#include <cmath>

namespace pipestep {

bool parseAnimationStep(const Trace& trace, const QString& text, int64_t& index, QString& error)
{
    bool number = false;
    const qlonglong n = text.toLongLong(&number);
    if (number) {
        if (n < 1 || n > trace.stepCount) {
            error = QStringLiteral("step %1 is not in the run: its steps are 1 to %2")
                        .arg(text)
                        .arg(trace.stepCount);
            return false;
        }
        index = n - 1;
        return true;
    }
    const QStringList parts = text.split(':');
    const auto stage = stageFromName(parts[0].toStdString());
    if (!stage || parts.size() > 3) {
        error = QStringLiteral("'%1' is not a step: give its number as the timeline shows it, or "
                               "stage:polygon:scanline (z-buffer:4:296, shade:4, cull, image)")
                    .arg(text);
        return false;
    }
    Step step;
    step.stage = *stage;
    const bool perPolygon =
        *stage == Stage::Shade || *stage == Stage::EdgeList || *stage == Stage::ZBuffer;
    if (perPolygon != (parts.size() >= 2) || (parts.size() == 3 && *stage != Stage::ZBuffer)) {
        error = perPolygon ? QStringLiteral("'%1': the %2 stage is per polygon: %2:POLYGON%3")
                                 .arg(text, parts[0], *stage == Stage::ZBuffer ? "[:SCANLINE]" : "")
                           : QStringLiteral("'%1': only the z-buffer stage has a polygon and a "
                                            "scanline")
                                 .arg(text);
        if (perPolygon && parts.size() == 3)
            error = QStringLiteral("'%1': only the z-buffer stage has a scanline").arg(text);
        return false;
    }
    bool ok = true;
    if (parts.size() >= 2)
        step.polygon = parts[1].toInt(&ok);
    if (ok && parts.size() == 3)
        step.scanline = parts[2].toInt(&ok);
    if (!ok) {
        error = QStringLiteral("'%1': the polygon and the scanline are whole numbers").arg(text);
        return false;
    }
    index = Cursor::indexOf(trace, step);
    if (index < 0) {
        error =
            step.polygon >= trace.polygonCount() || step.polygon < 0
                ? QStringLiteral("'%1': the scene has polygons 0 to %2")
                      .arg(text)
                      .arg(trace.polygonCount() - 1)
                : QStringLiteral("'%1' is not in the run: %2")
                      .arg(text, step.scanline >= 0 && trace.polygons[step.polygon].status ==
                                                           PolygonStatus::Visible
                                     ? QStringLiteral("the polygon covers scanlines %1 to %2")
                                           .arg(trace.polygons[step.polygon].firstRow)
                                           .arg(trace.polygons[step.polygon].firstRow +
                                                trace.polygons[step.polygon].rowCount - 1)
                                     : QString::fromStdString(trace.statusReason(step.polygon)));
        return false;
    }
    return true;
}

bool parseTurntable(const QString& text, Turntable& turntable, QString& error)
{
    const QStringList parts = text.split(':');
    bool ok = parts.size() == 3;
    Turntable t;
    if (ok)
        t.fromDegrees = parts[0].toDouble(&ok);
    if (ok)
        t.toDegrees = parts[1].toDouble(&ok);
    if (ok)
        t.frames = parts[2].toInt(&ok);
    if (!ok || !std::isfinite(t.fromDegrees) || !std::isfinite(t.toDegrees)) {
        error = QStringLiteral("--turntable is FROM:TO:FRAMES, degrees of yaw and a whole number "
                               "of frames (0:360:36), not '%1'")
                    .arg(text);
        return false;
    }
    turntable = t;
    return true;
}

Animation::Animation(std::shared_ptr<const Trace> trace, AnimationOptions options)
    : m_trace(std::move(trace)), m_options(std::move(options))
{
}

bool Animation::check(QString& error)
{
    m_checked = false;
    m_steps.clear();
    const AnimationOptions& o = m_options;
    if (o.fps < 1 || o.fps > kMostFramesPerSecond) {
        error = QStringLiteral("the frame rate must be 1 to %1 frames a second (GIF counts time "
                               "in hundredths of a second, and browsers slow faster ones), not %2")
                    .arg(kMostFramesPerSecond)
                    .arg(o.fps);
        return false;
    }
    if (!(o.holdLast >= 0 && o.holdLast <= 60)) {
        error = QStringLiteral("the last frame is held 0 to 60 seconds, not %1").arg(o.holdLast);
        return false;
    }
    // Three frames of this size are held at once: a slide's worth, not a poster's.
    const int64_t views = o.view == ViewportView::All ? 3 : 1;
    if (int64_t(m_trace->width()) * m_trace->height() * views > kMostFramePixels) {
        error = QStringLiteral("a frame of the %1 x %2 window%3 is more than a slide shows (at "
                               "most %4 million pixels): take a smaller --size")
                    .arg(m_trace->width())
                    .arg(m_trace->height())
                    .arg(views > 1 ? QStringLiteral(" three times over") : QString())
                    .arg(kMostFramePixels / 1000000);
        return false;
    }
    if (o.turntable) {
        if (o.turntable->frames < 1 || o.turntable->frames > kMostAnimationFrames) {
            error = QStringLiteral("a turntable has 1 to %1 frames, not %2")
                        .arg(kMostAnimationFrames)
                        .arg(o.turntable->frames);
            return false;
        }
        m_count = o.turntable->frames;
        m_checked = true;
        return true;
    }
    const int64_t last = m_trace->stepCount - 1;
    const int64_t to = o.to < 0 ? last : o.to;
    if (o.from < 0 || o.from > last || to > last || to < o.from) {
        error = QStringLiteral("the range runs from step %1 to step %2: it must go forwards, "
                               "within steps 1 to %3")
                    .arg(o.from + 1)
                    .arg(to + 1)
                    .arg(last + 1);
        return false;
    }
    Cursor cursor(m_trace);
    cursor.seek(o.from);
    m_steps.push_back(o.from);
    while (cursor.index() < to && cursor.stepForward(o.by)) {
        m_steps.push_back(std::min(cursor.index(), to));
        if (static_cast<int64_t>(m_steps.size()) > kMostAnimationFrames) {
            // Polygon is the coarsest: a stage step is each polygon's shade, edge list and
            // z-buffer.
            const QString coarser = o.by == Granularity::Polygon
                                        ? QStringLiteral("a scene of fewer polygons")
                                        : QStringLiteral("--by polygon");
            error =
                QStringLiteral("steps %1 to %2 by %3 make more than %4 frames (%5 at least): "
                               "animate a shorter range, or take %6")
                    .arg(o.from + 1)
                    .arg(to + 1)
                    .arg(QString::fromStdString(granularityName(o.by)))
                    .arg(kMostAnimationFrames)
                    .arg(o.by == Granularity::Scanline ? to - o.from + 1 : kMostAnimationFrames + 1)
                    .arg(coarser);
            m_steps.clear();
            return false;
        }
    }
    m_count = static_cast<int64_t>(m_steps.size());
    m_checked = true;
    return true;
}

int Animation::centiseconds(int frame) const
{
    // Each frame's end rounded to a hundredth, so that the frames keep the rate on average.
    const double per = 100.0 / m_options.fps;
    int time = static_cast<int>(std::lround((frame + 1) * per) - std::lround(frame * per));
    if (frame == frameCount() - 1)
        time += static_cast<int>(std::lround(m_options.holdLast * 100));
    return time;
}

double Animation::turntableAngle(int frame) const
{
    const Turntable& t = *m_options.turntable;
    if (t.frames <= 1)
        return t.fromDegrees;
    return t.fromDegrees + (t.toDegrees - t.fromDegrees) * frame / (t.frames - 1);
}

std::shared_ptr<const Trace> Animation::turntableRun(int frame, QString& error) const
{
    Settings settings = m_trace->settings;
    settings.viewYawDegrees = turntableAngle(frame);
    RunOutcome outcome;
    std::shared_ptr<const Trace> trace =
        run(m_trace->scene, settings, outcome, nullptr, m_options.limits);
    if (!trace) {
        error = QStringLiteral("the run at yaw %1 is refused: %2")
                    .arg(turntableAngle(frame))
                    .arg(QString::fromStdString(outcome.refusal));
        return nullptr;
    }
    return trace;
}

QString Animation::turntableCaption(int frame, const Trace& trace) const
{
    return QStringLiteral("yaw %1 degrees: %2 of %3 polygons visible")
        .arg(QString::number(turntableAngle(frame), 'g', 6))
        .arg(trace.statusCount(PolygonStatus::Visible))
        .arg(trace.polygonCount());
}

QSize Animation::frameSize()
{
    if (m_frameSize.isEmpty())
        m_frameSize = AnimationFrames(m_trace, m_options.view, m_options.colormap).size();
    return m_frameSize;
}

double Animation::playSeconds() const
{
    int total = 0;
    for (int k = 0; k < frameCount(); ++k)
        total += centiseconds(k);
    return total / 100.0;
}

bool Animation::forEachFrame(const std::function<bool(int, const QImage&)>& frame,
                             const AnimationProgress& progress, QString& error)
{
    if (!m_checked && !check(error))
        return false;
    const int count = frameCount();
    std::optional<AnimationFrames> frames;
    if (!m_options.turntable) {
        frames.emplace(m_trace, m_options.view, m_options.colormap);
        frames->showWholePolygons(m_options.by != Granularity::Scanline);
    }
    for (int k = 0; k < count; ++k) {
        if (m_options.turntable) {
            const std::shared_ptr<const Trace> trace = turntableRun(k, error);
            if (!trace)
                return false;
            AnimationFrames still(trace, m_options.view, m_options.colormap);
            const QImage& image = still.frameAt(trace->stepCount - 1, turntableCaption(k, *trace));
            if (!frame(k, image))
                return false;
        } else if (!frame(k, frames->frameAt(m_steps[k]))) {
            return false;
        }
        if (progress && !progress(k + 1, count)) {
            error = QStringLiteral("cancelled");
            return false;
        }
    }
    return true;
}

bool Animation::writeGif(const WriteSink& sink, const AnimationProgress& progress,
                         AnimationReport& report, QString& error)
{
    if (!m_checked && !check(error))
        return false;
    report = {};
    const int count = frameCount();
    // The palette from a dozen frames along the animation, and every polygon's flat colour:
    // a frame the palette does not hold exactly takes a table of its own where it can.
    GifPalette palette;
    const int samples = std::min(count, m_options.turntable ? 6 : 12);
    if (m_options.turntable) {
        for (int s = 0; s < samples; ++s) {
            const int k = samples > 1 ? s * (count - 1) / (samples - 1) : 0;
            const std::shared_ptr<const Trace> trace = turntableRun(k, error);
            if (!trace)
                return false;
            AnimationFrames still(trace, m_options.view, m_options.colormap);
            palette.add(still.frameAt(trace->stepCount - 1, turntableCaption(k, *trace)));
        }
    } else {
        AnimationFrames frames(m_trace, m_options.view, m_options.colormap);
        frames.showWholePolygons(m_options.by != Granularity::Scanline);
        for (int s = 0; s < samples; ++s)
            palette.add(frames.frameAt(m_steps[samples > 1 ? s * (count - 1) / (samples - 1) : 0]));
    }
    // What every frame draws in fixed colours stays exact when the rest is cut: the legend's
    // white and black, the caption's 16 greys, the marks, the backgrounds.
    for (int grey = 0; grey <= 255; grey += 17)
        palette.keep(qRgb(grey, grey, grey));
    for (QRgb fixed : {qRgb(255, 235, 0), qRgb(255, 60, 200), qRgb(32, 32, 32), qRgb(48, 48, 48),
                       qRgb(64, 64, 64), qRgb(128, 128, 128)})
        palette.keep(fixed);
    if (m_options.view != ViewportView::Scene && !m_trace->perPixelColour()) {
        const std::vector<QRgb> colours = ownerPalette(*m_trace);
        for (size_t p = 1; p < colours.size(); ++p)
            if (m_trace->polygons[p - 1].pixelsDrawn > 0)
                palette.add(colours[p], m_trace->polygons[p - 1].pixelsDrawn);
    }

    GifEncoder encoder(frameSize(), palette.colours(), sink);
    if (!encoder.begin(error))
        return false;
    const bool done = forEachFrame(
        [&](int k, const QImage& image) { return encoder.add(image, centiseconds(k), error); },
        progress, error);
    if (!done || !encoder.finish(error))
        return false;
    report.frames = encoder.framesStored();
    report.bytes = encoder.bytes();
    report.exactFrames = encoder.framesExact();
    report.paletteExact = palette.exact();
    report.seconds = playSeconds();
    return true;
}

bool Animation::writePngFrames(FolderUpdate& update, const QString& prefix,
                               const AnimationProgress& progress, QString& error)
{
    return forEachFrame(
        [&](int k, const QImage& image) {
            return update.write(prefix +
                                    QStringLiteral("frame-%1.png").arg(k + 1, 4, 10, QChar('0')),
                                pngBytes(image.convertToFormat(QImage::Format_RGB888)), error);
        },
        progress, error);
}

QByteArray animationFramesManifest(const Animation& animation)
{
    QJsonArray frames, times;
    for (int k = 0; k < animation.frameCount(); ++k) {
        frames << QStringLiteral("frame-%1.png").arg(k + 1, 4, 10, QChar('0'));
        times << animation.centiseconds(k);
    }
    const QJsonObject manifest{
        {"generator", QStringLiteral("PipeStep %1").arg(QCoreApplication::applicationVersion())},
        {"frames", frames},
        {"centiseconds", times},
    };
    return QJsonDocument(manifest).toJson();
}

QStringList earlierAnimationFrames(const QString& folder)
{
    QByteArray bytes;
    QString why;
    if (!readRegularFile(QDir(folder).filePath(QStringLiteral("frames.json")), 1 << 22, bytes, why))
        return {};
    const QJsonObject manifest = QJsonDocument::fromJson(bytes).object();
    if (!manifest["generator"].toString().startsWith("PipeStep"))
        return {};
    // Only names of the frames' own set: an edited list naming "../notes" names nothing.
    QStringList frames{QStringLiteral("frames.json")};
    for (const QJsonValue& name : manifest["frames"].toArray())
        if (isOutputName(OutputSet::Frames, name.toString()))
            frames << name.toString();
    return frames;
}

bool writeAnimationFile(Animation& animation, const QString& path,
                        const AnimationProgress& progress, AnimationReport& report, QString& error,
                        const QStringList& inputs)
{
    if (QFileInfo(path).isDir()) {
        error = QStringLiteral("%1 is a folder: give the GIF's file name").arg(path);
        return false;
    }
    if (!animation.check(error))
        return false;
    std::vector<FileIdentity> identities;
    for (const QString& input : inputs)
        identities.push_back(fileIdentity(input));
    return writeWholeFile(
        path,
        [&](const WriteSink& sink) { return animation.writeGif(sink, progress, report, error); },
        error, identities);
}

} // namespace pipestep
