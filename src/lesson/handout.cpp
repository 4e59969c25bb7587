// SPDX-License-Identifier: MIT
#include "handout.h"

#include "colourimage.h"
#include "depthheatmap.h"
#include "explanation.h"
#include "handoutpages.h"
#include "handouttables.h"
#include "numbertext.h"
#include "printedpixels.h"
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

// Pictures are made at twice the size they are printed at (kPaper pixels to a CSS pixel, 192
// to the inch on paper), so that lines and text are sharp; their text is kPaperFont, 9 pt
// printed.
constexpr int kPaper = 2;
constexpr int kPaperFont = 12 * kPaper;
// The longer side of a picture of the window beside another (the image and its heatmap, run A
// and the difference) and of a picture alone (the wireframe), in picture pixels: two of the
// first and a legend fill an A4 page's width.
constexpr int kBesideSide = 200 * kPaper;
constexpr int kAloneSide = 300 * kPaper;
// Three in a row (runs A and B and their difference), and two wireframes side by side.
constexpr int kThreeSide = 180 * kPaper;
constexpr int kPairSide = 270 * kPaper;

QString imageTag(const QImage& image, const QString& name, bool inlined)
{
    const QString source = inlined ? QStringLiteral("data:image/png;base64,") +
                                         QString::fromLatin1(pngBytes(image).toBase64())
                                   : name;
    return QStringLiteral("<img src='%1' width='%2' height='%3'>")
        .arg(source)
        .arg(image.width() / kPaper)
        .arg(image.height() / kPaper);
}

// Pictures in a row, each with its caption under it, in the picture's own cell: a row of
// captions of its own is laid out on paper a picture's height lower.
QString pictureRow(const std::vector<std::pair<QString, QString>>& pictures)
{
    QString cells;
    for (const auto& [tag, caption] : pictures)
        cells += "<td>" + tag + "<br><span class='caption'>" + caption + "</span></td>";
    return "<table class='pictures'><tr>" + cells + "</tr></table>";
}

// Run A beside the step's run B: the two pictures in the order the window shows them, the
// difference after them, and what it counts.
QString comparisonHtml(const HandoutStep& step, const QString& number, bool inlineImages,
                       bool drawing)
{
    QString text =
        QStringLiteral("<p><b>Compared with run A</b>, which has %1; B, this step's run, has %2.")
            .arg(escaped(step.aHas), escaped(step.bHas));
    const QString a = imageTag(step.compareA, "step" + number + "-a.png", inlineImages);
    const QString b = imageTag(step.compareB, "step" + number + "-b.png", inlineImages);
    if (!drawing)
        return text + "</p>" + pictureRow({{a, "A"}, {b, "B"}});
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
    return text + pictureRow({{a, "A"},
                              {b, "B"},
                              {imageTag(step.difference, "step" + number + "-difference.png",
                                        inlineImages),
                               "the difference"}});
}

// The step as the lesson puts it: a polygon drawn whole is not named by its last scanline,
// and a fit that is off says so.
QString stepHeading(int number, const Step& at, const Settings& settings)
{
    QString title = QString::fromStdString(stageTitle(at.stage));
    if (at.stage == Stage::Fit && !settings.fit)
        title += QStringLiteral(", switched off");
    if (at.polygon >= 0)
        title += QStringLiteral(", polygon %1").arg(at.polygon);
    if (at.scanline >= 0)
        title += QStringLiteral(", rows up to scanline %1").arg(at.scanline);
    else if (at.stage == Stage::ZBuffer)
        title += QStringLiteral(", all its rows");
    return QStringLiteral("Step %1: %2").arg(number).arg(title);
}

// What a worksheet gives with a step: the numbers of the run its question needs.
QString givenHtml(const LessonStep& step, const Cursor& cursor)
{
    if (step.given.empty())
        return {};
    QString items;
    for (const Quantity& q : step.given) {
        const QuantityValue value = evaluate(q, cursor);
        items += QStringLiteral("<li>%1 = %2</li>")
                     .arg(escaped(quantityLabel(q)), escaped(answerText(value.values)));
    }
    return QStringLiteral("<p><b>Given</b>, from the run:</p><ul>%1</ul>").arg(items);
}

} // namespace

