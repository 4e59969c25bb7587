// SPDX-License-Identifier: MIT
#pragma once

#include <QDialog>
#include <QKeySequence>

class QMenuBar;

namespace pipestep {

// Every key of the window, read from the actions of its menus (so a new action is listed the
// day it gets a key), grouped by menu, with the keys a view takes itself. Two columns, to fit
// a 720-line projector in presentation fonts.
class ShortcutsDialog : public QDialog {
    Q_OBJECT
public:
    ShortcutsDialog(const QMenuBar* menus, QWidget* parent = nullptr);

    // The table as shown: one row per key, "File", "Open", "Ctrl+O".
    struct Row {
        QString menu, what, keys;
    };
    static QList<Row> rows(const QMenuBar* menus);
    // A key few keyboards have (F13 and up), left out of the list.
    static bool onFewKeyboards(const QKeySequence& key);
};

} // namespace pipestep
