#pragma once

#include <QWidget>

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

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    CompareRun* m_compare;
};

} // namespace pipestep
