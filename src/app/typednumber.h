// SPDX-License-Identifier: MIT
#pragma once

#include "numbertext.h"

#include <QString>

#include <optional>

namespace pipestep {

// A number typed into a cell that holds one: "0.5", or "0,5" as a comma-decimal keyboard types
// it (one number has no other use for a comma). Read by the locale-free module, whatever the
// user's locale.
inline std::optional<double> typedNumber(const QString& typed)
{
    QString text = typed.trimmed();
    if (text.count(',') == 1 && !text.contains('.'))
        text.replace(',', '.');
    double value = 0;
    if (readNumber(text.toStdString(), value) != NumberProblem::None)
        return std::nullopt;
    return value;
}

} // namespace pipestep
