// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

class QMenu;

namespace pipestep {

// File > Open recent: the last eight scenes opened, newest first, kept between sessions.
class RecentFiles : public QObject {
    Q_OBJECT
public:
    RecentFiles(QMenu* menu, QObject* parent);
    void add(const QString& path);

signals:
    void openWanted(const QString& path);

private:
    void fill();
    QMenu* m_menu;
};

} // namespace pipestep
