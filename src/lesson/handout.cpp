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

QString n4(double v)
{
    return QString::fromStdString(fixedText(v, 4));
}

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

QString matrixTable(const QString& title, const glm::dmat4& m)
{
    QString html = QStringLiteral("<p><b>%1</b></p><table class='matrix'>").arg(title);
    for (int r = 0; r < 4; ++r) {
        html += "<tr>";
        for (int c = 0; c < 4; ++c)
            html += QStringLiteral("<td>%1</td>").arg(n4(m[c][r]));
        html += "</tr>";
    }
    return html + "</table>";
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

// The numbers of the stage the step is at.
QString stageTables(const Trace& t, Cursor& cursor, const Step& step)
{
    const Settings& s = t.settings;
    QString html;
    switch (step.stage) {
    case Stage::Input: {
        html += QStringLiteral("<p>%1 polygons; the window is %2 x %3; ambient (%4, %5, %6).</p>")
                    .arg(t.polygonCount())
                    .arg(s.width)
                    .arg(s.height)
                    .arg(n4(s.ambient.r), n4(s.ambient.g), n4(s.ambient.b));
        html += "<table><tr><th>light</th><th>direction (world)</th><th>intensity</th></tr>";
        for (size_t k = 0; k < t.lights.size(); ++k) {
            const glm::dvec3 d = t.lights[k].direction, i = t.lights[k].intensity;
            html += QStringLiteral("<tr><td>%1</td><td>(%2, %3, %4)</td><td>(%5, %6, %7)</td></tr>")
                        .arg(k + 1)
                        .arg(n4(d.x), n4(d.y), n4(d.z), n4(i.r), n4(i.g), n4(i.b));
        }
        return html + "</table>";
    }
    case Stage::Transform:
        for (size_t i = 0; i < s.operations.size(); ++i)
            html += matrixTable(QStringLiteral("Op %1: %2")
                                    .arg(i + 1)
                                    .arg(QString::fromStdString(operationText(s.operations[i]))),
                                t.operationMatrices[i]);
        return html + matrixTable(QStringLiteral("V = Rx(%1) Ry(%2)")
                                      .arg(n4(s.viewPitchDegrees), n4(s.viewYawDegrees)),
                                  t.view);
    case Stage::Fit:
        return matrixTable(s.fit ? QStringLiteral("F, fit to the window")
                                 : QStringLiteral("F (fit off)"),
                           t.fit) +
               matrixTable(QStringLiteral("M = F V Op_n ... Op_1"), t.combined);
    case Stage::Cull: {
        html += QStringLiteral("<p>%1 visible, %2 culled, %3 degenerate, %4 clipped.</p>")
                    .arg(t.statusCount(PolygonStatus::Visible))
                    .arg(t.statusCount(PolygonStatus::Culled))
                    .arg(t.statusCount(PolygonStatus::Degenerate))
                    .arg(t.statusCount(PolygonStatus::Clipped));
        html +=
            "<table><tr><th>polygon</th><th>n = (v2 - v1) x (v3 - v2)</th><th>decision</th></tr>";
        const int shown = std::min(t.polygonCount(), 48);
        for (int p = 0; p < shown; ++p) {
            const glm::dvec3 n = t.polygons[p].normal;
            html += QStringLiteral("<tr><td>%1</td><td>(%2, %3, %4)</td><td>%5</td></tr>")
                        .arg(p)
                        .arg(n4(n.x), n4(n.y), n4(n.z), escaped(t.statusReason(p)));
        }
        html += "</table>";
        if (shown < t.polygonCount())
            html += QStringLiteral("<p>... and %1 more in polygons.csv.</p>")
                        .arg(t.polygonCount() - shown);
        return html;
    }
    case Stage::Shade: {
        html += QStringLiteral("<p>n^ = (%1, %2, %3)</p>")
                    .arg(n4(t.polygons[step.polygon].unitNormal().x),
                         n4(t.polygons[step.polygon].unitNormal().y),
                         n4(t.polygons[step.polygon].unitNormal().z));
        // The working the Shading panel shows, from the same explanation.
        return html + QString::fromStdString(explanationHtml(shadingExplanation(t, step.polygon)));
    }
    case Stage::EdgeList:
    case Stage::ZBuffer: {
        html += "<table><tr><th>y</th><th>xL</th><th>zL</th><th>xR</th><th>zR</th>"
                "<th>pixels x</th></tr>";
        for (const EdgeRow& row : cursor.edgeList(step.polygon)) {
            const PixelSpan span = coveredPixels(row, t.width());
            const bool current = row.y == step.scanline;
            html +=
                QStringLiteral("<tr%1><td>%2</td><td>%3</td><td>%4</td><td>%5</td><td>%6</td>"
                               "<td>%7</td></tr>")
                    .arg(current ? " class='current'" : "")
                    .arg(row.y)
                    .arg(n4(row.xL), n4(row.zL), n4(row.xR), n4(row.zR),
                         span.count() ? QStringLiteral("%1 to %2").arg(span.first).arg(span.end - 1)
                                      : QStringLiteral("none"));
        }
        return html + "</table>";
    }
    case Stage::Image:
        return QStringLiteral("<p>%1 of %2 pixels drawn.</p>")
            .arg(std::count_if(t.finalBuffers.owner.begin(), t.finalBuffers.owner.end(),
                               [](int32_t o) { return o >= 0; }))
            .arg(t.finalBuffers.pixelCount());
    }
    return html;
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
    return {forThePage(sharpEnlarged(colourImage(trace, buffers), 240)),
            forThePage(depthHeatmapWithLegend(
                buffers, cursor.hasCulled() ? drawableDepthRange(trace) : DepthRange(), colormap)),
            forThePage(wireframeImage(trace, cursor.step(), highlight, hidden))};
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
            "tr.current td{background:#fbd}.prompt{border-left:4px solid #36c;padding:0.3em 0.8em;"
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
                                      "<pre>%5</pre>%6")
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
