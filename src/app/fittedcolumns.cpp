#include "fittedcolumns.h"

#include <QEvent>
#include <QFontMetrics>
#include <QHeaderView>
#include <QIcon>
#include <QScrollBar>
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

int FittedColumns::cellWidth(const QModelIndex& index) const
{
    const QFontMetrics metrics(m_table->font());
    // The text, the item's margins either side, and a swatch or icon before it.
    int width = metrics.horizontalAdvance(index.data(Qt::DisplayRole).toString()) + 12;
    const QVariant decoration = index.data(Qt::DecorationRole);
    if (decoration.isValid())
        width +=
            m_table->iconSize().isValid() ? m_table->iconSize().width() + 4 : metrics.height() + 4;
    return width;
}

void FittedColumns::fit(bool growOnly)
{
    // Out of sight (a tab behind another) it is fitted when shown.
    if (!m_table->isVisible()) {
        m_pending = m_pending ? std::min(*m_pending, growOnly) : growOnly;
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
    m_pending.reset();
    const QAbstractItemModel* model = m_table->model();
    if (!model)
        return;
    // The rows in sight, not all: a million-row table shows twenty of them.
    const int rows = model->rowCount();
    const int top = std::max(0, m_table->rowAt(0));
    // At least fifty: a view just shown may not have its height yet, and a taller one later
    // shows more rows without a scroll to say so.
    int bottom = m_table->rowAt(m_table->viewport()->height() - 1);
    if (bottom < 0)
        bottom = rows - 1;
    bottom = std::min(rows - 1, std::clamp(bottom, top + 50, top + 100));
    QHeaderView* header = m_table->horizontalHeader();
    for (int c = 0; c < model->columnCount(); ++c) {
        if (m_table->isColumnHidden(c))
            continue;
        int wanted = header->sectionSizeHint(c);
        for (int r = top; r <= bottom; ++r)
            wanted = std::max(wanted, cellWidth(model->index(r, c)));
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
        fit(*m_pending);
    return QObject::eventFilter(watched, event);
}

} // namespace pipestep