HandoutStep handoutStep(const Cursor& cursor, Colormap colormap, int highlight,
                        const WireframeHidden& hidden)
{
    const Trace& trace = cursor.trace();
    const FrameBuffer& buffers = cursor.buffers();
    HandoutStep step;
    // Only the pictures its page prints: before the z-buffer there is nothing in the image yet,
    // and the polygons are the picture.
    if (cursor.step().stage >= Stage::ZBuffer) {
        step.image = printedColourImage(trace, buffers, kBesideSide, kPaperFont);
        step.zbuffer = printedDepthHeatmap(
            buffers, cursor.hasCulled() ? drawableDepthRange(trace) : DepthRange(), colormap,
            kBesideSide, kPaperFont);
    } else {
        step.wireframe = wireframeImage(trace, cursor.step(), highlight, hidden,
                                        {kAloneSide, 1.0 * kPaper, kPaperFont});
    }
    return step;
}

void addComparison(HandoutStep& step, const Cursor& b, const Cursor& a, int highlight,
                   const WireframeHidden& hidden, bool withholdMistakes)
{
    QImage imageA, imageB, difference;
    std::vector<PixelDifference> kinds;
    compareRows(a.buffers(), ownerPalette(a.trace()), b.buffers(), ownerPalette(b.trace()), 0,
                b.trace().height(), imageA, imageB, difference, kinds, step.counts);
    const bool drawing = b.step().stage >= Stage::ZBuffer;
    step.compares = true;
    const PrintSize pair{kPairSide, 1.0 * kPaper, kPaperFont};
    step.compareA = drawing ? printedColourImage(a.trace(), a.buffers(), kThreeSide, kPaperFont)
                            : wireframeImage(a.trace(), a.step(), highlight, hidden, pair);
    step.compareB = drawing ? printedColourImage(b.trace(), b.buffers(), kThreeSide, kPaperFont)
                            : wireframeImage(b.trace(), b.step(), highlight, hidden, pair);
    step.difference = printedWindowPicture(difference, kThreeSide, kPaperFont);
    if (withholdMistakes) {
        step.aHas = "the lecture's pipeline";
        step.bHas = "a student's renderer";
    } else {
        step.aHas = settingsChange(b.trace().settings, a.trace().settings);
        step.bHas = settingsChange(a.trace().settings, b.trace().settings);
    }
}

namespace {

// The document's head and the lesson's title, lecture and scene.
QString documentStart(const LessonRun& run)
{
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
            "h2{border-bottom:1px solid #ccc;margin-top:1.6em}"
            // Qt's layout makes a line that holds a picture 1.4 times its height under the
            // body's line-height, which would put a caption far below its picture on paper.
            "table.pictures td{border:none;padding:0 4px;text-align:center;line-height:100%}"
            "p.pictures{line-height:100%}"
            ".caption{color:#555}</style></head><body>")
            .arg(escaped(lesson.title));
    html += QStringLiteral("<h1>%1</h1>").arg(escaped(lesson.title));
    if (!lesson.slide.empty())
        html += QStringLiteral("<p class='slide'>Lecture: %1</p>").arg(escaped(lesson.slide));
    html += QStringLiteral("<p class='slide'>Scene: %1, %2 polygon%3.</p>")
                .arg(escaped(lesson.scene))
                .arg(run.scene->polygons.size())
                .arg(run.scene->polygons.size() == 1 ? "" : "s");
    return html;
}

// A step's pictures: a comparison's A, B and difference; from the z-buffer on the image and
// its heatmap; before it the polygons, which are the picture then. Then its animation, named.
QString picturesHtml(const HandoutStep& pictures, const Cursor& cursor, const QString& number,
                     bool inlineImages)
{
    const Step at = cursor.step();
    const bool drawing = at.stage == Stage::ZBuffer || at.stage == Stage::Image;
    QString html;
    if (pictures.compares) {
        html += comparisonHtml(pictures, number, inlineImages, drawing);
    } else if (drawing) {
        html += "<p class='pictures'>" +
                imageTag(pictures.image, "step" + number + "-image.png", inlineImages) +
                "&nbsp;&nbsp;&nbsp;" + // a gap a PDF keeps too (it has no image margins)
                imageTag(pictures.zbuffer, "step" + number + "-zbuffer.png", inlineImages) + "</p>";
        if (printedPixels(QSize(cursor.trace().width(), cursor.trace().height()), kBesideSide).grid)
            html += QStringLiteral(
                "<p class='slide'>Pixels are numbered x across, y down. Checked squares: "
                "no polygon is drawn there yet (the image shows the background).</p>");
    } else {
        html += "<p class='pictures'>" +
                imageTag(pictures.wireframe, "step" + number + "-wireframe.png", inlineImages) +
                "</p>";
    }
    if (!pictures.animation.isEmpty()) {
        // A page cannot play it: there it is named, beside the handout.
        const QString file = QStringLiteral("step-%1/animation.gif").arg(number);
        if (inlineImages)
            html += QStringLiteral("<p><img src='data:image/gif;base64,%1' "
                                   "style='max-width:100%'></p>")
                        .arg(QString::fromLatin1(pictures.animation.toBase64()));
        html += QStringLiteral("<p class='slide'>Animation: %1 (%2).</p>")
                    .arg(pictures.animationCaption.toHtmlEscaped(),
                         inlineImages ? QStringLiteral("also %1").arg(file)
                                      : QStringLiteral("in %1 beside this handout").arg(file));
    }
    return html;
}

