// SPDX-License-Identifier: MIT
#pragma once

#include "diagnosis.h"
#include "imagecomparison.h"

#include <QImage>
#include <QObject>
#include <QString>

#include <optional>
#include <vector>

namespace pipestep {

class StepController;

// File > Compare with an image...: the PNG a student's own renderer saved, against the run's
// image at its end, pixel by pixel (imagecomparison.h), made again whenever the run changes;
// and the diagnosis of the lecture's run with each mistake on purpose, made when it opens.
class ImageCompare : public QObject {
    Q_OBJECT
public:
    explicit ImageCompare(StepController* controller, QObject* parent = nullptr);

    // False, with why in `error` and nothing changed, for a file that is not a PNG or not of
    // the run's window size.
    bool open(const QString& path, QString& error);
    void close();
    bool active() const { return !m_theirs.isNull(); }
    // Whether the run's window is the image's size now (a changed size stops the comparing).
    bool comparable() const { return !m_comparison.verdicts.empty(); }

    const QString& path() const { return m_path; }
    const QImage& theirs() const { return m_theirs; }
    const ImageComparison& comparison() const { return m_comparison; }
    const QImage& difference() const { return m_difference; } // a pixel a pixel
    // The diagnosis of their image against the lecture's run (these settings without the
    // mistakes turned on), made when it opens, as `pipestep-cli diff --diagnose` makes it.
    const ImageDiagnosis& diagnosis() const { return m_diagnosis; }
    // What the diagnosis found besides the ranking, in diff's sentences: nothing drawn, their
    // fit, their convention, coverage against colour, the polygons most wrong.
    QString fitNote() const;
    // What pixel (x, y) of their image is against the lecture's, in words.
    QString pixelText(int x, int y) const;

signals:
    void changed();

private:
    void compare();

    StepController* m_controller;
    QString m_path;
    QImage m_theirs;
    ImageComparison m_comparison;
    QImage m_difference;
    ImageDiagnosis m_diagnosis;
};

} // namespace pipestep
