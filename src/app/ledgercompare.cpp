// SPDX-License-Identifier: MIT
#include "ledgercompare.h"

#include "cursor.h"
#include "numbertext.h"

#include <QObject>

namespace pipestep {

namespace {

QString number(double value, bool exact)
{
    return QString::fromStdString(exact ? numberText(value) : fixedText(value, 4));
}

} // namespace

LedgerNumbers ledgerNumbers(const LedgerStep& run, int p, LedgerQuantity quantity)
{
    const Trace& t = *run.trace;
    LedgerNumbers n;
    if (p < 0 || p >= t.polygonCount() || !Cursor::culledAt(run.index))
        return n;
    const PolygonRecord& record = t.polygons[p];
    const bool shaded =
        record.status == PolygonStatus::Visible && Cursor::shadedAt(t, run.index, p);
    auto one = [&n](double v) {
        n.count = 1;
        n.values[0] = v;
    };
    auto three = [&n](glm::dvec3 v) {
        n.count = 3;
        for (int c = 0; c < 3; ++c)
            n.values[c] = v[c];
    };
    switch (quantity) {
    case LedgerQuantity::Status:
        one(static_cast<double>(record.status));
        break;
    case LedgerQuantity::Normal:
        if (record.status != PolygonStatus::Degenerate)
            three(record.unitNormal());
        break;
    case LedgerQuantity::Cosine:
        if (shaded && t.lightCount() > 0)
            one(t.cosine(p, 0));
        break;
    case LedgerQuantity::Highlight:
        if (shaded && t.lightCount() > 0 && t.shiny())
            one(t.highlightPower(p, 0));
        break;
    case LedgerQuantity::Colour:
        if (shaded)
            three(record.colour);
        break;
    case LedgerQuantity::Drawn:
        one(Cursor::pixelsDrawnAt(t, run.logPosition, p));
        break;
    case LedgerQuantity::Kept:
        if (run.owned && p < static_cast<int>(run.owned->size()))
            one((*run.owned)[p]);
        break;
    }
    return n;
}

QString ledgerText(const LedgerNumbers& n, LedgerQuantity quantity, bool exact)
{
    if (n.count == 0)
        return {};
    switch (quantity) {
    case LedgerQuantity::Status:
        return QString::fromStdString(statusName(static_cast<PolygonStatus>(n.values[0])));
    case LedgerQuantity::Cosine:
    case LedgerQuantity::Highlight:
        return number(n.values[0], exact);
    case LedgerQuantity::Normal:
    case LedgerQuantity::Colour:
        return QStringLiteral("(%1, %2, %3)")
            .arg(number(n.values[0], exact), number(n.values[1], exact),
                 number(n.values[2], exact));
    case LedgerQuantity::Drawn:
    case LedgerQuantity::Kept:
        return QString::number(static_cast<qulonglong>(n.values[0]));
    }
    return {};
}

QString ledgerHeading(LedgerQuantity quantity)
{
    switch (quantity) {
    case LedgerQuantity::Status:
        return QObject::tr("status in A");
    case LedgerQuantity::Normal:
        return QObject::tr("n^ in A");
    case LedgerQuantity::Cosine:
        return QObject::tr("cos in A");
    case LedgerQuantity::Highlight:
        return QObject::tr("spec in A");
    case LedgerQuantity::Colour:
        return QObject::tr("colour in A");
    case LedgerQuantity::Drawn:
        return QObject::tr("written in A");
    case LedgerQuantity::Kept:
        return QObject::tr("owned in A");
    }
    return {};
}

} // namespace pipestep