// The answers, worked out after the steps' pages in the order they were asked. A working that
// starts as an earlier answer's did (the same matrices) says so instead of printing them
// again; a table both a step's page and an answer print is on the step's page, and the answer
// points to it.
class AnswerPages {
public:
    // Asked from the window before it was answered there.
    void withheld(int question, size_t step, const Prompt& prompt)
    {
        m_parts.push_back({QStringLiteral("<h3>Question %1 (step %2)</h3>%3<p class='slide'>Not "
                                          "answered in the window yet: its answer is left out. "
                                          "<code>pipestep-cli handout</code> writes every "
                                          "answer.</p>")
                               .arg(question)
                               .arg(step + 1)
                               .arg(markdownHtml(prompt.question)),
                           QString(), question});
    }

    void answered(int question, size_t step, const Prompt& prompt, const QuantityValue& value,
                  const QString& tables)
    {
        const QString revealed = prompt.reveal ? QStringLiteral("<p>At %1, after the step:</p>")
                                                     .arg(escaped(stepTitle(*prompt.reveal)))
                                               : QString();
        m_parts.push_back(
            {QStringLiteral("<h3>Question %1 (step %2)</h3>%3<p><b>Answer: %4</b></p>%5%6")
                 .arg(question)
                 .arg(step + 1)
                 .arg(markdownHtml(prompt.question),
                      QString::fromStdString(answerText(value.values)), revealed,
                      working(value.worked)),
             tables, question});
    }

    QString html(PrintedOnce& once) const
    {
        QString answers;
        for (const auto& [text, tables, number] : m_parts)
            answers += text + once(tables, QStringLiteral("question %1").arg(number));
        return answers;
    }

private:
    QString working(const std::string& worked)
    {
        QStringList lines = QString::fromStdString(worked).split('\n');
        while (!lines.isEmpty() && lines.last().trimmed().isEmpty())
            lines.removeLast();
        int sameAs = 0;
        qsizetype same = 0;
        for (size_t k = 0; k < m_workings.size(); ++k) {
            qsizetype n = 0;
            while (n < lines.size() && n < m_workings[k].size() && lines[n] == m_workings[k][n])
                ++n;
            if (n > same) {
                same = n;
                sameAs = static_cast<int>(k) + 1;
            }
        }
        m_workings.push_back(lines);
        QString html;
        if (same >= 4 && same == lines.size())
            html = QStringLiteral("<p class='slide'>The working is as under question %1.</p>")
                       .arg(sameAs);
        else if (same >= 4)
            html = QStringLiteral("<p class='slide'>The working starts as under question "
                                  "%1; then:</p>")
                       .arg(sameAs);
        else
            same = 0;
        // (Wrapped: a long line of working is not cut at the page's edge.)
        if (same < lines.size())
            html += "<pre style='white-space: pre-wrap'>" +
                    lines.mid(same).join('\n').toHtmlEscaped() + "</pre>";
        return html;
    }

    struct Part {
        QString text, tables;
        int question;
    };
    std::vector<Part> m_parts;
    std::vector<QStringList> m_workings; // each answer's, one line a line
};

// Every question's answer, from where its prompt reveals it, as the window checks it.
std::vector<Asked> askedIn(const LessonRun& run)
{
    std::vector<Asked> asked;
    const Lesson& lesson = run.lesson;
    for (size_t i = 0; i < lesson.steps.size(); ++i)
        if (lesson.steps[i].prompt) {
            Cursor answer = run.answerCursorAt(i);
            asked.push_back({static_cast<int>(asked.size()) + 1, i,
                             evaluate(lesson.steps[i].prompt->quantity, answer).values});
        }
    return asked;
}

