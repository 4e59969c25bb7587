// SPDX-License-Identifier: MIT
// A handout's pages: a question is not parted from its answer line, nor a table cut, where a
// page would fall between them.
#include "handoutpages.h"
#include "lessonhandout.h"
#include "lessonrun.h"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QFile>
#include <QGuiApplication>
#include <QPageSize>
#include <QPdfWriter>
#include <QScreen>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFrame>
#include <QTextImageFormat>

#include <cmath>
#include <memory>

using namespace pipestep;

class TestHandoutPages : public QObject {
    Q_OBJECT
private slots:
    void aQuestionKeepsItsAnswerLine();
    void anAnsweredQuestionKeepsItsAnswer();
    void aTableStaysWholeWithItsWords();
    void aPageThatCutsNothingGetsNoBreak();
    void aCaptionSitsUnderItsPicture();
};

namespace {

// An A4 PDF as a handout is written on.
struct Paper {
    QByteArray bytes;
    QBuffer buffer{&bytes};
    std::unique_ptr<QPdfWriter> writer;
    Paper()
    {
        buffer.open(QIODevice::WriteOnly);
        writer = std::make_unique<QPdfWriter>(&buffer);
        writer->setPageSize(QPageSize(QPageSize::A4));
        writer->setPageMargins(QMarginsF(2, 2, 2, 2), QPageLayout::Millimeter);
    }
};

// The page each block is printed on: Qt's own layout of a copy on the paper, as print() makes
// it (2 cm margins at the screen's resolution scaled to the paper, pages of the paper's size).
struct Printed {
    std::unique_ptr<QTextDocument> copy;
    explicit Printed(const QTextDocument& doc, QPdfWriter& paper) : copy(doc.clone())
    {
        copy->documentLayout()->setPaintDevice(&paper);
        QTextFrameFormat format = copy->rootFrame()->frameFormat();
        const qreal dpi = std::round(QGuiApplication::primaryScreen()->logicalDotsPerInchY());
        const int margin = static_cast<int>((2 / 2.54) * dpi);
        format.setLeftMargin(margin); // each side: the root frame has its own already
        format.setRightMargin(margin);
        format.setTopMargin(margin);
        format.setBottomMargin(margin);
        copy->rootFrame()->setFrameFormat(format);
        copy->setPageSize(QSizeF(paper.width(), paper.height()));
        copy->pageCount(); // laid out whole before it is asked where anything is
    }
    int pageOfBlock(int number) const
    {
        const QTextBlock block = copy->findBlockByNumber(number);
        const QTextLayout* lines = block.layout();
        const QTextLine last = lines->lineAt(lines->lineCount() - 1);
        return static_cast<int>(std::floor((lines->position().y() + last.y() + last.height() - 1) /
                                           copy->pageSize().height()));
    }
    // The pages the document's first table starts and ends on.
    std::pair<int, int> pagesOfTable() const
    {
        const QRectF r =
            copy->documentLayout()->frameBoundingRect(copy->rootFrame()->childFrames().first());
        const qreal page = copy->pageSize().height();
        return {static_cast<int>(std::floor(r.top() / page)),
                static_cast<int>(std::floor((r.bottom() - 1) / page))};
    }
    int pageOfBlockTop(int number) const
    {
        const QTextBlock block = copy->findBlockByNumber(number);
        const QTextLayout* lines = block.layout();
        return static_cast<int>(
            std::floor((lines->position().y() + lines->lineAt(0).y()) / copy->pageSize().height()));
    }
};

QString filler(int paragraphs)
{
    QString html;
    for (int i = 0; i < paragraphs; ++i)
        html += QStringLiteral("<p>Paragraph %1 of the words before the question.</p>").arg(i);
    return html;
}

// The block whose text starts with `text`.
int blockStarting(const QTextDocument& doc, const QString& text)
{
    for (QTextBlock b = doc.begin(); b.isValid(); b = b.next())
        if (b.text().startsWith(text))
            return b.blockNumber();
    return -1;
}

// The number of filler paragraphs before `tail` that puts a page between its blocks starting
// `first` and `last` (or, with no `first`, inside its table), found by laying each out.
int fillerThatParts(const QString& tail, const QString& first, const QString& last,
                    QPdfWriter& paper)
{
    for (int n = 1; n < 400; ++n) {
        QTextDocument doc;
        doc.setHtml(filler(n) + tail);
        const Printed printed(doc, paper);
        const bool parted = first.isEmpty()
                                ? printed.pagesOfTable().first != printed.pagesOfTable().second
                                : printed.pageOfBlockTop(blockStarting(doc, first)) !=
                                      printed.pageOfBlock(blockStarting(doc, last));
        if (parted)
            return n;
    }
    return -1;
}

} // namespace

void TestHandoutPages::aQuestionKeepsItsAnswerLine()
{
    Paper paper;
    const QString question =
        QStringLiteral("<p><b>Question 1.</b></p><p>How many pixels does polygon 2 write?</p>"
                       "<p>Your answer: ______________________</p>");
    const int n = fillerThatParts(question, "Question 1.", "Your answer", *paper.writer);
    QVERIFY(n > 0);
    QTextDocument doc;
    doc.setHtml(filler(n) + question);
    const int asked = blockStarting(doc, "Question 1."), answer = blockStarting(doc, "Your answer");
    // Without a break the page falls inside the question.
    QVERIFY(Printed(doc, *paper.writer).pageOfBlockTop(asked) !=
            Printed(doc, *paper.writer).pageOfBlock(answer));
    const std::vector<int> breaks = keepTogether(doc, *paper.writer);
    QCOMPARE(breaks, std::vector<int>{asked});
    const Printed printed(doc, *paper.writer);
    QCOMPARE(printed.pageOfBlockTop(asked), printed.pageOfBlock(answer));
    QCOMPARE(printed.pageOfBlockTop(asked), printed.pageOfBlock(asked - 1) + 1);
}

