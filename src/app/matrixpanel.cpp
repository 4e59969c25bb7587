#include "matrixpanel.h"

#include "explanation.h"
#include "numbertext.h"
#include "stepcontroller.h"
#include "ui_matrixpanel.h"

#include <QHeaderView>
#include <QMenu>
#include <QScrollBar>
#include <QSplitter>

#include <algorithm>

namespace pipestep {

namespace {

QString n4(double value)
{
    return QString::fromStdString(fixedText(value, 4));
}

// A 4x4 as on the slides: row by row, translation in the last column.
QString matrixHtml(const QString& title, const glm::dmat4& m)
{
    QString html = QStringLiteral("<p><b>%1</b></p><table cellspacing='0' cellpadding='4' "
                                  "border='1'>")
                       .arg(title);
    for (int r = 0; r < 4; ++r) {
        html += "<tr>";
        for (int c = 0; c < 4; ++c)
            html += QStringLiteral("<td align='right'>%1</td>").arg(n4(m[c][r]));
        html += "</tr>";
    }
    return html + "</table>";
}

} // namespace

MatrixPanel::MatrixPanel(StepController* controller, QWidget* parent)
    : QDockWidget(tr("Matrix"), parent), m_ui(new Ui::MatrixPanel), m_controller(controller)
{
    setObjectName("matrixPanel");
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    m_ui->operationTable->setModel(&m_model);
    m_ui->operationTable->horizontalHeader()->setStretchLastSection(true);
    // The matrices get the room; the editor above can be dragged larger or shut.
    m_ui->matrixSplitter->setStretchFactor(0, 0);
    m_ui->matrixSplitter->setStretchFactor(1, 1);
    m_ui->operationsPart->setMinimumHeight(1); // may be dragged shut: not the panel's minimum
    m_ui->matricesPart->setMinimumHeight(4 * fontMetrics().height());
    m_ui->matrixSplitter->setCollapsible(1, false);
    connect(m_ui->matrixSplitter, &QSplitter::splitterMoved, this,
            [this] { m_splitByHand = true; });

    auto* add = new QMenu(this);
    for (OperationKind kind :
         {OperationKind::Translate, OperationKind::Scale, OperationKind::RotateX,
          OperationKind::RotateY, OperationKind::RotateZ})
        add->addAction(QString::fromStdString(operationName(kind)), this,
                       [this, kind] { m_model.addOperation(kind); });
    m_ui->addButton->setMenu(add);
    auto selectedRow = [this] {
        const QModelIndex current = m_ui->operationTable->currentIndex();
        return current.isValid() ? current.row() : -1;
    };
    connect(m_ui->removeButton, &QToolButton::clicked, this,
            [this, selectedRow] { m_model.removeOperation(selectedRow()); });
    connect(m_ui->upButton, &QToolButton::clicked, this, [this, selectedRow] {
        const int row = selectedRow();
        m_model.moveOperation(row, row - 1);
    });
    connect(m_ui->downButton, &QToolButton::clicked, this, [this, selectedRow] {
        const int row = selectedRow();
        m_model.moveOperation(row, row + 1);
    });
    connect(&m_model, &OperationTableModel::operationsEdited, this, &MatrixPanel::editOperations);
    connect(m_ui->polygonSpin, &QSpinBox::valueChanged, this, &MatrixPanel::showMatrices);
    connect(m_ui->vertexSpin, &QSpinBox::valueChanged, this, &MatrixPanel::showMatrices);
    connect(controller, &StepController::traceChanged, this, &MatrixPanel::traceChanged);
    connect(controller, &StepController::cursorChanged, this, &MatrixPanel::showMatrices);
    connect(controller, &StepController::polygonSelected, this,
            [this](int polygon) { m_ui->polygonSpin->setValue(polygon); });
    traceChanged();
}

MatrixPanel::~MatrixPanel()
{
    delete m_ui;
}

void MatrixPanel::resizeEvent(QResizeEvent* event)
{
    QDockWidget::resizeEvent(event);
    if (m_splitByHand)
        return;
    // The editor as tall as it likes up to 40% of the panel, the matrices the rest; in a short
    // panel (a projector's) the matrices all of it, the editor a handle's drag away.
    const int total = m_ui->matrixSplitter->height();
    const int wanted = m_ui->operationsPart->sizeHint().height();
    const int editor = total * 2 / 5 < wanted / 2 ? 0 : std::min(wanted, total * 2 / 5);
    m_ui->matrixSplitter->setSizes({editor, total - editor});
}

void MatrixPanel::showHtml(const QString& html)
{
    // An edit or a step that changes a few numbers leaves the reader where they were.
    if (html == m_html)
        return;
    m_html = html;
    QScrollBar* bar = m_ui->matrixText->verticalScrollBar();
    const int at = bar->value();
    m_ui->matrixText->setHtml(html);
    bar->setValue(at);
}

QString MatrixPanel::text() const
{
    return m_ui->matrixText->toPlainText();
}

void MatrixPanel::editOperations(const std::vector<Operation>& operations)
{
    if (!m_controller->hasTrace())
        return;
    Settings settings = m_controller->settings();
    const std::vector<Operation>& before = settings.operations;
    // The Edit menu names the change: "Undo add rotate-y 0".
    QString what = tr("operations");
    if (operations.size() == before.size() + 1)
        what = tr("add %1").arg(QString::fromStdString(operationText(operations.back())));
    else if (operations.size() + 1 == before.size())
        what = tr("remove an operation");
    else if (operations.size() == before.size() &&
             std::is_permutation(operations.begin(), operations.end(), before.begin()))
        what = tr("move an operation");
    else if (operations.size() == before.size())
        for (size_t i = 0; i < operations.size(); ++i)
            if (!(operations[i] == before[i]))
                what = tr("change to %1").arg(QString::fromStdString(operationText(operations[i])));
    settings.operations = operations;
    m_controller->editSettings(settings, what);
}

void MatrixPanel::traceChanged()
{
    if (!m_controller->hasTrace()) {
        showHtml(tr("<p>Open a scene to see its matrices.</p>"));
        return;
    }
    const Trace& trace = m_controller->trace();
    if (m_model.operations() != trace.settings.operations) {
        m_model.setOperations(trace.settings.operations);
        // Each operation's name whole, the table at its left edge.
        m_ui->operationTable->resizeColumnsToContents();
        m_ui->operationTable->horizontalScrollBar()->setValue(0);
    }
    const QSignalBlocker block(m_ui->polygonSpin);
    m_ui->polygonSpin->setRange(0, std::max(0, trace.polygonCount() - 1));
    if (m_controller->selectedPolygon() >= 0)
        m_ui->polygonSpin->setValue(m_controller->selectedPolygon());
    showMatrices();
}

void MatrixPanel::showMatrices()
{
    if (!m_controller->hasTrace())
        return;
    const Trace& trace = m_controller->trace();
    const Settings& s = trace.settings;
    const Cursor& cursor = m_controller->cursor();
    // Only the matrices made by this step: the operations' and V at Transform, F and M at Fit.
    if (!cursor.hasTransformed()) {
        showHtml(
            tr("<p>At the Input step no matrix is made yet: the operations' matrices and the view "
               "rotation V come at step 2 (Transform), F and the combined matrix M at step 3 "
               "(Fit). The operations above are the settings they will be made from.</p>"));
        return;
    }
    QString html;
    for (size_t i = 0; i < s.operations.size(); ++i)
        html += matrixHtml(
            tr("Op %1: %2").arg(i + 1).arg(QString::fromStdString(operationText(s.operations[i]))),
            trace.operationMatrices[i]);
    html += matrixHtml(tr("V = Rx(%1°) Ry(%2°), the view rotation")
                           .arg(QString::fromStdString(numberText(s.viewPitchDegrees)),
                                QString::fromStdString(numberText(s.viewYawDegrees))),
                       trace.view);
    if (!cursor.hasFitted()) {
        html += tr("<p>F, the fit, and the combined matrix M = F V Op_n ... Op_1 come at step 3 "
                   "(Fit).</p>");
        showHtml(html);
        return;
    }
    html += matrixHtml(s.fit ? tr("F, fit to the %1 x %2 window").arg(s.width).arg(s.height)
                             : tr("F, fit switched off"),
                       trace.fit);
    const bool translates =
        std::any_of(s.operations.begin(), s.operations.end(),
                    [](const Operation& op) { return op.kind == OperationKind::Translate; });
    if (s.fit && translates)
        html += tr("<p><i>Fit is on: F centres the scene again, so a translation of the whole "
                   "scene does not move it on the screen (look at F's last column). Switch fit "
                   "off in the Scene panel to see it move.</i></p>");
    QString product = "M = F V";
    for (size_t i = s.operations.size(); i > 0; --i)
        product += QStringLiteral(" Op%1").arg(i);
    html += matrixHtml(tr("%1, the combined matrix").arg(product), trace.combined);

    // One vertex through M, row by row: x' = m00 x + m01 y + m02 z + m03, and so on.
    const int p = m_ui->polygonSpin->value();
    if (p < trace.polygonCount()) {
        const int count = trace.polygonVertexCount(p);
        const QSignalBlocker block(m_ui->vertexSpin);
        m_ui->vertexSpin->setRange(1, count);
        const int k = m_ui->vertexSpin->value() - 1;
        // The working as core explains it, the same a prompt's answer shows.
        html += QString::fromStdString(explanationHtml(vertexExplanation(trace, p, k)));
    }
    showHtml(html);
}

} // namespace pipestep
