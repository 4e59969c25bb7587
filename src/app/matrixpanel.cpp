// SPDX-License-Identifier: MIT
#include "matrixpanel.h"

#include "comparerun.h"
#include "explanation.h"
#include "panelexport.h"
#include "stepcontroller.h"
#include "ui_matrixpanel.h"

#include <QHeaderView>
#include <QMenu>
#include <QScrollBar>
#include <QSplitter>

#include <algorithm>

namespace pipestep {

MatrixPanel::MatrixPanel(StepController* controller, QWidget* parent)
    : Panel(QStringLiteral("matrix"), tr("Matrix"), controller, parent), m_ui(new Ui::MatrixPanel),
      m_refresh(new LazyRefresh(this, [this] { showMatricesNow(); }))
{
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
    m_refresh->current();
    return m_ui->matrixText->toPlainText();
}

QString MatrixPanel::html() const
{
    m_refresh->current();
    return m_html;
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
    m_refresh->request();
}

void MatrixPanel::setCompare(CompareRun* compare)
{
    m_compare = compare;
    connect(compare, &CompareRun::changed, this, &MatrixPanel::showMatrices);
}

void MatrixPanel::showMatricesNow()
{
    if (!m_controller->hasTrace())
        return;
    const Trace& trace = m_controller->trace();
    const Cursor& cursor = m_controller->cursor();
    // Only the matrices made by this step: the operations' and V at Transform, F and M at Fit.
    if (!cursor.hasTransformed()) {
        showHtml(
            tr("<p>At the Input step no matrix is made yet: the operations' matrices and the view "
               "rotation V come at step 2 (Transform), F and the combined matrix M at step 3 "
               "(Fit). The operations above are the settings they will be made from.</p>"));
        return;
    }
    // The matrices as core explains them, the same the handouts and prompts show.
    QString html = QString::fromStdString(explanationHtml(transformExplanation(trace)));
    if (!cursor.hasFitted()) {
        html += tr("<p>F, the fit, and the combined matrix M = F V Op_n ... Op_1 come at step 3 "
                   "(Fit).</p>");
        showHtml(html);
        return;
    }
    html += QString::fromStdString(explanationHtml(fitExplanation(trace)));
    if (m_compare && m_compare->active() && m_compare->aCursor().hasFitted())
        html += QString::fromStdString(
            explanationHtml(combinedComparisonExplanation(m_compare->a(), trace)));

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

std::optional<QImage> MatrixPanel::snapshotPicture(const QString&) const
{
    return documentImage(html());
}

} // namespace pipestep
