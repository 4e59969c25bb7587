// SPDX-License-Identifier: MIT
#include "viewportpanel.h"

#include "comparerun.h"
#include "compareview.h"
#include "imagecompare.h"
#include "numbertext.h"
#include "rasterview.h"
#include "stepcontroller.h"
#include "ui_viewportpanel.h"

#include <QApplication>
#include <QEvent>
#include <QHBoxLayout>
#include <QStandardItemModel>
#include <QTimer>

namespace pipestep {

ViewportPanel::ViewportPanel(StepController* controller, QWidget* parent)
    : Panel(QStringLiteral("viewport"), tr("Viewport"), controller, parent),
      m_ui(new Ui::ViewportPanel)
{
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    // The views' list is the one table of them (the difference joins it with your image).
    for (const ViewportViewInfo& info : viewportViews())
        if (info.everywhere)
            m_ui->viewChoice->addItem(tr(info.title));

    m_ui->imageView->setMode(RasterView::Mode::Image);
    m_ui->depthView->setMode(RasterView::Mode::Depth);
    m_ui->sceneView->setMode(RasterView::Mode::Scene);
    for (RasterView* view : views()) {
        view->setController(controller);
        connect(view, &RasterView::viewChanged, this,
                [this, view](double zoom, QPointF centre, bool fitted) {
                    syncView(view, zoom, centre, fitted);
                });
        connect(view, &RasterView::pixelHovered, this, &ViewportPanel::showReadout);
        connect(view, &RasterView::pixelClicked, controller, &StepController::selectPixel);
        connect(view, &RasterView::rotateRequested, this, &ViewportPanel::rotate);
    }
    connect(m_ui->viewChoice, &QComboBox::currentIndexChanged, this, &ViewportPanel::showViews);
    connect(m_ui->colormapChoice, &QComboBox::currentIndexChanged, this, [this] {
        m_ui->depthView->setColormap(colormap());
        emit colormapChanged(colormap());
    });
    connect(m_ui->normalsCheck, &QCheckBox::toggled, m_ui->sceneView, &RasterView::setShowNormals);
    connect(m_ui->fitButton, &QToolButton::clicked, this, [this] {
        for (RasterView* view : views())
            view->fitToWidget();
    });
    connect(m_ui->actualSizeButton, &QToolButton::clicked, this, [this] {
        const QPointF centre = m_ui->imageView->centre();
        for (RasterView* view : views())
            view->setView(1.0, centre, false);
    });

    follow(ThePolygon | ThePixel);
    setView(ViewportView::All); // all three at first: before the z-buffer the image is empty
    showViews(static_cast<int>(ViewportView::All));

    // Every choice whole, whatever the font: the combo boxes as wide as their longest item;
    // the controls go on two rows when one is too narrow for them (a projector's column).
    for (QComboBox* box : {m_ui->viewChoice, m_ui->colormapChoice}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToContents);
        box->setSizePolicy(QSizePolicy::Minimum, QSizePolicy::Fixed);
    }
    m_secondRow = new QHBoxLayout;
    m_ui->layout->insertLayout(1, m_secondRow);
    contents->installEventFilter(this);
}

bool ViewportPanel::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == widget() &&
        (event->type() == QEvent::Resize || event->type() == QEvent::FontChange ||
         event->type() == QEvent::LayoutRequest))
        arrangeControls();
    return QDockWidget::eventFilter(watched, event);
}

void ViewportPanel::arrangeControls()
{
    QWidget* const second[] = {m_ui->colormapLabel, m_ui->colormapChoice, m_ui->normalsCheck,
                               m_ui->fitButton, m_ui->actualSizeButton};
    int needed = m_ui->viewLabel->sizeHint().width() + m_ui->viewChoice->sizeHint().width();
    for (QWidget* w : second)
        needed += w->sizeHint().width() + m_ui->controls->spacing();
    const bool two = needed + 24 > widget()->width();
    if (two == m_twoRows)
        return;
    m_twoRows = two;
    QBoxLayout* to = two ? static_cast<QBoxLayout*>(m_secondRow) : m_ui->controls;
    QBoxLayout* from = two ? m_ui->controls : static_cast<QBoxLayout*>(m_secondRow);
    for (QWidget* w : second) {
        from->removeWidget(w);
        to->insertWidget(two ? to->count() : to->count() - 1, w); // before the spacer
    }
    if (two)
        m_secondRow->addStretch();
    else
        while (m_secondRow->count() > 0)
            delete m_secondRow->takeAt(0);
}