// A step's tables unless they answer a question still to come (on a worksheet, any).
QString openTablesHtml(const PageTables& tables, const std::vector<Asked>& asked, size_t step,
                       const HandoutOptions& options, PrintedOnce& once)
{
    std::vector<Asked> open;
    for (const Asked& a : asked)
        if (!options.gives(a.step) || a.step > step)
            open.push_back(a);
    const QStringList answering = answersIn(tables, open);
    return answering.isEmpty()
               ? once(tables.html, QStringLiteral("step %1's page").arg(step + 1))
               : QStringLiteral("<p class='slide'>This step's table is left out: it "
                                "answers question%1 %2.</p>")
                     .arg(answering.size() == 1 ? "" : "s", answering.join(", "));
}

} // namespace

QString handoutHtml(const LessonRun& run, const std::vector<HandoutStep>& steps,
                    const HandoutOptions& options)
{
    const Lesson& lesson = run.lesson;
    QString html = documentStart(run);
    AnswerPages answers;
    int question = 0;
    const std::vector<int> named = namedPolygons(lesson);
    PrintedOnce once;
    const std::vector<Asked> asked = askedIn(run);
    for (size_t i = 0; i < lesson.steps.size(); ++i) {
        const LessonStep& step = lesson.steps[i];
        Cursor cursor = run.cursorAt(i);
        // A step a page: a heading never strands at the foot of one, a table never splits.
        html += QStringLiteral("<h2%1>%2</h2>")
                    .arg(i ? " style='page-break-before: always'" : "")
                    .arg(stepHeading(static_cast<int>(i + 1), step.at, cursor.trace().settings));
        // On paper, the words without the window's keys and panels.
        html += markdownHtml(step.handout.empty() ? step.text : step.handout);
        html += givenHtml(step, cursor);
        if (i < steps.size())
            html +=
                picturesHtml(steps[i], cursor, QStringLiteral("%1").arg(i + 1, 2, 10, QChar('0')),
                             !options.forPdf);
        // A question's step keeps its numbers for the answers, at the end.
        if (!step.prompt) {
            html += openTablesHtml(stageTables(cursor.trace(), cursor, cursor.step(), named), asked,
                                   i, options, once);
            continue;
        }
        ++question;
        html += QStringLiteral("<div class='prompt'><p><b>Question %1.</b></p>%2"
                               "<p>Your answer: ______________________</p></div>")
                    .arg(question)
                    .arg(markdownHtml(step.prompt->question));
        if (!options.gives(i)) {
            answers.withheld(question, i, *step.prompt);
            continue;
        }
        // Taken where the prompt reveals it, as the window checks it.
        Cursor answer = run.answerCursorAt(i);
        const QuantityValue value = evaluate(step.prompt->quantity, answer);
        // (A worksheet has no answers to point back to.)
        const QString tables = options.answers && workedNeedsTables(step.prompt->quantity.kind)
                                   ? stageTables(answer.trace(), answer, answer.step(), named,
                                                 step.prompt->quantity.scanline)
                                         .html
                                   : QString();
        answers.answered(question, i, *step.prompt, value, tables);
    }
    const QString answerPages = answers.html(once);
    if (!answerPages.isEmpty() && options.answers)
        html += "<h2 style='page-break-before: always'>Answers</h2>" + answerPages;
    return html + "</body></html>";
}

QByteArray handoutPdf(const LessonRun& run, const std::vector<HandoutStep>& steps,
                      HandoutOptions options)
{
    QTextDocument doc;
    for (size_t i = 0; i < steps.size(); ++i) {
        const QString number = QStringLiteral("%1").arg(i + 1, 2, 10, QChar('0'));
        auto add = [&](const char* name, const QImage& image) {
            if (!image.isNull())
                doc.addResource(QTextDocument::ImageResource,
                                QUrl("step" + number + "-" + name + ".png"), image);
        };
        add("image", steps[i].image);
        add("zbuffer", steps[i].zbuffer);
        add("wireframe", steps[i].wireframe);
        add("a", steps[i].compareA);
        add("b", steps[i].compareB);
        add("difference", steps[i].difference);
    }
    options.forPdf = true;
    doc.setHtml(handoutHtml(run, steps, options));
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QPdfWriter writer(&buffer);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setTitle(QString::fromStdString(run.lesson.title));
    writer.setCreator(QStringLiteral("PipeStep"));
    // print() sets these margins itself when there are none: measured with them as printed.
    writer.setPageMargins(QMarginsF(2, 2, 2, 2), QPageLayout::Millimeter);
    keepTogether(doc, writer);
    doc.print(&writer);
    return bytes;
}

} // namespace pipestep
