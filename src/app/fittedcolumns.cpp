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
    return QObject::eventFilter(watched, event);
}

} // namespace pipestep
