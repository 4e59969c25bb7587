// SPDX-License-Identifier: MIT
#include "pixelpanel.h"

#include "explanation.h"
#include "imagecompare.h"
#include "panelexport.h"
#include "stepcontroller.h"
#include "ui_pixelpanel.h"

#include <QAbstractItemView>
#include <QHeaderView>

namespace pipestep {

PixelPanel::PixelPanel(StepController* controller, QWidget* parent)
    : Panel(QStringLiteral("pixel"), tr("Pixel"), controller, parent), m_ui(new Ui::PixelPanel)
{
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    m_ui->historyTable->setModel(&m_model);
    m_ui->colourWorking->hide(); // until a pixel of a smooth-shaded run is chosen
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
    follow(ThePixel);
}

PixelPanel::~PixelPanel()
{
    delete m_ui;
}

QString PixelPanel::heading() const
{
    return m_ui->heading->text();
}

QString PixelPanel::colourWorking() const
{
    return m_ui->colourWorking->isHidden() ? QString() : m_ui->colourWorking->toPlainText();
}

void PixelPanel::setImageCompare(ImageCompare* compare)
{
    m_imageCompare = compare;
    connect(compare, &ImageCompare::changed, this, &PixelPanel::refresh);
}

void PixelPanel::refresh()
{
    const auto pixel = m_controller->selectedPixel();
    if (!m_controller->hasTrace() || !pixel) {
        m_model.setHistory({});
        m_ui->heading->setText(
            tr("Click a pixel in the viewport to see every polygon that wrote to it (or, in the "
               "viewport, Enter, then Alt+arrows)."));
        m_ui->colourWorking->hide();
        return;
    }
    const Cursor& cursor = m_controller->cursor();
    PixelHistory history = cursor.pixelHistory(pixel->x(), pixel->y());
    // The summary as core writes it, the same a depth or owner prompt's working starts with.
    QString text = QString::fromStdString(
        pixelSummary(cursor.trace(), cursor.buffers(), history, pixel->x(), pixel->y()));
    // Their image is compared with the run's end: before it, that end is not known yet.
    if (m_imageCompare && m_imageCompare->comparable() && cursor.step().stage == Stage::Image)
        text += ' ' + m_imageCompare->pixelText(pixel->x(), pixel->y());
    m_ui->heading->setText(text);
    m_model.setHistory(std::move(history));
    m_columns->fit(false);
    // Smooth shading works each pixel's colour out on its own (flat: the Shading panel's).
    const Explanation colour =
        pixelShadingExplanation(cursor.trace(), cursor.buffers(), pixel->x(), pixel->y());
    m_ui->colourWorking->setVisible(!colour.blocks.empty());
    if (!colour.blocks.empty())
        m_ui->colourWorking->setHtml(QString::fromStdString(explanationHtml(colour)));
}

std::optional<QImage> PixelPanel::snapshotPicture(const QString&) const
{
    if (!m_controller->selectedPixel())
        return std::nullopt; // no pixel chosen, no history to show
    return documentImage(tableHtml(heading(), m_model, 0, m_model.rowCount()));
}

} // namespace pipestep
