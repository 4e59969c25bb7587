// SPDX-License-Identifier: MIT
#include "answerguard.h"

#include "polygontablemodel.h"
#include "quantity.h"

namespace pipestep {

namespace {

QStringList words(const char* text)
{
    return QString::fromLatin1(text).split(' ', Qt::SkipEmptyParts);
}

} // namespace

AnswerGuard::AnswerGuard(std::optional<Quantity> open, std::vector<Quantity> later, Shown shown)
    : m_open(std::move(open)), m_later(std::move(later)), m_shown(shown)
{
}

QStringList AnswerGuard::panelsShowing(QuantityKind kind)
{
    return words(quantityInfo(kind).panels);
}

std::vector<Quantity> AnswerGuard::all() const
{
    std::vector<Quantity> quantities = m_later;
    if (m_open)
        quantities.insert(quantities.begin(), *m_open);
    return quantities;
}

bool AnswerGuard::coversForTheOpenQuestion(const QString& panel) const
{
    return m_open && panelsShowing(m_open->kind).contains(panel);
}

QStringList AnswerGuard::coveredPanels() const
{
    QStringList covered = m_open ? panelsShowing(m_open->kind) : QStringList();
    for (const Quantity& q : m_later) {
        // A panel that shows every one of its kind at once is covered whole; one that shows a
        // polygon or a pixel at a time, while it shows that one.
        const QuantityInfo& info = quantityInfo(q.kind);
        const bool shown =
            info.laterScope == QuantityScope::All ||
            (info.laterScope == QuantityScope::ThePolygon && q.polygon == m_shown.polygon) ||
            (info.laterScope == QuantityScope::ThePixel && m_shown.pixel &&
             *m_shown.pixel == QPoint(q.x, q.y));
        if (shown)
            covered << words(info.laterPanels);
    }
    covered.removeDuplicates();
    return covered;
}

std::vector<std::pair<int, unsigned>> AnswerGuard::ledgerCells() const
{
    static const std::pair<unsigned, unsigned> parts[] = {
        {ShowsLedgerNormal, PolygonTableModel::NormalPart},
        {ShowsLedgerCosine, PolygonTableModel::CosinePart},
        {ShowsLedgerColour, PolygonTableModel::ColourPart},
        {ShowsLedgerDrawn, PolygonTableModel::DrawnPart},
        {ShowsLedgerKept, PolygonTableModel::KeptPart}};
    std::vector<std::pair<int, unsigned>> cells;
    for (const Quantity& q : m_later) {
        unsigned part = 0;
        for (const auto& [shows, cell] : parts)
            if (quantityInfo(q.kind).shows & shows)
                part |= cell;
        if (part)
            cells.emplace_back(q.polygon, part);
    }
    return cells;
}

bool AnswerGuard::hidesPixel(QPoint pixel) const
{
    for (const Quantity& q : all())
        if ((quantityInfo(q.kind).shows & ShowsPixel) && pixel == QPoint(q.x, q.y))
            return true;
    return false;
}

bool AnswerGuard::hidesLight(int light) const
{
    for (const Quantity& q : all())
        if ((quantityInfo(q.kind).shows & ShowsViewLight) && q.light - 1 == light)
            return true;
    return false;
}

bool AnswerGuard::hidesNormal(int polygon) const
{
    for (const Quantity& q : all())
        if ((quantityInfo(q.kind).shows & ShowsViewNormal) && q.polygon == polygon)
            return true;
    return false;
}

bool AnswerGuard::hidesMistakes() const
{
    for (const Quantity& q : all())
        if (quantityInfo(q.kind).shows & ShowsMistakes)
            return true;
    return false;
}

bool AnswerGuard::hidesStatuses() const
{
    for (const Quantity& q : all())
        if (quantityInfo(q.kind).shows & ShowsStatuses)
            return true;
    return false;
}

} // namespace pipestep