ViewportPanel::~ViewportPanel()
{
    delete m_ui;
}

QList<RasterView*> ViewportPanel::views() const
{
    if (m_differenceView)
        return {m_ui->imageView, m_ui->depthView, m_ui->sceneView, m_differenceView};
    return {m_ui->imageView, m_ui->depthView, m_ui->sceneView};
}

void ViewportPanel::setImageCompare(ImageCompare* compare)
{
    m_imageCompare = compare;
    m_differenceView = new RasterView(m_ui->views);
    m_differenceView->setObjectName("differenceView");
    m_differenceView->setMode(RasterView::Mode::Difference);
    m_differenceView->setImageCompare(compare);
    m_differenceView->setController(m_controller);
    m_differenceView->setAccessibleName(tr("Your image: the difference"));
    m_differenceView->setToolTip(
        tr("Where your image differs from this run's at its end, each kind of pixel in its "
           "colour (the Your image panel counts them); the same pixels dimmed. Click one for "
           "its history"));
    m_differenceView->hide();
    m_ui->views->addWidget(m_differenceView);
    RasterView* difference = m_differenceView;
    connect(difference, &RasterView::viewChanged, this,
            [this, difference](double zoom, QPointF centre, bool fitted) {
                syncView(difference, zoom, centre, fitted);
            });
    connect(difference, &RasterView::pixelHovered, this, &ViewportPanel::showReadout);
    connect(difference, &RasterView::pixelClicked, m_controller, &StepController::selectPixel);
    m_ui->viewChoice->addItem(tr(viewportViewInfo(ViewportView::Difference).title));
    auto update = [this] {
        const bool on = m_imageCompare->active();
        auto* model = qobject_cast<QStandardItemModel*>(m_ui->viewChoice->model());
        if (QStandardItem* item =
                model ? model->item(static_cast<int>(ViewportView::Difference)) : nullptr)
            item->setEnabled(on);
        if (!on && this->view() == ViewportView::Difference)
            setView(ViewportView::Image);
        m_differenceView->refresh();
    };
    connect(compare, &ImageCompare::changed, this, update);
    update();
}

Colormap ViewportPanel::colormap() const
{
    return static_cast<Colormap>(m_ui->colormapChoice->currentIndex());
}

void ViewportPanel::setColormap(Colormap colormap)
{
    m_ui->colormapChoice->setCurrentIndex(static_cast<int>(colormap));
}

ViewportView ViewportPanel::view() const
{
    return static_cast<ViewportView>(std::max(0, m_ui->viewChoice->currentIndex()));
}

void ViewportPanel::setView(ViewportView view)
{
    // (The difference is there only while an image is open: a remembered choice of it is not.)
    if (view == ViewportView::Difference && !(m_imageCompare && m_imageCompare->active()))
        view = ViewportView::Image;
    m_ui->viewChoice->setCurrentIndex(static_cast<int>(view));
}

void ViewportPanel::setPresentation(bool on)
{
    for (RasterView* view : views())
        view->setPresentation(on);
}

void ViewportPanel::showViews(int choice)
{
    // One view, all three side by side, or your image's difference (the views in the table's
    // order, the difference last).
    const ViewportView shown = static_cast<ViewportView>(std::max(0, choice));
    const QList<RasterView*> all = views();
    for (int i = 0; i < all.size(); ++i) {
        // views(): the image, the heatmap, the scene, then the difference.
        const ViewportView own = i < 3 ? static_cast<ViewportView>(i) : ViewportView::Difference;
        all[i]->setVisible(own == ViewportView::Difference
                               ? shown == ViewportView::Difference
                               : shown == ViewportView::All || shown == own);
    }
    m_ui->depthView->setLegendBeside(shown != ViewportView::All);
    refresh();
    emit viewChanged(shown);
}

