// SPDX-License-Identifier: MIT
#include "shortcutsdialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>

#include <algorithm>

namespace pipestep {

namespace {

// "&Export snapshot..." as a person reads it: "Export snapshot".
QString plainText(QString text)
{
    text.remove(QRegularExpression(QStringLiteral("&(?!&)")));
    if (text.endsWith(QStringLiteral("...")))
        text.chop(3);
    return text;
}

void addRows(const QMenu* menu, const QString& title, QList<ShortcutsDialog::Row>& rows)
{
    for (const QAction* action : menu->actions()) {
        if (action->menu()) {
            addRows(action->menu(), title, rows);
            continue;
        }
        if (action->shortcuts().isEmpty())
            continue;
        QStringList keys;
        for (const QKeySequence& key : action->shortcuts())
            if (!ShortcutsDialog::onFewKeyboards(key))
                keys << key.toString(QKeySequence::NativeText);
        // Undo and Redo carry what they would undo: the list names the action itself.
        QString what = plainText(action->text());
        if (action->objectName() == "actionUndo" || action->objectName() == "actionRedo")
            what = action->objectName().mid(6);
        rows.push_back({title, what, keys.join(QObject::tr(" or "))});
    }
}

} // namespace

bool ShortcutsDialog::onFewKeyboards(const QKeySequence& key)
{
    // Undo's F14 of an old Sun keyboard, among the platform's standard keys.
    const Qt::Key first = key.isEmpty() ? Qt::Key_unknown : key[0].key();
    return first >= Qt::Key_F13 && first <= Qt::Key_F35;
}

QList<ShortcutsDialog::Row> ShortcutsDialog::rows(const QMenuBar* menus)
{
    QList<Row> rows;
    for (const QAction* top : menus->actions())
        if (top->menu())
            addRows(top->menu(), plainText(top->text()), rows);
    // Keys a view takes itself while it has the focus: no menu holds them.
    const QString view = tr("In a view");
    rows.push_back({view, tr("zoom in / out / fit"), "+ / - / 0"});
    rows.push_back(
        {view, tr("pan; in the scene wireframe, turn the view (Shift pans)"), tr("arrow keys")});
    rows.push_back({view, tr("leave an editor for the viewport"), "Esc"});
    return rows;
}

ShortcutsDialog::ShortcutsDialog(const QMenuBar* menus, QWidget* parent) : QDialog(parent)
{
    setObjectName("shortcutsDialog");
    setWindowTitle(tr("Keyboard shortcuts"));
    const QList<Row> all = rows(menus);
    // Two columns, a menu's keys together in one: the break at the group nearest half way.
    int split = 0;
    for (int i = 1; i < all.size(); ++i)
        if (all[i].menu != all[i - 1].menu &&
            std::abs(i - all.size() / 2) < std::abs(split - all.size() / 2))
            split = i;
    auto column = [&](int from, int to) {
        QString html = "<table cellpadding='2'>";
        for (int i = from; i < to; ++i) {
            if (i == from || all[i].menu != all[i - 1].menu)
                html += QStringLiteral("<tr><td colspan='2'><br><i>%1</i></td></tr>")
                            .arg(all[i].menu.toHtmlEscaped());
            html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                        .arg(all[i].keys.toHtmlEscaped(), all[i].what.toHtmlEscaped());
        }
        return html + "</table>";
    };
    auto* list = new QLabel(QStringLiteral("<table><tr><td valign='top'>%1</td><td width='24'>"
                                           "</td><td valign='top'>%2</td></tr></table>")
                                .arg(column(0, split), column(split, all.size())),
                            this);
    list->setObjectName("shortcutsList");
    list->setWordWrap(true); // a narrow screen wraps the longer names
    list->setMargin(4);
    // Scrolled where a screen (a projector's, a font with taller lines) has not its height, so
    // that the OK button stays in sight.
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(list);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(scroll);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    layout->addWidget(buttons);
    // As large as the list, up to nearly the whole screen.
    QSize most(1600, 1000);
    if (const QScreen* s = parent ? parent->screen() : nullptr)
        most = s->availableGeometry().size() * 95 / 100;
    setMaximumSize(most);
    const int width = std::min(list->sizeHint().width() + 2 * layout->contentsMargins().left() +
                                   scroll->verticalScrollBar()->sizeHint().width(),
                               most.width());
    const int inside = width - 2 * layout->contentsMargins().left() -
                       scroll->verticalScrollBar()->sizeHint().width();
    const int height = list->heightForWidth(inside) + buttons->sizeHint().height() +
                       layout->spacing() + layout->contentsMargins().top() +
                       layout->contentsMargins().bottom() + 2;
    resize(width, std::min(height, most.height()));
}

} // namespace pipestep
