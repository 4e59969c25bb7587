// SPDX-License-Identifier: MIT
// What the window tests share; see windowtest.h.
#include "windowtest.h"

#include "expectedlocale.h"
#include "lessonpanel.h"
#include "numbertext.h"
#include "rasterview.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QTextEdit>

#include <cmath>

namespace pipestep::windowtest {

// The scene most tests open: the repository's own, so every checkout tests the same thing.
QString courseScene()
{
    return QStringLiteral(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer/blocks.txt");
}

QString n4(float v)
{
    return QString::fromStdString(fixedText(v, 4));
}

namespace {

bool underACover(QWidget* widget)
{
    for (QWidget* w = widget; w; w = w->parentWidget())
        if (auto* dock = qobject_cast<QDockWidget*>(w)) {
            auto* sheet =
                dock->widget()->findChild<QWidget*>("answerCover", Qt::FindDirectChildrenOnly);
            return sheet && sheet->isVisible();
        }
    return false;
}

} // namespace

QList<OnScreen> everythingOnScreen(MainWindow* window)
{
    QList<OnScreen> seen;
    for (QWidget* w : window->findChildren<QWidget*>()) {
        if (!w->isVisible() || w->visibleRegion().isEmpty() || underACover(w))
            continue;
        bool inLesson = false;
        for (QWidget* up = w; up; up = up->parentWidget())
            inLesson |= up == window->lessonPanel();
        if (inLesson)
            continue;
        const QString where =
            w->objectName().isEmpty() ? w->metaObject()->className() : w->objectName();
        if (!w->toolTip().isEmpty())
            seen << OnScreen{where + " tooltip", w->toolTip()};
        if (auto* label = qobject_cast<QLabel*>(w))
            seen << OnScreen{where, label->text()};
        else if (auto* edit = qobject_cast<QTextEdit*>(w))
            seen << OnScreen{where, edit->toPlainText()};
        else if (auto* view = qobject_cast<QAbstractItemView*>(w)) {
            QAbstractItemModel* model = view->model();
            for (int r = 0; model && r < model->rowCount(); ++r)
                for (int c = 0; c < model->columnCount(); ++c)
                    for (int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole)})
                        seen << OnScreen{QStringLiteral("%1 row %2 %3")
                                             .arg(where)
                                             .arg(r)
                                             .arg(model->headerData(c, Qt::Horizontal).toString()),
                                         model->index(r, c).data(role).toString()};
        } else if (auto* raster = qobject_cast<RasterView*>(w)) {
            raster->repaint();
            for (const QString& label : raster->labelsShown())
                seen << OnScreen{where + " label", label};
        }
    }
    return seen;
}

// The numbers a text writes, with the decimals each is written to.
QList<std::pair<double, int>> numbersIn(const QString& text)
{
    static const QRegularExpression number(QStringLiteral("(?<![\\w.])-?\\d+(?:\\.(\\d+))?"));
    QList<std::pair<double, int>> numbers;
    for (auto it = number.globalMatch(text); it.hasNext();) {
        const auto match = it.next();
        numbers << std::pair{match.captured(0).toDouble(), int(match.captured(1).size())};
    }
    return numbers;
}

namespace {

// How many significant digits a value has: 0.8742 four, 285 three, 50 and 0.8 one.
int significantDigits(double value)
{
    QString digits = QString::fromStdString(numberText(std::abs(value))).remove('.');
    while (digits.startsWith('0'))
        digits.remove(0, 1);
    while (digits.endsWith('0'))
        digits.chop(1);
    return static_cast<int>(digits.size());
}

} // namespace

// Whether a number written to `decimals` is `value`, for a value of at least `digits`
// significant digits (a round number like 1 or 50 is everywhere; 0.8742 is an answer).
bool writes(std::pair<double, int> number, double value, int digits)
{
    const auto [shown, decimals] = number;
    if (std::abs(shown - value) > 0.5 * std::pow(10.0, -decimals) + 1e-9)
        return false;
    if (significantDigits(value) < digits)
        return false;
    // Written to fewer digits than the value has, it must still show `digits` of them.
    const double magnitude = std::abs(value) < 1 ? 0 : std::floor(std::log10(std::abs(value))) + 1;
    return magnitude + decimals >= digits;
}

QString prepareWindowTests(const QString& settingsPath)
{
    const QString locale = expectedLocaleProblem();
    if (!locale.isEmpty())
        return locale;
    // Settings of this test only, nowhere near a user's: ctest gives the run a home of its own
    // (the file dialogs write there), and Qt's test mode keeps its paths apart.
    const QByteArray home = qgetenv("PIPESTEP_TEST_HOME");
    if (!home.isEmpty() && QDir::homePath() != QString::fromLocal8Bit(home))
        return "the home is " + QDir::homePath() + ", not the test's " +
               QString::fromLocal8Bit(home);
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsPath);
    QApplication::setOrganizationName("PipeStepTest");
    QApplication::setApplicationName("PipeStepTest");
    return {};
}

MainWindow* openWindow()
{
    QSettings().clear();
    auto* window = new MainWindow;
    window->resize(1400, 900);
    window->show();
    window->activateWindow();
    if (!QTest::qWaitForWindowExposed(window) || !QTest::qWaitForWindowActive(window) ||
        !window->openScene(courseScene())) {
        delete window;
        return nullptr;
    }
    return window;
}

void answerFolderDialogs(QTimer& timer, const QString& folder)
{
    timer.setInterval(100);
    QObject::connect(&timer, &QTimer::timeout, &timer, [folder] {
        for (QWidget* w : QApplication::topLevelWidgets())
            if (auto* dialog = qobject_cast<QFileDialog*>(w); dialog && dialog->isVisible()) {
                dialog->setDirectory(folder); // a folder dialog selects where it is
                QMetaObject::invokeMethod(dialog, "accept", Qt::QueuedConnection);
            }
    });
    timer.start();
}

} // namespace pipestep::windowtest
