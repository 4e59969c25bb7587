#include "pixelpanel.h"

#include "numbertext.h"
#include "stepcontroller.h"
#include "ui_pixelpanel.h"

#include <QAbstractItemView>
#include <QHeaderView>

namespace pipestep {

PixelPanel::PixelPanel(StepController* controller, QWidget* parent)
    : QDockWidget(tr("Pixel"), parent), m_ui(new Ui::PixelPanel), m_controller(controller)
{
    setObjectName("pixelPanel");
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    m_ui->historyTable->setModel(&m_model);
    m_columns = new FittedColumns(m_ui->historyTable);
    m_columns->fit(false);
    m_ui->historyTable->verticalHeader()->hide();
    // Every column whole: a narrow panel scrolls sideways rather than cutting a colour short.
    m_ui->historyTable->horizontalHeader()->setStretchLastSection(false);
    // A write double-clicked: the debugger goes to its step, its polygon selected.
    connect(m_ui->historyTable, &QAbstractItemView::doubleClicked, this,
            [this](const QModelIndex& index) {
                const auto pixel = m_controller->selectedPixel();
                if (!index.isValid() || !pixel)
                    return;
                const int polygon = m_model.history().attempts[index.row()].polygon;
                m_controller->goTo({Stage::ZBuffer, polygon, pixel->y()});
                m_controller->selectPolygon(polygon);
            });
    connect(controller, &StepController::traceChanged, this, &PixelPanel::refresh);
    connect(controller, &StepController::cursorChanged, this, &PixelPanel::refresh);
    connect(controller, &StepController::pixelSelected, this, &PixelPanel::refresh);
}

PixelPanel::~PixelPanel()
{
    delete m_ui;
}

QString PixelPanel::heading() const
{
    return m_ui->heading->text();
}

void PixelPanel::refresh()
{
    const auto pixel = m_controller->selectedPixel();
    if (!m_controller->hasTrace() || !pixel) {
        m_model.setHistory({});
        m_ui->heading->setText(
            tr("Click a pixel in the viewport to see every polygon that wrote to it."));
        return;
    }
    Cursor& cursor = m_controller->cursor();
    PixelHistory history = cursor.pixelHistory(pixel->x(), pixel->y());
    const Trace& trace = cursor.trace();
    const size_t i = static_cast<size_t>(pixel->y()) * trace.width() + pixel->x();
    const FrameBuffer& buffers = cursor.buffers();
    QString text = tr("Pixel (%1, %2), centre (%3, %4).")
                       .arg(pixel->x())
                       .arg(pixel->y())
                       .arg(QString::fromStdString(numberText(pixel->x() + 0.5)),
                            QString::fromStdString(numberText(pixel->y() + 0.5)));
    if (history.attempts.empty()) {
        text += tr(" No polygon has covered it up to this step: depth +inf, background grey.");
    } else {
        const glm::dvec3 c = trace.pixelColour(buffers, i);
        text += tr(" %1 polygon(s) covered it up to this step; it shows polygon %2 at depth %3, "
                   "colour (%4, %5, %6).")
                    .arg(history.attempts.size())
                    .arg(buffers.owner[i])
                    .arg(QString::fromStdString(numberText(buffers.depth[i])))
                    .arg(QString::fromStdString(fixedText(c.r, 3)),
                         QString::fromStdString(fixedText(c.g, 3)),
                         QString::fromStdString(fixedText(c.b, 3)));
    }
    m_ui->heading->setText(text);
    m_model.setHistory(std::move(history));
    m_columns->fit(false);
}

} // namespace pipestep
