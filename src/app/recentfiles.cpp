// SPDX-License-Identifier: MIT
#include "recentfiles.h"

#include <QMenu>
#include <QSettings>

namespace pipestep {

namespace {
constexpr int maxRecentFiles = 8;
}

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), m_menu(menu)
{
    fill();
}

void RecentFiles::add(const QString& path)
{
    QSettings settings;
    QStringList recent = settings.value("recentFiles").toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > maxRecentFiles)
        recent.removeLast();
    settings.setValue("recentFiles", recent);
    fill();
}

void RecentFiles::fill()
{
    m_menu->clear();
    const QStringList recent = QSettings().value("recentFiles").toStringList();
    for (int i = 0; i < recent.size(); ++i)
        m_menu->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(recent[i]), this,
                          [this, path = recent[i]] { emit openWanted(path); });
    m_menu->setEnabled(!recent.isEmpty());
}

} // namespace pipestep
