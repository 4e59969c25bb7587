#include "handout.h"

#include "colourimage.h"
#include "depthheatmap.h"
#include "explanation.h"
#include "numbertext.h"
#include "quantity.h"
#include "snapshot.h"
#include "wireframe.h"

#include <QBuffer>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextDocument>
#include <QUrl>

namespace pipestep {

namespace {

QString escaped(const std::string& text)
{
    return QString::fromStdString(text).toHtmlEscaped();
}

// Markdown to the body of an HTML fragment.
QString markdownHtml(const std::string& markdown)
{
    QTextDocument doc;
    doc.setMarkdown(QString::fromStdString(markdown));
    const QString html = doc.toHtml();
    const qsizetype body = html.indexOf("<body");
    const qsizetype start = html.indexOf('>', body) + 1;
    const qsizetype end = html.lastIndexOf("</body>");
    return body < 0 || end < start ? html : html.mid(start, end - start);
}

// An image at a height, its width in proportion: the picture and the heatmap side by side.
QString imageTag(const QImage& image, const QString& name, bool inlined, int height)
{
    const QString source = inlined ? QStringLiteral("data:image/png;base64,") +
                                         QString::fromLatin1(pngBytes(image).toBase64())
                                   : name;
    const int width = image.height() > 0 ? image.width() * height / image.height() : height;
    return QStringLiteral("<img src='%1' width='%2' height='%3'>")
        .arg(source)
        .arg(width)
        .arg(height);
}

QString html(const Explanation& explanation)
{
    return QString::fromStdString(explanationHtml(explanation));
}

// The numbers of the stage the step is at, as core explains them: the same working the
// panels show.
QString stageTables(const Trace& t, Cursor& cursor, const Step& step)
{
    switch (step.stage) {
    case Stage::Input:
        return html(inputExplanation(t));
    case Stage::Transform:
        return html(transformExplanation(t));
    case Stage::Fit:
        return html(fitExplanation(t));
    case Stage::Cull: {
        // A page's worth; polygons.csv beside the handout has them all.
        constexpr int shown = 48;
        QString tables = html(cullExplanation(t, shown));
        if (t.polygonCount() > shown)
            tables += QStringLiteral("<p>All of them are in the step's polygons.csv.</p>");
        return tables;
    }
    case Stage::Shade:
        return html(normalExplanation(t, step.polygon)) + html(shadingExplanation(t, step.polygon));
    case Stage::EdgeList:
    case Stage::ZBuffer:
        return html(edgeListExplanation(t, cursor.edgeList(step.polygon), step.scanline));
    case Stage::Image: {
        const auto drawn = std::count_if(t.finalBuffers.owner.begin(), t.finalBuffers.owner.end(),
                                         [](int32_t o) { return o >= 0; });
        return QStringLiteral("<p>%1 of %2 pixels drawn.</p>")
            .arg(drawn)
            .arg(t.finalBuffers.pixelCount());
    }
    }
    return {};
}

// Run A beside the step's run B: A's picture, the difference, and what it counts.
QString comparisonHtml(const HandoutStep& step, const QString& number, bool inlineImages,
                       int height, bool drawing)
{
    QString text =
        QStringLiteral("<p><b>Compared with run A</b>, which has %1; B, the run above, has %2.")
            .arg(escaped(step.aHas), escaped(step.bHas));
    if (!drawing)
        return text + "</p><p>" +
               imageTag(step.compareA, "step" + number + "-a.png", inlineImages, height) +
               "<br>A</p>";
    int64_t total = 0;
    for (const int64_t c : step.counts)
        total += c;
    QStringList kinds;
    for (int k = 1; k < kPixelDifferences; ++k)
        if (step.counts[k] > 0)
            kinds << QStringLiteral("<span style='color:#%1'>&#9632;</span> %2 %3")
                         .arg(pixelDifferenceColour(static_cast<PixelDifference>(k)) & 0xffffff, 6,
                              16, QChar('0'))
                         .arg(step.counts[k])
                         .arg(pixelDifferenceName(static_cast<PixelDifference>(k)));
    text += QStringLiteral(" %1 of %2 pixels differ%3</p>")
                .arg(total - step.counts[0])
                .arg(total)
                .arg(kinds.isEmpty() ? QString(".") : ": " + kinds.join(", ") + ".");
    return text + "<p>" +
           imageTag(step.compareA, "step" + number + "-a.png", inlineImages, height) +
           "&nbsp;&nbsp;&nbsp;" +
           imageTag(step.difference, "step" + number + "-difference.png", inlineImages, height) +
           "<br>A, and the difference</p>";
}

QString stepHeading(int number, const Step& step)
{
    return QStringLiteral("Step %1: %2").arg(number).arg(QString::fromStdString(stepTitle(step)));
}

} // namespace

namespace {
// A page shows a picture a few hundred pixels wide: a larger window's (the step's folder has
// it whole) comes down to that, so a lesson of large windows keeps its handout small.
QImage forThePage(const QImage& image)
{
    constexpr int largest = 800;
    if (std::max(image.width(), image.height()) <= largest)
        return image;
    return image.scaled(largest, largest, Qt::KeepAspectRatio, Qt::SmoothTransformation);
}
} // namespace

HandoutStep handoutStep(Cursor& cursor, Colormap colormap, int highlight,
                        const WireframeHidden& hidden)
{
    const Trace& trace = cursor.trace();
    const FrameBuffer& buffers = cursor.buffers();
    HandoutStep step;
    step.image = forThePage(sharpEnlarged(colourImage(trace, buffers), 240));
    step.zbuffer = forThePage(depthHeatmapWithLegend(
        buffers, cursor.hasCulled() ? drawableDepthRange(trace) : DepthRange(), colormap));
    step.wireframe = forThePage(wireframeImage(trace, cursor.step(), highlight, hidden));
    return step;
}

void addComparison(HandoutStep& step, Cursor& b, Cursor& a, int highlight,
                   const WireframeHidden& hidden)
{
    QImage imageA, imageB, difference;
    std::vector<PixelDifference> kinds;
    compareRows(a.buffers(), ownerPalette(a.trace()), b.buffers(), ownerPalette(b.trace()), 0,
                b.trace().height(), imageA, imageB, difference, kinds, step.counts);
    const bool drawing = b.step().stage >= Stage::ZBuffer;
    step.compares = true;
    step.compareA = forThePage(drawing ? sharpEnlarged(imageA, 240)
                                       : wireframeImage(a.trace(), a.step(), highlight, hidden));
    step.difference = forThePage(sharpEnlarged(difference, 240));
    step.aHas = settingsChange(b.trace().settings, a.trace().settings);
    step.bHas = settingsChange(a.trace().settings, b.trace().settings);
}

QString handoutHtml(const LessonRun& run, const std::vector<HandoutStep>& steps,
                    const HandoutOptions& options)
{
    const bool inlineImages = !options.forPdf;
    // The picture and the heatmap side by side: a browser's page is wider than A4's.
    const int pictureHeight = options.forPdf ? 170 : 240;
    const Lesson& lesson = run.lesson;
    QString html =
        QStringLiteral(
            "<!DOCTYPE html><html><head><meta charset='utf-8'><title>%1</title><style>"
            "body{font-family:'DejaVu Sans',sans-serif;max-width:60em;margin:2em "
            "auto;line-height:1.4}"
            "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #999;padding:2px "
            "6px;"
            "text-align:right}th{background:#eee}table.matrix td{min-width:5em}"
            ".prompt{border-left:4px solid #36c;padding:0.3em 0.8em;"
            "background:#f3f6fc}.slide{color:#555}img{margin:0.3em;border:1px solid #ccc}"
            "h2{border-bottom:1px solid #ccc;margin-top:1.6em}</style></head><body>")
            .arg(escaped(lesson.title));
    html += QStringLiteral("<h1>%1</h1>").arg(escaped(lesson.title));
    if (!lesson.slide.empty())
        html += QStringLiteral("<p class='slide'>Lecture: %1</p>").arg(escaped(lesson.slide));
    html += QStringLiteral("<p class='slide'>Scene: %1, %2 polygon%3.</p>")
                .arg(escaped(lesson.scene))
                .arg(run.scene->polygons.size())
                .arg(run.scene->polygons.size() == 1 ? "" : "s");

    QString answers;
    int question = 0;
    for (size_t i = 0; i < lesson.steps.size(); ++i) {
        const LessonStep& step = lesson.steps[i];
        Cursor cursor = run.cursorAt(i);
        const Step at = cursor.step();
        // A step a page: a heading never strands at the foot of one, a table never splits.
        html += QStringLiteral("<h2%1>%2</h2>")
                    .arg(i ? " style='page-break-before: always'" : "")
                    .arg(stepHeading(static_cast<int>(i + 1), at));
        html += markdownHtml(step.text);
        const QString number = QStringLiteral("%1").arg(i + 1, 2, 10, QChar('0'));
        // Before the z-buffer there is nothing in the image yet: the polygons are the picture.
        const bool drawing = at.stage == Stage::ZBuffer || at.stage == Stage::Image;
        if (i < steps.size() && drawing)
            html += "<p>" +
                    imageTag(steps[i].image, "step" + number + "-image.png", inlineImages,
                             pictureHeight) +
                    "&nbsp;&nbsp;&nbsp;" + // a gap a PDF keeps too (it has no image margins)
                    imageTag(steps[i].zbuffer, "step" + number + "-zbuffer.png", inlineImages,
                             pictureHeight) +
                    "</p>";
        else if (i < steps.size())
            html += "<p>" +
                    imageTag(steps[i].wireframe, "step" + number + "-wireframe.png", inlineImages,
                             options.forPdf ? 230 : 280) +
                    "</p>";
        if (i < steps.size() && steps[i].compares)
            html += comparisonHtml(steps[i], number, inlineImages, pictureHeight, drawing);
        // A question's step keeps its numbers for the answers, at the end.
        if (!step.prompt)
            html += stageTables(cursor.trace(), cursor, at);
        if (step.prompt) {
            ++question;
            html += QStringLiteral("<div class='prompt'><p><b>Question %1.</b></p>%2"
                                   "<p>Your answer: ______________________</p></div>")
                        .arg(question)
                        .arg(markdownHtml(step.prompt->question));
            const QuantityValue value = evaluate(step.prompt->quantity, cursor);
            answers += QStringLiteral("<h3>Question %1 (step %2)</h3>%3<p><b>Answer: %4</b></p>"
                                      // (Wrapped: a long line of working is not cut at
                                      // the page's edge.)
                                      "<pre style='white-space: pre-wrap'>%5</pre>%6")
                           .arg(question)
                           .arg(i + 1)
                           .arg(markdownHtml(step.prompt->question),
                                QString::fromStdString(answerText(value.values)),
                                escaped(value.worked), stageTables(cursor.trace(), cursor, at));
        }
    }
    if (!answers.isEmpty() && options.answers)
        html += "<h2 style='page-break-before: always'>Answers</h2>" + answers;
    return html + "</body></html>";
}

QByteArray handoutPdf(const LessonRun& run, const std::vector<HandoutStep>& steps, bool answers)
{
    QTextDocument doc;
    for (size_t i = 0; i < steps.size(); ++i) {
        const QString number = QStringLiteral("%1").arg(i + 1, 2, 10, QChar('0'));
        doc.addResource(QTextDocument::ImageResource, QUrl("step" + number + "-image.png"),
                        steps[i].image);
        doc.addResource(QTextDocument::ImageResource, QUrl("step" + number + "-zbuffer.png"),
                        steps[i].zbuffer);
        doc.addResource(QTextDocument::ImageResource, QUrl("step" + number + "-wireframe.png"),
                        steps[i].wireframe);
        if (steps[i].compares) {
            doc.addResource(QTextDocument::ImageResource, QUrl("step" + number + "-a.png"),
                            steps[i].compareA);
            doc.addResource(QTextDocument::ImageResource, QUrl("step" + number + "-difference.png"),
                            steps[i].difference);
        }
    }
    doc.setHtml(handoutHtml(run, steps, {true, answers}));
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QPdfWriter writer(&buffer);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setTitle(QString::fromStdString(run.lesson.title));
    writer.setCreator(QStringLiteral("PipeStep"));
    doc.print(&writer);
    return bytes;
}

} // namespace pipestep
