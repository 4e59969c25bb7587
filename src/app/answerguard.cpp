#include "answerguard.h"

#include "polygontablemodel.h"

namespace pipestep {

namespace {

bool isPolygonShading(const std::string& name)
{
    return name == "cosine" || name == "colour" || name == "normal" || name == "normal-z" ||
           name == "unit-normal";
}

bool isPixel(const std::string& name)
{
    return name == "depth" || name == "owner";
}

} // namespace

AnswerGuard::AnswerGuard(std::optional<Quantity> open, std::vector<Quantity> later, Shown shown)
    : m_open(std::move(open)), m_later(std::move(later)), m_shown(shown)
{
}

QStringList AnswerGuard::panelsShowing(const std::string& q)
{
    if (isPolygonShading(q))
        return {"shading", "polygons"};
    if (q == "screen-vertex" || q == "combined-entry")
        return {"matrix"};
    if (q == "fit-scale")
        return {"matrix", "pipeline"};
    if (q == "view-light")
        return {"shading"};
    if (q == "count" || q == "pixels-drawn" || q == "pixels-kept")
        return {"pipeline", "polygons"};
    if (q == "edge-row" || q == "pixels-in-row")
        return {"edge-list"};
    if (isPixel(q))
        return {"pixel"};
    return {}; // model-vertex: the file's own numbers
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
    return m_open && panelsShowing(m_open->name).contains(panel);
}

QStringList AnswerGuard::coveredPanels() const
{
    QStringList covered = m_open ? panelsShowing(m_open->name) : QStringList();
    for (const Quantity& q : m_later) {
        // A panel that shows every one of its kind at once is covered whole; one that shows a
        // polygon or a pixel at a time, while it shows that one.
        if (isPolygonShading(q.name) && q.polygon == m_shown.polygon)
            covered << "shading";
        if (q.name == "view-light")
            covered << "shading";
        if (q.name == "screen-vertex" || q.name == "combined-entry" || q.name == "fit-scale")
            covered << "matrix";
        if (q.name == "fit-scale" || q.name == "count")
            covered << "pipeline";
        if (q.name == "count")
            covered << "polygons"; // its statuses can be counted
        if ((q.name == "edge-row" || q.name == "pixels-in-row") && q.polygon == m_shown.polygon)
            covered << "edge-list";
        if (isPixel(q.name) && m_shown.pixel && *m_shown.pixel == QPoint(q.x, q.y))
            covered << "pixel";
    }
    covered.removeDuplicates();
    return covered;
}

std::vector<std::pair<int, unsigned>> AnswerGuard::ledgerCells() const
{
    std::vector<std::pair<int, unsigned>> cells;
    for (const Quantity& q : m_later) {
        unsigned part = 0;
        if (q.name == "normal" || q.name == "normal-z" || q.name == "unit-normal")
            part = PolygonTableModel::NormalPart;
        else if (q.name == "cosine")
            part = PolygonTableModel::CosinePart;
        else if (q.name == "colour")
            part = PolygonTableModel::ColourPart;
        else if (q.name == "pixels-drawn")
            part = PolygonTableModel::DrawnPart;
        else if (q.name == "pixels-kept")
            part = PolygonTableModel::KeptPart;
        if (part)
            cells.emplace_back(q.polygon, part);
    }
    return cells;
}

bool AnswerGuard::hidesPixel(QPoint pixel) const
{
    for (const Quantity& q : all())
        if (isPixel(q.name) && pixel == QPoint(q.x, q.y))
            return true;
    return false;
}

bool AnswerGuard::hidesLight(int light) const
{
    for (const Quantity& q : all())
        if (q.name == "view-light" && q.light - 1 == light)
            return true;
    return false;
}

bool AnswerGuard::hidesNormal(int polygon) const
{
    for (const Quantity& q : all())
        if ((q.name == "normal" || q.name == "normal-z" || q.name == "unit-normal") &&
            q.polygon == polygon)
            return true;
    return false;
}

bool AnswerGuard::hidesStatuses() const
{
    for (const Quantity& q : all())
        if (q.name == "count")
            return true;
    return false;
}

} // namespace pipestep
