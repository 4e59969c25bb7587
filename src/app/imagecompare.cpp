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
    compare();
    // The diagnosis starts from the lecture's run: these settings without any mistake.
    m_diagnosis.clear();
    const std::shared_ptr<const Trace> run = m_controller->tracePointer();
    Settings lecture = t.settings;
    lecture.mistakes = 0;
    if (m_otherConvention) // as their renderer samples
        lecture.convention = *m_otherConvention;
    Frame frame;
    if (render(*run->scene, lecture, frame)) {
        const ImageComparison fromLecture = compareImages(
            referenceOf(frame, lecture, static_cast<int>(run->scene->polygons.size())), m_theirs);
        if (fromLecture.differing() > 0 && !drawsNothing(m_theirs))
            m_diagnosis = diagnose(*run->scene, lecture, fromLecture, m_theirs);
    }
    emit changed();
    return true;
}

void ImageCompare::close()
{
    m_path.clear();
    m_theirs = QImage();
    m_comparison = ImageComparison();
    m_difference = QImage();
    m_diagnosis.clear();
    m_fitNote.clear();
    emit changed();
}

void ImageCompare::compare()
{
    const Trace& t = m_controller->trace();
    m_fitNote.clear();
    if (t.width() != m_theirs.width() || t.height() != m_theirs.height()) {
        m_comparison = ImageComparison();
        m_difference = QImage();
        emit changed();
        return;
    }
    const ReferenceImage reference = referenceOf(t);
    m_comparison = compareImages(reference, m_theirs);
    m_difference = differencePicture(reference, m_comparison);
    // The other convention: a renderer of the course's (or the lecture's) differs along
    // every edge and a level off in colour without a mistake; say so when it fits better.
    m_otherConvention.reset();
    if (drawsNothing(m_theirs)) {
        const QRgb c = m_theirs.pixel(0, 0);
        m_fitNote = tr("Nothing is drawn: every pixel of your image is (%1, %2, %3). No "
                       "convention, fit or mistake is assumed.")
                        .arg(qRed(c))
                        .arg(qGreen(c))
                        .arg(qBlue(c));
    }
    if (const auto other = otherConvention(*t.scene, t.settings, m_theirs, m_comparison)) {
        m_otherConvention = other->settings.convention;
        m_fitNote = tr("Your image follows the %1 convention: made so, this run differs in %2 "
                       "pixels, not %3. The Scene panel's Convention sets it.")
                        .arg(QString::fromStdString(conventionName(*m_otherConvention)))
                        .arg(other->comparison.differing())
                        .arg(m_comparison.differing());
    }
    if (const auto fit = estimateFit(reference, m_theirs, m_comparison); fit && !m_otherConvention)
        m_fitNote = tr("Your drawing covers (%1, %2) to (%3, %4), the lecture's (%5, %6) to "
                       "(%7, %8): about %9 times its size, moved by (%10, %11). Another fit rule? "
                       "pipestep-cli diff compares under your fit.")
                        .arg(fit->theirs.left())
                        .arg(fit->theirs.top())
                        .arg(fit->theirs.right())
                        .arg(fit->theirs.bottom())
                        .arg(fit->reference.left())
                        .arg(fit->reference.top())
                        .arg(fit->reference.right())
                        .arg(fit->reference.bottom())
                        .arg(QString::number(fit->scale, 'f', 2))
                        .arg(QString::number(fit->dx, 'f', 0))
                        .arg(QString::number(fit->dy, 'f', 0));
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
