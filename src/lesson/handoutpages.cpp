// SPDX-License-Identifier: MIT
#include "handoutpages.h"

#include <QAbstractTextDocumentLayout>
#include <QGuiApplication>
#include <QPagedPaintDevice>
#include <QScreen>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFrame>
#include <QTextLayout>

#include <cmath>
#include <memory>
#include <set>
#include <utility>

namespace pipestep {

namespace {

// The resolution print() takes the document's margins at: the screen's, as Qt's default.
qreal sourceDpi(bool x)
{
    if (QCoreApplication::testAttribute(Qt::AA_Use96Dpi))
        return 96;
    if (const QScreen* screen = QGuiApplication::primaryScreen())
        return std::round(x ? screen->logicalDotsPerInchX() : screen->logicalDotsPerInchY());
    return 100;
}

// A copy of `doc` laid out as QTextDocument::print() lays out its own copy, 2 cm margins and
// pages the device's, but at the screen's resolution.
std::unique_ptr<QTextDocument> printedCopy(const QTextDocument& doc, QPagedPaintDevice& device)
{
    std::unique_ptr<QTextDocument> copy(doc.clone());
    copy->documentLayout()->setPaintDevice(nullptr); // at the screen's resolution, scaled
    QTextFrameFormat format = copy->rootFrame()->frameFormat();
    format.setLeftMargin(static_cast<int>((2 / 2.54) * sourceDpi(true)));
    format.setRightMargin(static_cast<int>((2 / 2.54) * sourceDpi(true)));
    format.setTopMargin(static_cast<int>((2 / 2.54) * sourceDpi(false)));
    format.setBottomMargin(static_cast<int>((2 / 2.54) * sourceDpi(false)));
    copy->rootFrame()->setFrameFormat(format);
    // The device's page at the screen's resolution: laid out at the device's own, a large
    // handout's copy made the sanitizer's leak check fail at exit.
    const qreal scale = sourceDpi(false) / device.logicalDpiY();
    copy->setPageSize(QSizeF(device.width(), device.height()) * scale);
    return copy;
}

int pageOf(qreal y, qreal page)
{
    return static_cast<int>(std::floor(y / page));
}

// Where a block's lines are: a line pushed on to the next page moves within the block, which
// its bounding rectangle does not say.
std::pair<qreal, qreal> linesOf(const QTextBlock& block)
{
    const QTextLayout* lines = block.layout();
    if (!lines || lines->lineCount() == 0)
        return {0, 0};
    const qreal at = lines->position().y();
    const QTextLine last = lines->lineAt(lines->lineCount() - 1);
    return {at + lines->lineAt(0).y(), at + last.y() + last.height()};
}

// The first block of the first thing in `doc` (laid out) that a page cuts and that fits on a
// page of its own, or -1. `kept`: blocks a break is before already.
int firstCut(QTextDocument& doc, const std::set<int>& kept)
{
    QAbstractTextDocumentLayout* layout = doc.documentLayout();
    const qreal page = doc.pageSize().height();
    const QTextFrameFormat root = doc.rootFrame()->frameFormat();
    const qreal room = page - root.topMargin() - root.bottomMargin();
    QTextBlock before;   // the block just before, which leads into a table
    QTextBlock question; // the "Question N." of the answer line to come
    for (QTextFrame::iterator it = doc.rootFrame()->begin(); !it.atEnd(); ++it) {
        if (QTextFrame* frame = it.currentFrame()) {
            const QRectF r = layout->frameBoundingRect(frame);
            if (pageOf(r.top(), page) != pageOf(r.bottom() - 1, page) && r.height() < room) {
                // With the words that lead into it, when they are on the page it starts on.
                if (before.isValid() && !kept.count(before.blockNumber()) &&
                    pageOf(linesOf(before).first, page) == pageOf(r.top(), page))
                    return before.blockNumber();
                const int first = frame->firstCursorPosition().block().blockNumber();
                if (!kept.count(first))
                    return first;
            }
            before = QTextBlock();
            continue;
        }
        const QTextBlock block = it.currentBlock();
        const QString text = block.text();
        if (text.startsWith(QLatin1String("Question ")))
            question = block;
        // A question on a step's page with its answer line; in the answers, with its answer.
        const bool answer = text.startsWith(QLatin1String("Your answer")) ||
                            text.startsWith(QLatin1String("Answer:"));
        if (answer && question.isValid() && !kept.count(question.blockNumber()) &&
            pageOf(linesOf(question).first, page) != pageOf(linesOf(block).second - 1, page))
            return question.blockNumber();
        before = block;
    }
    return -1;
}

// A page break before block `number` of `doc`: before the table it starts, if it does.
void breakBefore(QTextDocument& doc, int number)
{
    QTextCursor at(doc.findBlockByNumber(number));
    if (QTextFrame* frame = at.currentFrame(); frame && frame != doc.rootFrame()) {
        QTextFrameFormat format = frame->frameFormat();
        format.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
        frame->setFrameFormat(format);
        return;
    }
    QTextBlockFormat format = at.blockFormat();
    format.setPageBreakPolicy(format.pageBreakPolicy() | QTextFormat::PageBreak_AlwaysBefore);
    at.setBlockFormat(format);
}

} // namespace

std::vector<int> keepTogether(QTextDocument& doc, QPagedPaintDevice& device)
{
    std::vector<int> breaks;
    std::set<int> kept;
    // One break at a time, from the top: each moves everything after it. Made in the copy too,
    // whose layout follows (one copy: a handout's pictures are large).
    const std::unique_ptr<QTextDocument> copy = printedCopy(doc, device);
    for (int round = 0; round < 200; ++round) {
        copy->pageCount(); // laid out whole (the layout is lazy), again after each break
        const int cut = firstCut(*copy, kept);
        if (cut < 0)
            break;
        breakBefore(*copy, cut);
        breakBefore(doc, cut);
        kept.insert(cut);
        breaks.push_back(cut);
    }
    return breaks;
}

} // namespace pipestep