void TestHandoutPages::anAnsweredQuestionKeepsItsAnswer()
{
    // In the answers at the end, "Question 4 (step 5)" and its question are not left at the foot
    // of a page whose next one begins with "Answer: 21081.4872" (lesson 5's last page did).
    Paper paper;
    const QString question = QStringLiteral(
        "<h3>Question 4 (step 5)</h3><p>What would the slide's 'nz' be for polygon 0?</p>"
        "<p><b>Answer: 21081.4872</b></p><p>a = v2 - v1 = (0.0000, 217.5139, 181.4264)</p>");
    const int n = fillerThatParts(question, "Question 4", "Answer:", *paper.writer);
    QVERIFY(n > 0);
    QTextDocument doc;
    doc.setHtml(filler(n) + question);
    const int asked = blockStarting(doc, "Question 4"), answer = blockStarting(doc, "Answer:");
    QVERIFY(Printed(doc, *paper.writer).pageOfBlockTop(asked) !=
            Printed(doc, *paper.writer).pageOfBlock(answer));
    QCOMPARE(keepTogether(doc, *paper.writer), std::vector<int>{asked});
    const Printed printed(doc, *paper.writer);
    QCOMPARE(printed.pageOfBlockTop(asked), printed.pageOfBlock(answer));
}

void TestHandoutPages::aTableStaysWholeWithItsWords()
{
    Paper paper;
    QString table = QStringLiteral("<p>3 visible, 0 culled.</p><table border='1'>");
    for (int r = 0; r < 12; ++r)
        table += QStringLiteral("<tr><td>%1</td><td>visible: n.z = -100 &lt;= 0</td></tr>").arg(r);
    table += QStringLiteral("</table><p>After the table.</p>");
    // The table's rows parted by a page.
    const int n = fillerThatParts(table, QString(), QString(), *paper.writer);
    QVERIFY(n > 0);
    QTextDocument doc;
    doc.setHtml(filler(n) + table);
    const int words = blockStarting(doc, "3 visible");
    const std::vector<int> breaks = keepTogether(doc, *paper.writer);
    QCOMPARE(breaks.size(), size_t(1));
    const Printed printed(doc, *paper.writer);
    // Whole, and the words that lead into it go with it, on the next page.
    const auto [top, bottom] = printed.pagesOfTable();
    QCOMPARE(top, bottom);
    QCOMPARE(printed.pageOfBlockTop(words), top);
    QCOMPARE(printed.pageOfBlockTop(words), printed.pageOfBlock(words - 1) + 1);
}

void TestHandoutPages::aPageThatCutsNothingGetsNoBreak()
{
    Paper paper;
    QTextDocument doc;
    doc.setHtml(filler(5) + "<p><b>Question 1.</b></p><p>Your answer: ___</p>");
    QVERIFY(keepTogether(doc, *paper.writer).empty());
}

void TestHandoutPages::aCaptionSitsUnderItsPicture()
{
    // Lesson 2's last step prints A, B and the difference in a row, each captioned. On paper
    // the caption is the line after its picture: no more than a line of text below the
    // picture's bottom (the body's 1.4 line height once put it 0.4 of a picture lower).
    LessonRun run;
    std::vector<LoadError> errors;
    QVERIFY(loadLesson(PIPESTEP_SOURCE_DIR "/lessons/02-combining-transformations", run, errors));
    QTemporaryDir dir;
    LessonHandoutOptions options;
    options.pdf = false;
    LessonHandoutReport report;
    QString error;
    QVERIFY2(writeLessonHandout(run, dir.path(), options, report, error), qPrintable(error));
    QFile html(dir.filePath("handout.html"));
    QVERIFY(html.open(QIODevice::ReadOnly));
    QTextDocument doc;
    doc.setHtml(QString::fromUtf8(html.readAll()));
    doc.setTextWidth(800);
    doc.pageCount(); // laid out
    int captions = 0;
    for (QTextBlock b = doc.begin(); b.isValid(); b = b.next()) {
        if (!b.text().endsWith("the difference"))
            continue;
        const QTextLayout* lines = b.layout();
        QCOMPARE(lines->lineCount(), 2); // the picture, then its caption
        qreal pictureHeight = 0;
        for (auto it = b.begin(); !it.atEnd(); ++it)
            if (it.fragment().charFormat().isImageFormat())
                pictureHeight = it.fragment().charFormat().toImageFormat().height();
        QVERIFY(pictureHeight > 100);
        const qreal gap = lines->lineAt(1).y() - (lines->lineAt(0).y() + pictureHeight);
        QVERIFY2(gap < 1.2 * lines->lineAt(1).height(), qPrintable(QString::number(gap)));
        ++captions;
    }
    QCOMPARE(captions, 2); // steps 4 and 8 compare
}

QTEST_MAIN(TestHandoutPages)
#include "tst_handoutpages.moc"
