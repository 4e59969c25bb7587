// SPDX-License-Identifier: MIT
#include "animationdialog.h"

#include "ui_animationdialog.h"

#include <QPushButton>

namespace pipestep {

AnimationDialog::AnimationDialog(std::shared_ptr<const Trace> trace, int64_t from,
                                 ViewportView view, Colormap colormap, QWidget* parent)
    : QDialog(parent), m_ui(std::make_unique<Ui::AnimationDialog>()), m_trace(std::move(trace)),
      m_from(from), m_colormap(colormap)
{
    m_ui->setupUi(this);
    const Trace& t = *m_trace;
    m_ui->fromLabel->setText(
        tr("step %1 of %2: %3")
            .arg(m_from + 1)
            .arg(t.stepCount)
            .arg(QString::fromStdString(stepTitle(Cursor::stepAt(t, m_from)))));
    // To any step after this one, the end of the run unless told.
    const int first = static_cast<int>(m_from) + 1;
    const int last = static_cast<int>(t.stepCount);
    m_ui->toSlider->setRange(first, last);
    m_ui->toSlider->setValue(last);
    m_ui->toStep->setRange(first, last);
    m_ui->toStep->setValue(last);
    m_ui->byCombo->setCurrentIndex(static_cast<int>(Granularity::Polygon));
    // The viewport's view, or the image for its difference (not an animation's).
    m_ui->viewCombo->setCurrentIndex(view == ViewportView::Difference ? 0 : static_cast<int>(view));
    m_ui->buttons->button(QDialogButtonBox::Save)->setText(tr("&Export..."));

    connect(m_ui->toSlider, &QSlider::valueChanged, m_ui->toStep, &QSpinBox::setValue);
    connect(m_ui->toStep, &QSpinBox::valueChanged, m_ui->toSlider, &QSlider::setValue);
    connect(m_ui->toStep, &QSpinBox::valueChanged, this, &AnimationDialog::update);
    connect(m_ui->byCombo, &QComboBox::currentIndexChanged, this, &AnimationDialog::update);
    connect(m_ui->viewCombo, &QComboBox::currentIndexChanged, this, &AnimationDialog::update);
    connect(m_ui->fpsSpin, &QSpinBox::valueChanged, this, &AnimationDialog::update);
    connect(m_ui->holdSpin, &QDoubleSpinBox::valueChanged, this, &AnimationDialog::update);
    connect(m_ui->turntableBox, &QGroupBox::toggled, this, &AnimationDialog::update);
    connect(m_ui->turnFrom, &QDoubleSpinBox::valueChanged, this, &AnimationDialog::update);
    connect(m_ui->turnTo, &QDoubleSpinBox::valueChanged, this, &AnimationDialog::update);
    connect(m_ui->turnFrames, &QSpinBox::valueChanged, this, &AnimationDialog::update);
    connect(m_ui->buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_ui->buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    update();
}

AnimationDialog::~AnimationDialog() = default;

AnimationOptions AnimationDialog::options() const
{
    AnimationOptions o;
    o.from = m_from;
    o.to = m_ui->toStep->value() - 1;
    o.by = static_cast<Granularity>(m_ui->byCombo->currentIndex());
    o.view = static_cast<ViewportView>(m_ui->viewCombo->currentIndex());
    o.colormap = m_colormap;
    o.fps = m_ui->fpsSpin->value();
    o.holdLast = m_ui->holdSpin->value();
    if (m_ui->turntableBox->isChecked())
        o.turntable =
            Turntable{m_ui->turnFrom->value(), m_ui->turnTo->value(), m_ui->turnFrames->value()};
    return o;
}

QString AnimationDialog::summary() const
{
    return m_ui->summary->text();
}

void AnimationDialog::update()
{
    const bool turntable = m_ui->turntableBox->isChecked();
    for (QWidget* w : std::initializer_list<QWidget*>{m_ui->toSlider, m_ui->toStep, m_ui->byCombo,
                                                      m_ui->toLabel})
        w->setEnabled(!turntable);
    const int64_t to = m_ui->toStep->value() - 1;
    m_ui->toLabel->setText(QString::fromStdString(stepTitle(Cursor::stepAt(*m_trace, to))));

    Animation animation(m_trace, options());
    QString why;
    m_frames = animation.check(why) ? animation.frameCount() : -1;
    if (m_frames < 0) {
        m_ui->summary->setText(tr("Cannot be made: %1.").arg(why));
    } else {
        const double seconds = animation.playSeconds();
        const QSize size = animation.frameSize();
        const QString frames = m_frames == 1 ? tr("1 frame") : tr("%1 frames").arg(m_frames);
        m_ui->summary->setText(tr("%1 of %2 x %3 pixels, %4 s a play.")
                                   .arg(frames)
                                   .arg(size.width())
                                   .arg(size.height())
                                   .arg(QString::number(seconds, 'f', 1)));
    }
    m_ui->buttons->button(QDialogButtonBox::Save)->setEnabled(m_frames > 0);
}

} // namespace pipestep
