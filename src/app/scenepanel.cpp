// SPDX-License-Identifier: MIT
#include "scenepanel.h"

#include "panelexport.h"
#include "pipeline.h"
#include "runrules.h"
#include "stepcontroller.h"
#include "ui_scenepanel.h"
#include "wireframe.h"

#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>

namespace pipestep {

ScenePanel::ScenePanel(StepController* controller, QWidget* parent)
    : Panel(QStringLiteral("scene"), tr("Scene"), controller, parent), m_ui(new Ui::ScenePanel)
{
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    // A form taller than a projector's column leaves it: it scrolls up and down, and is as
    // wide as it needs (eventFilter keeps that as the fonts change).
    m_area = new QScrollArea(this);
    m_area->setWidgetResizable(true);
    m_area->setFrameShape(QFrame::NoFrame);
    m_area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_area->setWidget(contents);
    setWidget(m_area);
    contents->installEventFilter(this);
    m_ui->lightTable->setModel(&m_lights);
    // Every number whole (a narrow panel scrolls rather than cutting "-0.1302" to "-0.13...").
    m_ui->lightTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_ui->lightTable->horizontalHeader()->setStretchLastSection(true);

    connectControls();
    connect(&m_lights, &LightTableModel::lightsEdited, this, &ScenePanel::editLights);
    connect(m_ui->addLightButton, &QToolButton::clicked, this, [this] { m_lights.addLight(); });
    connect(m_ui->removeLightButton, &QToolButton::clicked, this, [this] {
        const QModelIndex current = m_ui->lightTable->currentIndex();
        m_lights.removeLight(current.isValid() ? current.row() : m_lights.rowCount() - 1);
    });
    connect(m_ui->sceneLightsButton, &QToolButton::clicked, this, [this] {
        if (!m_controller->hasTrace())
            return;
        change(tr("the scene's lights"), [](Settings& s) { s.lights.reset(); });
    });
    addMistakes(contents);
    connect(controller, &StepController::traceChanged, this, &ScenePanel::traceChanged);
    traceChanged();
}

void ScenePanel::connectControls()
{
    // Core's limits, the ones lessons and options have: a lesson's view at 120 degrees shows as
    // 120 here, and another edit does not quietly clamp it.
    for (QDoubleSpinBox* spin : {m_ui->pitchSpin, m_ui->yawSpin})
        spin->setRange(-maxDegrees, maxDegrees);
    for (QSpinBox* spin : {m_ui->widthSpin, m_ui->heightSpin})
        spin->setRange(1, maxWindowSide);
    m_ui->specularExponent->setRange(1, maxSpecularExponent);
    // Each control changes its own setting only, so a value a control shows rounded (a
    // lesson's 12.25 degrees at one decimal) stays as it is while another is edited.
    connect(m_ui->pitchSpin, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        change(
            tr("view rotate-x"), [v](Settings& s) { s.viewPitchDegrees = v; }, true);
    });
    connect(m_ui->yawSpin, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        change(
            tr("view rotate-y"), [v](Settings& s) { s.viewYawDegrees = v; }, true);
    });
    connect(m_ui->widthSpin, &QSpinBox::valueChanged, this,
            [this](int v) { change(tr("window width"), [v](Settings& s) { s.width = v; }); });
    connect(m_ui->heightSpin, &QSpinBox::valueChanged, this,
            [this](int v) { change(tr("window height"), [v](Settings& s) { s.height = v; }); });
    const std::pair<QDoubleSpinBox*, int> ambient[] = {
        {m_ui->ambientRed, 0}, {m_ui->ambientGreen, 1}, {m_ui->ambientBlue, 2}};
    for (const auto& [spin, channel] : ambient)
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, channel = channel](double v) {
            change(tr("ambient"), [v, channel](Settings& s) { s.ambient[channel] = v; });
        });
    connect(m_ui->specularStrength, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        change(tr("highlight strength"), [v](Settings& s) { s.specular.strength = v; });
    });
    connect(m_ui->specularExponent, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        change(tr("highlight exponent"), [v](Settings& s) { s.specular.exponent = v; });
    });
    connect(m_ui->fitCheck, &QCheckBox::toggled, this,
            [this](bool on) { change(tr("fit"), [on](Settings& s) { s.fit = on; }); });
    connect(m_ui->conventionChoice, &QComboBox::currentIndexChanged, this, [this](int index) {
        const auto convention = static_cast<Convention>(index);
        m_ui->conventionLine->setText(QString::fromStdString(conventionMeaning(convention)));
        change(tr("the %1 convention").arg(QString::fromStdString(conventionName(convention))),
               [convention](Settings& s) { setConvention(s, convention); });
    });
    {
        QFont quiet = m_ui->conventionLine->font(); // as the mistakes' lines, in their own voice
        quiet.setItalic(true);
        m_ui->conventionLine->setFont(quiet);
        m_ui->conventionLine->setText(
            QString::fromStdString(conventionMeaning(Convention::PixelCentres)));
    }
    connect(m_ui->shadingChoice, &QComboBox::currentIndexChanged, this, [this](int index) {
        change(tr("shading"), [index](Settings& s) { s.shading = static_cast<Shading>(index); });
    });
}

