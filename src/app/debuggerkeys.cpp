// SPDX-License-Identifier: MIT
#include "debuggerkeys.h"

#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMainWindow>

namespace pipestep {

namespace {

// The keys a field of free text needs for its text: typing and moving in it without Ctrl or
// Alt, and the editing keys everyone knows. The rest (Ctrl+E, the F keys) are the window's,
// though a line edit would take some of them (Ctrl+E is its end of line on X11).
bool isTextKey(const QKeyEvent* key)
{
    const Qt::KeyboardModifiers held = key->modifiers() & ~(Qt::ShiftModifier | Qt::KeypadModifier);
    if (key->key() >= Qt::Key_F1 && key->key() <= Qt::Key_F35)
        return false;
    if (held == Qt::NoModifier)
        return true;
    for (QKeySequence::StandardKey editing :
         {QKeySequence::Copy, QKeySequence::Paste, QKeySequence::Cut, QKeySequence::Undo,
          QKeySequence::Redo, QKeySequence::SelectAll, QKeySequence::MoveToNextWord,
          QKeySequence::MoveToPreviousWord, QKeySequence::SelectNextWord,
          QKeySequence::SelectPreviousWord, QKeySequence::DeleteStartOfWord,
          QKeySequence::DeleteEndOfWord})
        if (key->matches(editing))
            return true;
    return false;
}

} // namespace

DebuggerKeys::DebuggerKeys(QMainWindow* window, QWidget* home)
    : QObject(window), m_window(window), m_home(home)
{
    qApp->installEventFilter(this);
}

bool DebuggerKeys::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::ShortcutOverride && event->type() != QEvent::KeyPress)
        return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget || widget->window() != m_window)
        return false;
    const auto* key = static_cast<QKeyEvent*>(event);
    auto* line = qobject_cast<QLineEdit*>(widget);
    const bool freeText = line && !qobject_cast<QAbstractSpinBox*>(line->parentWidget());
    if (event->type() == QEvent::ShortcutOverride && !(freeText && isTextKey(key))) {
        const QKeySequence pressed(key->keyCombination());
        for (QAction* action : m_window->findChildren<QAction*>())
            if (action->isEnabled() && action->shortcuts().contains(pressed))
                return true; // not claimed by the editor: the action's shortcut goes ahead
    }
    bool inATable = false; // a cell's editor: Escape gives up the edit, as everywhere
    for (QWidget* up = widget; up; up = up->parentWidget())
        inATable |= qobject_cast<QAbstractItemView*>(up) != nullptr;
    if (event->type() == QEvent::KeyPress && key->key() == Qt::Key_Escape && !inATable &&
        (line || qobject_cast<QAbstractSpinBox*>(widget))) {
        m_home->setFocus(); // out of the editor, back to the picture
        return true;
    }
    return false;
}

} // namespace pipestep
