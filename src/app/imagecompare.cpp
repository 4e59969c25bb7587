// SPDX-License-Identifier: MIT
#include "imagecompare.h"

#include "pngfile.h"
#include "stepcontroller.h"

#include <QFileInfo>

namespace pipestep {

ImageCompare::ImageCompare(StepController* controller, QObject* parent)
    : QObject(parent), m_controller(controller)
{
    connect(controller, &StepController::traceChanged, this, [this] {
        if (active())
            compare();
    });
}

bool ImageCompare::open(const QString& path, QString& error)
{
    if (!m_controller->hasTrace()) {
        error = tr("Open a scene first: your image is compared with its run.");
        return false;
    }
    QImage image;
    if (!readPngFile(path, image, error)) {
        error = QFileInfo(path).fileName() + error.mid(path.size()) + '.';
        return false;
    }
    const Trace& t = m_controller->trace();
    if (image.width() != t.width() || image.height() != t.height()) {
        error = tr("%1 is %2 x %3 pixels and the window %4 x %5: set the window to your "
                   "renderer's size in the Scene panel, then compare.")
                    .arg(QFileInfo(path).fileName())
                    .arg(image.width())
                    .arg(image.height())
                    .arg(t.width())
                    .arg(t.height());
        return false;
    }
    m_path = path;
    m_theirs = image.convertToFormat(QImage::Format_RGB32);
    // The diagnosis starts from the lecture's run: these settings without any mistake.
    Settings lecture = t.settings;
    lecture.mistakes = 0;
    QString why;
    if (!diagnoseImage(m_controller->tracePointer()->scene, lecture, m_theirs, true, m_diagnosis,
                       why))
        m_diagnosis = ImageDiagnosis();
    compare();
    return true;
}

QString ImageCompare::fitNote() const
{
    if (m_diagnosis.comparison.verdicts.empty())
        return {}; // the lecture's run was refused: nothing was diagnosed
    QStringList lines;
    for (const DiagnosisSentence& s : diagnosisSentences(m_diagnosis))
        if (QByteArray(s.key) != "best" && QByteArray(s.key) != "advice")
            lines << s.text;
    return lines.join(' ');
}

void ImageCompare::close()
{
    m_path.clear();
    m_theirs = QImage();
    m_comparison = ImageComparison();
    m_difference = QImage();
    m_diagnosis = ImageDiagnosis();
    emit changed();
}

// Their image against the run shown, whatever it is made with: the viewport's difference.
void ImageCompare::compare()
{
    const Trace& t = m_controller->trace();
    if (t.width() != m_theirs.width() || t.height() != m_theirs.height()) {
        m_comparison = ImageComparison();
        m_difference = QImage();
        emit changed();
        return;
    }
    const ReferenceImage reference = referenceOf(t);
    m_comparison = compareImages(reference, m_theirs);
    m_difference = differencePicture(reference, m_comparison);
    emit changed();
}

QString ImageCompare::pixelText(int x, int y) const
{
    if (!comparable() || x < 0 || y < 0 || x >= m_comparison.width || y >= m_comparison.height)
        return {};
    const QRgb c = m_theirs.pixel(x, y);
    const ImageVerdict v = m_comparison.verdicts[static_cast<size_t>(y) * m_comparison.width + x];
    return tr("Your image here: (%1, %2, %3), %4 against the lecture's final image.")
        .arg(qRed(c))
        .arg(qGreen(c))
        .arg(qBlue(c))
        .arg(QString::fromLatin1(imageVerdictName(v)));
}

} // namespace pipestep