void ScenePanel::addMistakes(QWidget* contents)
{
    // What if...: each mistake on purpose, with the line a student would have written.
    for (const MistakeInfo& info : mistakeTable()) {
        auto* box = new QCheckBox(QString::fromLatin1(info.name), contents);
        box->setObjectName(QStringLiteral("mistake-%1").arg(info.name));
        box->setToolTip(QString::fromLatin1(info.wrote));
        // Plain text: a line of code, its "<" and ">" as written (no tags, so an escaped one
        // would show "&gt;").
        auto* line = new QLabel(QString::fromLatin1(info.wrote), contents);
        line->setTextFormat(Qt::PlainText);
        line->setWordWrap(true);
        line->setIndent(20);
        QFont quiet = line->font(); // the words under the box, in their own voice
        quiet.setItalic(true);
        line->setFont(quiet);
        m_ui->mistakesLayout->addWidget(box);
        m_ui->mistakesLayout->addWidget(line);
        const Mistake mistake = info.mistake;
        connect(box, &QCheckBox::toggled, this, [this, mistake](bool on) {
            change(on ? tr("the mistake %1").arg(QString::fromStdString(mistakeName(mistake)))
                      : tr("no mistake %1").arg(QString::fromStdString(mistakeName(mistake))),
                   [mistake, on](Settings& s) {
                       // One on takes the place of one deciding the same rule (no-cull of
                       // cull-sign): their boxes follow the settings.
                       s.mistakes = on ? withMistakes(s.mistakes, mistakeBit(mistake))
                                       : s.mistakes & ~mistakeBit(mistake);
                   });
        });
        m_mistakes.emplace_back(mistake, box);
    }
}

bool ScenePanel::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_area->widget() && event->type() == QEvent::LayoutRequest)
        m_area->setMinimumWidth(m_area->widget()->minimumSizeHint().width() +
                                m_area->verticalScrollBar()->sizeHint().width());
    return QDockWidget::eventFilter(watched, event);
}

ScenePanel::~ScenePanel()
{
    delete m_ui;
}

void ScenePanel::traceChanged()
{
    setEnabled(m_controller->hasTrace());
    if (!m_controller->hasTrace())
        return;
    const Settings& s = m_controller->settings();
    m_showing = true;
    m_ui->pitchSpin->setValue(s.viewPitchDegrees);
    m_ui->yawSpin->setValue(s.viewYawDegrees);
    m_ui->widthSpin->setValue(s.width);
    m_ui->heightSpin->setValue(s.height);
    m_ui->fitCheck->setChecked(s.fit);
    m_ui->shadingChoice->setCurrentIndex(static_cast<int>(s.shading));
    m_ui->conventionChoice->setCurrentIndex(static_cast<int>(s.convention));
    m_ui->conventionLine->setText(QString::fromStdString(conventionMeaning(s.convention)));
    m_ui->ambientRed->setValue(s.ambient.r);
    m_ui->ambientGreen->setValue(s.ambient.g);
    m_ui->ambientBlue->setValue(s.ambient.b);
    m_ui->specularStrength->setValue(s.specular.strength);
    m_ui->specularExponent->setValue(s.specular.exponent);
    m_lights.setLights(effectiveLights(m_controller->scene(), s));
    m_ui->sceneLightsButton->setEnabled(s.lights.has_value());
    for (const auto& [mistake, box] : m_mistakes)
        box->setChecked(has(s.mistakes, mistake));
    m_showing = false;
}

void ScenePanel::change(const QString& what, const std::function<void(Settings&)>& apply,
                        bool viewChange)
{
    if (m_showing || !m_controller->hasTrace())
        return;
    Settings s = m_controller->settings();
    apply(s);
    m_controller->editSettings(s, what, viewChange);
}

void ScenePanel::editLights()
{
    // Lights edited back to the scene's own are still the scene's: the settings keep none.
    const std::vector<Light>& edited = m_lights.lights();
    const bool scenes = edited == m_controller->scene().lights;
    change(tr("lights"), [&](Settings& s) {
        if (!scenes || s.lights)
            s.lights = edited;
    });
}

std::optional<QImage> ScenePanel::snapshotPicture(const QString&) const
{
    // The scene as the viewport's wireframe draws it, at the step.
    const StepController& c = *m_controller;
    return wireframeImage(c.trace(), c.step(), c.selectedPolygon());
}

} // namespace pipestep
