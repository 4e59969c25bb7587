// SPDX-License-Identifier: MIT
#include "lessoncatalogue.h"

#include "lessonpanel.h"
#include "lessonreader.h"
#include "shippedlessons.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QMenu>

namespace pipestep {

LessonCatalogue::LessonCatalogue(QMenu* menu, LessonPanel* lesson, QObject* parent)
    : QObject(parent), m_menu(menu), m_lesson(lesson)
{
    fill();
}

QString LessonCatalogue::after(const QString& path)
{
    const QStringList all = shippedLessons();
    const int at = all.indexOf(QFileInfo(path).canonicalFilePath());
    return at >= 0 && at + 1 < all.size() ? all[at + 1] : QString();
}

QString LessonCatalogue::before(const QString& path)
{
    const QStringList all = shippedLessons();
    const int at = all.indexOf(QFileInfo(path).canonicalFilePath());
    return at > 0 ? all[at - 1] : QString();
}

void LessonCatalogue::fill()
{
    m_menu->clear();
    QAction* next = m_menu->addAction(tr("&Next lesson step"), m_lesson, &LessonPanel::next);
    next->setObjectName("actionNextLessonStep");
    next->setShortcuts({QKeySequence(Qt::Key_PageDown), QKeySequence(Qt::ALT | Qt::Key_Right)});
    QAction* back = m_menu->addAction(tr("&Previous lesson step"), m_lesson, &LessonPanel::back);
    back->setObjectName("actionPreviousLessonStep");
    back->setShortcuts({QKeySequence(Qt::Key_PageUp), QKeySequence(Qt::ALT | Qt::Key_Left)});
    m_menu->addSeparator();
    const QStringList all = shippedLessons();
    for (int i = 0; i < all.size(); ++i) {
        Lesson lesson;
        LoadError error;
        const QString title = readLesson(all[i], lesson, error)
                                  ? QString::fromStdString(lesson.title)
                                  : QFileInfo(all[i]).fileName();
        m_menu->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(title), this,
                          [this, path = all[i]] { emit openWanted(path); });
    }
    if (all.isEmpty())
        m_menu->addAction(tr("(no lessons found in %1)").arg(shippedLessonsFolder()))
            ->setEnabled(false);
    m_menu->addSeparator();
    m_menu->addAction(tr("&Open a lesson folder..."), this, &LessonCatalogue::openFolderWanted);
    QAction* handout = m_menu->addAction(tr("Write the &handout (answers at the end)..."), this,
                                         [this] { emit handoutWanted(true); });
    QAction* worksheet = m_menu->addAction(tr("Write a &worksheet (no answers)..."), this,
                                           [this] { emit handoutWanted(false); });
    handout->setObjectName("actionWriteHandout");
    worksheet->setObjectName("actionWriteWorksheet");
    QAction* close =
        m_menu->addAction(tr("&Close the lesson"), this, &LessonCatalogue::closeWanted);
    close->setObjectName("actionCloseLesson");
    // What needs an open lesson waits for one.
    for (QAction* needsLesson : {next, back, handout, worksheet, close}) {
        needsLesson->setEnabled(m_lesson->hasLesson());
        connect(m_lesson, &LessonPanel::lessonOpened, needsLesson,
                [needsLesson] { needsLesson->setEnabled(true); });
        connect(m_lesson, &LessonPanel::lessonClosed, needsLesson,
                [needsLesson] { needsLesson->setEnabled(false); });
    }
}

} // namespace pipestep
