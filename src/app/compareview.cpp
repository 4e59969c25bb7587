// SPDX-License-Identifier: MIT
#include "compareview.h"

#include "comparerun.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace pipestep {

CompareView::CompareView(CompareRun* compare, QWidget* parent) : QWidget(parent), m_compare(compare)
{
    setObjectName("compareView");
    setMinimumSize(240, 160);
    setFocusPolicy(Qt::StrongFocus); // the viewport's keys stay with it in compare mode
    connect(compare, &CompareRun::changed, this, [this] {
        // A caption may be cut short in a narrow viewport: whole in the tooltip.
        setToolTip(m_compare->active() ? tr("%1.\n%2.\nThe difference: each pixel that "
                                            "differs in its kind's colour.")
                                             .arg(captionA(), captionB())
                                       : QString());
        update();
    });
}

void CompareView::setMistakesWithheld(bool withheld)
{
    if (withheld == m_mistakesWithheld)
        return;
    m_mistakesWithheld = withheld;
    update();
}

QString CompareView::captionA() const
{
    return m_mistakesWithheld ? tr("A: the lecture's pipeline")
                              : tr("A: %1").arg(m_compare->whatAHas());
}

QString CompareView::captionB() const
{
    return m_mistakesWithheld ? tr("B: a student's renderer")
                              : tr("B: %1").arg(m_compare->whatDiffers());
}

QString CompareView::legendText() const
{
    if (!m_compare->active())
        return {};
    if (!m_compare->comparable())
        return tr("The windows differ (A %1 x %2, B %3 x %4): pixels compare only at one size.")
            .arg(m_compare->imageA().width())
            .arg(m_compare->imageA().height())
            .arg(m_compare->imageB().width())
            .arg(m_compare->imageB().height());
    QStringList lines;
    const auto& counts = m_compare->counts();
    int64_t total = 0;
    for (const int64_t c : counts)
        total += c;
    lines << tr("%1 of %2 pixels differ").arg(total - counts[0]).arg(total);
    for (int k = 1; k < kPixelDifferences; ++k)
        lines << tr("%1: %2")
                     .arg(tr(pixelDifferenceName(static_cast<PixelDifference>(k))))
                     .arg(counts[k]);
    return lines.join('\n');
}

void CompareView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    paintComparison(painter, size());
}

QImage CompareView::picture(QSize size) const
{
    QImage image(size, QImage::Format_RGB32);
    QPainter painter(&image);
    painter.setFont(font());
    paintComparison(painter, size);
    return image;
}

void CompareView::paintComparison(QPainter& painter, QSize size) const
{
    painter.fillRect(QRect(QPoint(0, 0), size), palette().window());
    if (!m_compare->active())
        return;
    const QFontMetrics metrics(painter.font());
    const int line = metrics.height(), gap = line / 2;
    const QStringList legend = legendText().split('\n');
    const int legendHeight = static_cast<int>(legend.size()) * line + gap;
    const QString captions[] = {captionA(), captionB(), tr("difference")};
    const QImage* images[] = {&m_compare->imageA(), &m_compare->imageB(), &m_compare->difference()};
    // Side by side or one above another, whichever shows the pictures larger.
    const QSize picture = m_compare->imageA().size();
    const int room = size.height() - legendHeight;
    const QSize across((size.width() - 2 * gap) / 3, room - line - gap);
    const QSize down(size.width(), (room - 3 * (line + gap)) / 3);
    auto scaleIn = [&](QSize pane) {
        if (picture.isEmpty() || pane.width() <= 0 || pane.height() <= 0)
            return 0.0;
        const double scale = std::min(static_cast<double>(pane.width()) / picture.width(),
                                      static_cast<double>(pane.height()) / picture.height());
        return scale >= 1.0 ? std::floor(scale) : scale; // whole, each pixel a sharp square
    };
    const bool sideBySide = scaleIn(across) >= scaleIn(down);
    const QSize pane = sideBySide ? across : down;
    const double scale = scaleIn(pane);
    int bottom = 0; // of the pictures: the legend comes right under them
    for (int i = 0; i < 3; ++i) {
        const QPoint corner = sideBySide ? QPoint(i * (pane.width() + gap), 0)
                                         : QPoint(0, i * (pane.height() + line + gap));
        painter.setPen(palette().windowText().color());
        painter.drawText(QRect(corner, QSize(pane.width(), line)), Qt::AlignLeft | Qt::AlignVCenter,
                         metrics.elidedText(captions[i], Qt::ElideRight, pane.width()));
        const QImage& image = *images[i];
        if (image.isNull() || scale <= 0.0)
            continue;
        const QSize shown(std::max(1, static_cast<int>(image.width() * scale)),
                          std::max(1, static_cast<int>(image.height() * scale)));
        const QRect target(corner + QPoint((pane.width() - shown.width()) / 2, line), shown);
        painter.drawImage(target, image);
        bottom = std::max(bottom, target.bottom() + 1);
    }
    // The legend: a swatch of each kind's colour and its count.
    int top = std::min(size.height() - legendHeight, bottom) + gap;
    for (qsizetype k = 0; k < legend.size(); ++k, top += line) {
        int left = 0;
        if (k > 0 && m_compare->comparable()) {
            const QRect swatch(0, top + line / 6, line * 2 / 3, line * 2 / 3);
            painter.fillRect(swatch,
                             QColor(pixelDifferenceColour(static_cast<PixelDifference>(k))));
            painter.drawRect(swatch);
            left = line;
        }
        painter.setPen(palette().windowText().color());
        painter.drawText(QRect(left, top, size.width() - left, line),
                         Qt::AlignLeft | Qt::AlignVCenter, legend[k]);
    }
}

} // namespace pipestep
