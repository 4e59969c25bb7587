// SPDX-License-Identifier: MIT
#pragma once

#include <QImage>
#include <QWidget>

class QPainter;

namespace pipestep {

class CompareRun;

// Compare mode in the viewport: A, B and their difference side by side, each a whole number of
// screen pixels a pixel where there is room, with a legend of the kinds of difference and
// their counts.
class CompareView : public QWidget {
    Q_OBJECT
public:
    CompareView(CompareRun* compare, QWidget* parent = nullptr);
    QString legendText() const; // the legend's lines, as shown
    // A lesson's question asks which mistake B is made with: the captions say only whose runs.
    void setMistakesWithheld(bool withheld);
    // The same, drawn at `size` for a slide (a snapshot's compare.png).
    QImage picture(QSize size) const;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    void paintComparison(QPainter& painter, QSize size) const;
    QString captionA() const;
    QString captionB() const;
    CompareRun* m_compare;
    bool m_mistakesWithheld = false;
};

} // namespace pipestep
