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

QString ledgerValue(const LedgerStep& run, int p, LedgerQuantity quantity, bool exact)
{
    const Trace& t = *run.trace;
    if (p < 0 || p >= t.polygonCount() || !Cursor::culledAt(run.index))
        return {};
    const PolygonRecord& record = t.polygons[p];
    const bool shaded =
        record.status == PolygonStatus::Visible && Cursor::shadedAt(t, run.index, p);
    switch (quantity) {
    case LedgerQuantity::Status:
        return QString::fromStdString(statusName(record.status));
    case LedgerQuantity::Cosine:
        return shaded && t.lightCount() > 0 ? number(t.cosine(p, 0), exact) : QString();
    case LedgerQuantity::Colour:
        return shaded ? QStringLiteral("(%1, %2, %3)")
                            .arg(number(record.colour.r, exact), number(record.colour.g, exact),
                                 number(record.colour.b, exact))
                      : QString();
    case LedgerQuantity::Drawn:
        return QString::number(Cursor::pixelsDrawnAt(t, run.logPosition, p));
    case LedgerQuantity::Kept:
        return run.owned && p < static_cast<int>(run.owned->size())
                   ? QString::number((*run.owned)[p])
                   : QString();
    }
    return {};
}

QString ledgerHeading(LedgerQuantity quantity)
{
    switch (quantity) {
    case LedgerQuantity::Status:
        return QObject::tr("status in A");
    case LedgerQuantity::Cosine:
        return QObject::tr("cos in A");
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
