// SPDX-License-Identifier: MIT
#pragma once

#include "colormap.h"
#include "lessonrun.h"
#include "pixeldifference.h"
#include "wireframe.h"

#include <QByteArray>
#include <QImage>
#include <QString>

#include <array>
#include <vector>

namespace pipestep {

// What a handout shows of one step besides the lesson's words.
struct HandoutStep {
    QImage image;     // the colour image at the step, from the z-buffer on (else null)
    QImage zbuffer;   // the depth heatmap with its legend
    QImage wireframe; // the transformed polygons, until the z-buffer begins (else null)
    // A step that compares: run A's and B's pictures (their images, or their wireframes before
    // the z-buffer), the difference of the images, how their settings differ and the pixels of each
    // kind.
    bool compares = false;
    QImage compareA, compareB, difference;
    std::string aHas, bHas; // what each has that the other has not, in words
    std::array<int64_t, kPixelDifferences> counts{};
    // A step that names an animation: the GIF (step-NN/animation.gif) and what it shows.
    QByteArray animation;
    QString animationCaption;
};

// The pictures of a step at a cursor, leaving out what `hidden` names.
HandoutStep handoutStep(const Cursor& cursor, Colormap colormap, int highlight,
                        const WireframeHidden& hidden = {});

// Adds run A of a step's comparison, its cursor at B's step or the nearest one A has.
// (`withholdMistakes`: the step asks which mistake B is made with, so the captions say only
// whose runs they are.)
void addComparison(HandoutStep& step, const Cursor& b, const Cursor& a, int highlight,
                   const WireframeHidden& hidden = {}, bool withholdMistakes = false);

struct HandoutOptions {
    // For the PDF: the images named stepNN-image.png, stepNN-zbuffer.png and
    // stepNN-wireframe.png, as the document's resources, and sized for an A4 page. Otherwise
    // one self-contained HTML file with the images inside it.
    bool forPdf = false;
    // The answers worked out at the end; without them, a worksheet.
    bool answers = true;
    // Which steps' answers may be given (one a step; empty: all): from the window, only those
    // answered there. The others are left out, their numbers too, as on a worksheet.
    std::vector<bool> answered;

    bool gives(size_t step) const
    {
        return answers && (answered.empty() || (step < answered.size() && answered[step]));
    }
};

// The handout of a lesson: its narration, the images, the matrices and tables of each step,
// the prompts, and the answers worked out at the end, all from the lesson's runs.
QString handoutHtml(const LessonRun& run, const std::vector<HandoutStep>& steps,
                    const HandoutOptions& options = {});

// The same, as a PDF (A4).
QByteArray handoutPdf(const LessonRun& run, const std::vector<HandoutStep>& steps,
                      HandoutOptions options = {});

} // namespace pipestep
