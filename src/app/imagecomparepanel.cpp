// SPDX-License-Identifier: MIT
#include "imagecomparepanel.h"

#include "imagecompare.h"
#include "stepcontroller.h"
#include "ui_imagecomparepanel.h"

#include <QFileInfo>
#include <QTextDocument>

namespace pipestep {

ImageComparePanel::ImageComparePanel(StepController* controller, ImageCompare* compare,
                                     QWidget* parent)
    : Panel(QStringLiteral("image-compare"), tr("Your image"), controller, parent),
      m_ui(new Ui::ImageComparePanel), m_compare(compare)
{
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    m_ui->diagnosisList->setAccessibleName(tr("Mistakes that would draw your image"));
    connect(m_ui->diagnosisList, &QListWidget::itemActivated, this,
            [this](QListWidgetItem* item) { turnOn(m_ui->diagnosisList->row(item)); });
    connect(m_ui->diagnosisList, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* item) { turnOn(m_ui->diagnosisList->row(item)); });
    connect(m_ui->conventionButton, &QPushButton::clicked, this, [this] {
        const auto assumed = m_compare->diagnosis().conventionAssumed;
        if (!assumed || !m_controller->hasTrace())
            return;
        Settings s = m_controller->settings();
        setConvention(s, *assumed);
        m_controller->editSettings(
            s, tr("the %1 convention").arg(QString::fromStdString(conventionName(*assumed))));
    });
    connect(m_ui->openButton, &QPushButton::clicked, this, &ImageComparePanel::openWanted);
    connect(m_ui->closeButton, &QPushButton::clicked, compare, &ImageCompare::close);
    connect(compare, &ImageCompare::changed, this, &ImageComparePanel::refresh);
    refresh();
}

ImageComparePanel::~ImageComparePanel()
{
    delete m_ui;
}

QString ImageComparePanel::legendText() const
{
    QTextDocument document;
    document.setHtml(m_ui->legend->text());
    return document.toPlainText();
}

QStringList ImageComparePanel::candidates() const
{
    QStringList lines;
    for (int i = 0; i < m_ui->diagnosisList->count(); ++i)
        lines << m_ui->diagnosisList->item(i)->text();
    return lines;
}

void ImageComparePanel::refresh()
{
    const bool on = m_compare->active();
    m_ui->closeButton->setEnabled(on);
    m_ui->legend->setVisible(on);
    m_ui->fitNote->setVisible(on && !m_compare->fitNote().isEmpty());
    m_ui->conventionButton->setVisible(false);
    m_ui->diagnosisLabel->setVisible(on);
    m_ui->diagnosisList->setVisible(on);
    m_ui->diagnosisList->clear();
    if (!on) {
        m_ui->heading->setText(tr("File > Compare with an image... opens the PNG your own "
                                  "renderer saved, to compare it with this run pixel by pixel."));
        return;
    }
    const QString name = QFileInfo(m_compare->path()).fileName();
    if (!m_compare->comparable()) {
        m_ui->heading->setText(tr("%1 is %2 x %3 pixels and the window now another size: set it "
                                  "back to compare.")
                                   .arg(name)
                                   .arg(m_compare->theirs().width())
                                   .arg(m_compare->theirs().height()));
        m_ui->legend->hide();
        return;
    }
    const ImageComparison& c = m_compare->comparison();
    const QString made = m_controller->trace().settings.mistakes
                             ? tr("the run made with %1")
                                   .arg(QString::fromStdString(
                                       mistakesText(m_controller->trace().settings.mistakes)))
                             : tr("the lecture's run");
    // (The end of the run, whatever the step: their image is a whole run's.)
    m_ui->heading->setText(
        c.differing() == 0
            ? tr("%1 is the image at the end of %2, pixel for pixel (within one 8-bit level).")
                  .arg(name, made)
            : tr("%1 against the image at the end of %2: %3 of %4 pixels differ. The viewport's "
                 "\"Your image: the difference\" shows where.")
                  .arg(name, made)
                  .arg(c.differing())
                  .arg(c.total()));
    QString legend;
    for (int k = 1; k < kImageVerdicts; ++k) {
        const auto v = static_cast<ImageVerdict>(k);
        const QColor swatch = v == ImageVerdict::Rounding || v == ImageVerdict::Tie
                                  ? QColor(80, 80, 80)
                                  : QColor(imageVerdictColour(v));
        legend += tr("<span style=\"background-color:%1\">&nbsp;&nbsp;&nbsp;&nbsp;</span> "
                     "%2: %3<br>")
                      .arg(swatch.name(), QString::fromLatin1(imageVerdictName(v)).toHtmlEscaped())
                      .arg(c.counts[k]);
    }
    m_ui->legend->setText(legend);
    m_ui->fitNote->setText(m_compare->fitNote());
    // The convention their image follows, offered when the run shown is made under the other.
    const auto assumed = m_compare->diagnosis().conventionAssumed;
    const bool offer = assumed && *assumed != m_controller->trace().settings.convention;
    m_ui->conventionButton->setVisible(offer);
    if (offer)
        m_ui->conventionButton->setText(tr("Run under %1, as your image")
                                            .arg(QString::fromStdString(conventionName(*assumed))));
    const std::vector<Candidate>& ranked = m_compare->diagnosis().ranked;
    if (ranked.empty()) {
        m_ui->diagnosisLabel->setText(
            c.differing() == 0 ? tr("Nothing to diagnose.")
                               : tr("No mistake on purpose draws any of the differing pixels "
                                    "as your image does."));
        m_ui->diagnosisList->hide();
        return;
    }
    m_ui->diagnosisLabel->setText(
        namesABest(ranked)
            ? tr("Which mistake would draw it? The lecture's pipeline made with each mistake on "
                 "purpose, and each pair, best first. Click one to turn it on:")
            : tr("No known mistake draws this: none draws half of the differing pixels as "
                 "yours. The nearest, for what they are worth (click one to turn it on):"));
    for (size_t k = 0; k < ranked.size() && k < 8; ++k) {
        const Candidate& candidate = ranked[k];
        auto* item = new QListWidgetItem(
            tr("%1: draws %2% of the differing pixels as yours, and %3 others unlike yours. %4")
                .arg(QString::fromStdString(mistakesText(candidate.mistakes)))
                .arg(QString::number(candidate.explains() * 100.0, 'f', 1))
                .arg(candidate.broken)
                .arg(QString::fromStdString(mistakesAdvice(candidate.mistakes))));
        item->setData(Qt::UserRole, static_cast<qulonglong>(candidate.mistakes));
        m_ui->diagnosisList->addItem(item);
    }
}

void ImageComparePanel::turnOn(int row)
{
    const std::vector<Candidate>& ranked = m_compare->diagnosis().ranked;
    if (row < 0 || row >= static_cast<int>(ranked.size()) || !m_controller->hasTrace())
        return;
    Settings s = m_controller->settings();
    const Mistakes mistakes = ranked[static_cast<size_t>(row)].mistakes;
    if (s.mistakes == mistakes)
        return;
    s.mistakes = mistakes;
    m_controller->editSettings(
        s, tr("the mistake %1").arg(QString::fromStdString(mistakesText(mistakes))));
}

} // namespace pipestep
