// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>
#include <QStringList>

class QMenu;

namespace pipestep {

class LessonPanel;

// The lessons that come with PipeStep and the Lessons menu over them: stepping through the
// open one, each lesson by its title, a folder of one's own, the handout and the worksheet,
// closing it. What the menu asks for, the window does.
class LessonCatalogue : public QObject {
    Q_OBJECT
public:
    LessonCatalogue(QMenu* menu, LessonPanel* lesson, QObject* parent);

    // The shipped lesson after / before the one at `path` (shippedlessons.h); empty at either
    // end.
    static QString after(const QString& path);
    static QString before(const QString& path);

signals:
    void openWanted(const QString& path);
    void openFolderWanted();
    void handoutWanted(bool answers);
    void closeWanted();

private:
    void fill();
    QMenu* m_menu;
    LessonPanel* m_lesson;
};

} // namespace pipestep