void ViewportPanel::setCompare(CompareRun* compare)
{
    m_compare = compare;
    m_compareView = new CompareView(compare, widget());
    m_compareView->hide();
    m_ui->layout->insertWidget(m_ui->layout->indexOf(m_ui->views) + 1, m_compareView, 1);
    connect(compare, &CompareRun::changed, this, [this] {
        // Only as compare mode starts or stops: a step in it changes the pictures alone.
        const bool on = m_compare->active();
        if (on == m_compareView->isVisibleTo(widget()))
            return;
        m_ui->views->setVisible(!on);
        m_compareView->setVisible(on);
        m_ui->viewChoice->setEnabled(!on);
        if (!on)
            refresh();
        // The keyboard stays with the viewport when the view it had goes out of sight (once
        // the dialog that started it has handed the focus back).
        QTimer::singleShot(0, this, [this] {
            const QWidget* focus = QApplication::focusWidget();
            if (focus && focus->isVisible())
                return;
            QWidget* next = m_compareView->isVisible() ? m_compareView : nullptr;
            for (RasterView* view : views())
                if (!next && view->isVisible())
                    next = view;
            if (next && isVisible())
                next->setFocus();
        });
    });
}

void ViewportPanel::syncView(RasterView* from, double zoom, QPointF centre, bool fitted)
{
    for (RasterView* view : views())
        if (view != from)
            view->setView(zoom, centre, fitted);
}

void ViewportPanel::refresh()
{
    for (RasterView* view : views())
        if (view->isVisible())
            view->refresh();
        else
            view->setController(m_controller); // marks it stale for when it is shown
    showReadout(m_hovered);
}

void ViewportPanel::rotate(double yawDegrees, double pitchDegrees)
{
    if (!m_controller->hasTrace())
        return;
    Settings settings = m_controller->settings();
    settings.viewYawDegrees = std::remainder(settings.viewYawDegrees + yawDegrees, 360.0);
    settings.viewPitchDegrees = std::clamp(settings.viewPitchDegrees + pitchDegrees, -90.0, 90.0);
    m_controller->editSettings(settings, tr("view rotation"), true);
}

void ViewportPanel::setGuard(const AnswerGuard& guard)
{
    m_guard = guard;
    for (RasterView* view : views())
        view->setGuard(guard);
    showReadout(m_hovered);
}

void ViewportPanel::showReadout(QPoint pixel)
{
    m_hovered = pixel;
    if (!m_controller->hasTrace() || pixel.x() < 0) {
        m_ui->readout->setText(tr("Point at a pixel to read it; click it for its history."));
        return;
    }
    const Trace& trace = m_controller->trace();
    const FrameBuffer& buffers = m_controller->cursor().buffers();
    const size_t i = static_cast<size_t>(pixel.y()) * trace.width() + pixel.x();
    const int owner = buffers.owner[i];
    const glm::dvec3 c = trace.pixelColour(buffers, i);
    QString text = tr("pixel (%1, %2)").arg(pixel.x()).arg(pixel.y());
    if (m_guard.hidesPixel(pixel.x(), pixel.y())) {
        text += tr("   depth ?   colour ?   polygon ?   (the lesson asks: answer it first)");
    } else if (owner < 0) {
        text += tr("   empty: depth +inf, background (%1, %2, %3)")
                    .arg(QString::fromStdString(fixedText(c.r, 3)),
                         QString::fromStdString(fixedText(c.g, 3)),
                         QString::fromStdString(fixedText(c.b, 3)));
    } else {
        text += tr("   depth %1   colour (%2, %3, %4)   polygon %5")
                    .arg(QString::fromStdString(numberText(buffers.depth[i])),
                         QString::fromStdString(fixedText(c.r, 3)),
                         QString::fromStdString(fixedText(c.g, 3)),
                         QString::fromStdString(fixedText(c.b, 3)))
                    .arg(owner);
    }
    m_ui->readout->setText(text);
}

QImage ViewportPanel::snapshot()
{
    // What the viewport shows: the comparison, in compare mode.
    if (m_compareView && m_compareView->isVisibleTo(widget()))
        return m_compareView->grab().toImage();
    return m_ui->views->grab().toImage();
}

} // namespace pipestep
