// SPDX-License-Identifier: MIT
#include "fittedcolumns.h"

#include <QEvent>
#include <QFontMetrics>
#include <QHeaderView>
#include <QScrollBar>
#include <QStyle>
#include <QTableView>
#include <QTimer>

#include <algorithm>

namespace pipestep {

FittedColumns::FittedColumns(QTableView* table, std::function<void()> afterFit)
    : QObject(table), m_table(table), m_afterFit(std::move(afterFit))
{
    table->installEventFilter(this);
    connect(table->verticalScrollBar(), &QScrollBar::valueChanged, this, [this] { fit(true); });
}

void FittedColumns::fit(bool growOnly)
{
    // Out of sight (a tab behind another) it is fitted when shown.
    if (!m_table->isVisible()) {
        m_pending = true;
        return;
    }
    // Once for all that asks in one turn of the event loop (a step scrolls, fills cells in
    // and may change the font), after the view has laid itself out.
    const bool first = !m_queued;
    m_queued = m_queued ? std::min(*m_queued, growOnly) : growOnly;
    if (first)
        QTimer::singleShot(0, this, [this] {
            const bool grow = m_queued.value_or(true);
            m_queued.reset();
            fitNow(grow);
        });
}

void FittedColumns::fitNow(bool growOnly)
{
    m_pending = false;
    const QAbstractItemModel* model = m_table->model();
    if (!model)
        return;
    // The rows in sight, not all: a million-row table shows twenty of them.
    const int rows = model->rowCount();
    const int top = std::max(0, m_table->rowAt(0));
    // A fit afresh takes at least fifty: a view just shown may not have its height yet, and
    // a taller one later shows more rows without a scroll to say so.
    int bottom = m_table->rowAt(m_table->viewport()->height() - 1);
    if (bottom < 0)
        bottom = rows - 1;
    bottom = std::min(rows - 1, std::clamp(bottom, growOnly ? top : top + 50, top + 100));
    QHeaderView* header = m_table->horizontalHeader();
    const QFontMetrics metrics(m_table->font());
    for (int c = 0; c < model->columnCount(); ++c) {
        if (m_table->isColumnHidden(c))
            continue;
        // The text, in its cell's own font (the row being drawn is bold, and wider), and the
        // item's margins either side; a swatch or icon before it.
        int text = 0;
        for (int r = top; r <= bottom; ++r) {
            const QModelIndex index = model->index(r, c);
            const QString shown = index.data().toString();
            const QVariant font = index.data(Qt::FontRole);
            text = std::max(text,
                            font.canConvert<QFont>()
                                ? QFontMetrics(qvariant_cast<QFont>(font).resolve(m_table->font()))
                                      .horizontalAdvance(shown)
                                : metrics.horizontalAdvance(shown));
        }
        int icon = 0;
        bool decorated = false; // the first row in sight with one says so
        for (int r = top; r <= bottom && !decorated; ++r)
            decorated = model->index(r, c).data(Qt::DecorationRole).isValid();
        if (decorated)
            icon =
                (m_table->iconSize().isValid()
                     ? m_table->iconSize().width()
                     : m_table->style()->pixelMetric(QStyle::PM_SmallIconSize, nullptr, m_table)) +
                8;
        const int wanted = std::max(header->sectionSizeHint(c), text + 12 + icon);
        if (!growOnly || wanted > m_table->columnWidth(c))
            m_table->setColumnWidth(c, wanted);
    }
    if (m_afterFit)
        m_afterFit();
}

bool FittedColumns::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_table && event->type() == QEvent::FontChange)
        fit(false);
    if (watched == m_table && event->type() == QEvent::Show && m_pending)
        fit(false); // afresh: nothing in sight to keep still
    return QObject::eventFilter(watched, event);
}

} // namespace pipestep
