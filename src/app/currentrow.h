// SPDX-License-Identifier: MIT
#pragma once

#include <QBrush>
#include <QColor>
#include <QFont>
#include <QVariant>

namespace pipestep {

// How a table marks the row of the step the cursor is at: bold, on a light yellow ground.
// Empty for the other roles.
inline QVariant currentRowStyle(int role)
{
    if (role == Qt::FontRole) {
        QFont bold;
        bold.setBold(true);
        return bold;
    }
    if (role == Qt::BackgroundRole)
        return QBrush(QColor(255, 220, 80, 120));
    return {};
}

} // namespace pipestep
