// SPDX-License-Identifier: MIT
#include "panel.h"

#include "stepcontroller.h"

namespace pipestep {

Panel::Panel(const QString& id, const QString& title, StepController* controller, QWidget* parent)
    : QDockWidget(title, parent), m_controller(controller), m_id(id)
{
    setObjectName(objectNameOf(id));
}

QString Panel::objectNameOf(const QString& id)
{
    QString name;
    bool upper = false;
    for (const QChar c : id) {
        if (c == '-') {
            upper = true;
            continue;
        }
        name += upper ? c.toUpper() : c;
        upper = false;
    }
    return name + QStringLiteral("Panel");
}

std::optional<QImage> Panel::snapshotPicture(const QString&) const
{
    return std::nullopt;
}

void Panel::setContents(QWidget* contents)
{
    setWidget(contents);
}

void Panel::follow(unsigned also)
{
    connect(m_controller, &StepController::traceChanged, this, [this] { showStep(); });
    connect(m_controller, &StepController::cursorChanged, this, [this] { showStep(); });
    if (also & ThePolygon)
        connect(m_controller, &StepController::polygonSelected, this, [this] { showStep(); });
    if (also & ThePixel)
        connect(m_controller, &StepController::pixelSelected, this, [this] { showStep(); });
}

} // namespace pipestep
