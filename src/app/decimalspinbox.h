// SPDX-License-Identifier: MIT
#pragma once

#include <QDoubleSpinBox>

namespace pipestep {

// A spin box of a decimal number that writes '.' as the lecture does, and takes a ',' typed
// for the decimal point as one (a comma-decimal keyboard's), turning it into '.'.
class DecimalSpinBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    using QDoubleSpinBox::QDoubleSpinBox;

    QValidator::State validate(QString& text, int& position) const override
    {
        text.replace(',', '.');
        return QDoubleSpinBox::validate(text, position);
    }
    double valueFromText(const QString& text) const override
    {
        return QDoubleSpinBox::valueFromText(QString(text).replace(',', '.'));
    }
};

} // namespace pipestep
