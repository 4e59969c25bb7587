#include "fittedcolumns.h"

#include <QEvent>
#include <QHeaderView>
#include <QScrollBar>
#include <QTableView>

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
    // Out of sight (a tab behind another) the view would measure a thousand rows, not the
    // few in sight: fitted when it is shown instead.
    if (!m_table->isVisible()) {
        m_pending = m_pending ? std::min(*m_pending, growOnly) : growOnly;
        return;
    }
    m_pending.reset();
    QHeaderView* header = m_table->horizontalHeader();
    const int count = m_table->model() ? m_table->model()->columnCount() : 0;
    for (int c = 0; c < count; ++c) {
        if (m_table->isColumnHidden(c))
            continue;
        // QTableView hides its override; through the base it is public and the same.
        const QAbstractItemView* view = m_table;
        const int wanted = std::max(view->sizeHintForColumn(c), header->sectionSizeHint(c));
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
