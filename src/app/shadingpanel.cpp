// SPDX-License-Identifier: MIT
#include "shadingpanel.h"

#include "explanation.h"
#include "numbertext.h"
#include "panelexport.h"
#include "stepcontroller.h"
#include "ui_shadingpanel.h"

#include <glm/geometric.hpp>

namespace pipestep {

ShadingPanel::ShadingPanel(StepController* controller, QWidget* parent)
    : Panel(QStringLiteral("shading"), tr("Shading"), controller, parent),
      m_ui(new Ui::ShadingPanel), m_refresh(new LazyRefresh(this, [this] { refreshNow(); }))
{
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    follow(ThePolygon);
    refresh();
}

ShadingPanel::~ShadingPanel()
{
    delete m_ui;
}

void ShadingPanel::showHtml(const QString& html)
{
    m_html = html;
    m_ui->shadingText->setHtml(html);
}

QString ShadingPanel::html() const
{
    m_refresh->current();
    return m_html;
}

QString ShadingPanel::text() const
{
    m_refresh->current();
    return m_ui->shadingText->toPlainText();
}

void ShadingPanel::refresh()
{
    m_refresh->request();
}

void ShadingPanel::refreshNow()
{
    const int p = m_controller->selectedPolygon();
    if (!m_controller->hasTrace() || p < 0) {
        showHtml(
            tr("<p>Step into a polygon, or select one in the Polygons panel, to see its shading "
               "worked out.</p>"));
        return;
    }
    const Trace& trace = m_controller->trace();
    const Cursor& cursor = m_controller->cursor();
    const PolygonRecord& record = trace.polygons[p];
    // Only what the step knows: stage 3 decides n and the status, the polygon's Shade step
    // its cosines and colour.
    if (!cursor.hasCulled()) {
        showHtml(
            tr("<h3>Polygon %1</h3><p>Its normal n, its status and its shading come at step 4, "
               "Cull, which has not run yet at this step.</p>")
                .arg(p));
        return;
    }
    // n, |n| and the decision as core explains them, as the normal prompts show them too.
    QString html = tr("<h3>Polygon %1</h3>").arg(p) +
                   QString::fromStdString(explanationHtml(normalExplanation(trace, p)));
    if (record.status != PolygonStatus::Visible) {
        html +=
            tr("<p>Only visible polygons are shaded (stage 4a), so this one has no colour.</p>");
        showHtml(html);
        return;
    }
    if (!cursor.hasShaded(p)) {
        html += tr("<p>It is shaded at its own Shade step, step %1; at this step it has no "
                   "cosine or colour yet.</p>")
                    .arg(Cursor::indexOf(trace, {Stage::Shade, p}) + 1);
        showHtml(html);
        return;
    }
    // The working as core explains it, the same tables a handout shows.
    html += QString::fromStdString(explanationHtml(shadingExplanation(trace, p)));
    html += QString::fromStdString(explanationHtml(smoothShadingExplanation(trace, p)));
    showHtml(html);
}

std::optional<QImage> ShadingPanel::snapshotPicture(const QString&) const
{
    return documentImage(html());
}

} // namespace pipestep
