#include "shadingpanel.h"

#include "explanation.h"
#include "numbertext.h"
#include "stepcontroller.h"
#include "ui_shadingpanel.h"

#include <glm/geometric.hpp>

namespace pipestep {

namespace {

QString n4(double value)
{
    return QString::fromStdString(fixedText(value, 4));
}

QString vector4(glm::dvec3 v)
{
    return QStringLiteral("(%1, %2, %3)").arg(n4(v.x), n4(v.y), n4(v.z));
}

} // namespace

ShadingPanel::ShadingPanel(StepController* controller, QWidget* parent)
    : QDockWidget(tr("Shading"), parent), m_ui(new Ui::ShadingPanel), m_controller(controller)
{
    setObjectName("shadingPanel");
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    connect(controller, &StepController::traceChanged, this, &ShadingPanel::refresh);
    connect(controller, &StepController::cursorChanged, this, &ShadingPanel::refresh);
    connect(controller, &StepController::polygonSelected, this, &ShadingPanel::refresh);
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

QString ShadingPanel::text() const
{
    return m_ui->shadingText->toPlainText();
}

void ShadingPanel::refresh()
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
    if (trace.settings.shading != Shading::Flat) {
        const Polygon& polygon = trace.scene->polygons[p];
        html += trace.settings.shading == Shading::Gouraud
                    ? tr("<p>Gouraud shading interpolates the colour at each vertex, worked out "
                         "with the vertex normal:</p><ul>")
                    : tr("<p>Phong shading interpolates the vertex normals and applies the "
                         "formula at every pixel. The vertex normals:</p><ul>");
        for (uint32_t k = 0; k < polygon.vertexCount; ++k) {
            const uint32_t vertex = trace.scene->vertexIndex(p, static_cast<int>(k));
            html += QStringLiteral("<li>v%1: n^ = %2")
                        .arg(k + 1)
                        .arg(vector4(trace.vertexNormals[vertex]));
            if (trace.settings.shading == Shading::Gouraud)
                html += tr(", colour %1").arg(vector4(trace.cornerColours[polygon.firstIndex + k]));
            html += "</li>";
        }
        html += "</ul>";
    }
    showHtml(html);
}

} // namespace pipestep
