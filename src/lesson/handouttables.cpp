// SPDX-License-Identifier: MIT
#include "handouttables.h"

#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <set>

namespace pipestep {

namespace {

// The numbers written in a piece of a table's text, as a reader sees them: "-0.5" in
// "n.z = -0.5", the 1 of O_{1}, not the 1 of v1 nor the parts of 1.2.3.
void collectNumbers(const std::string& text, std::vector<double>& numbers)
{
    static const QRegularExpression number(QStringLiteral(R"((?<![\w.])-?\d+(?:\.\d+)?)"));
    const QString words = QString::fromStdString(text);
    for (auto it = number.globalMatch(words); it.hasNext();)
        numbers.push_back(it.next().captured(0).toDouble());
}

// An edge list's rows on a page: all of a short one, else those around the step's scanline.
void addEdgeRows(PageTables& tables, const Trace& t, const std::vector<EdgeRow>& rows, int scanline)
{
    constexpr size_t most = 12;
    if (rows.size() <= most) {
        tables.add(edgeListExplanation(t, rows, scanline));
        return;
    }
    size_t first = 0;
    for (size_t r = 0; r < rows.size(); ++r)
        if (rows[r].y == scanline)
            first = r >= most / 2 ? r - most / 2 : 0;
    first = std::min(first, rows.size() - most);
    const std::vector<EdgeRow> shown(rows.begin() + static_cast<std::ptrdiff_t>(first),
                                     rows.begin() + static_cast<std::ptrdiff_t>(first + most));
    tables.add(edgeListExplanation(t, shown, scanline));
    tables.addLine(QStringLiteral("Rows y = %1 to %2 of its %3 (y = %4 to %5).")
                       .arg(shown.front().y)
                       .arg(shown.back().y)
                       .arg(rows.size())
                       .arg(rows.front().y)
                       .arg(rows.back().y));
}

// Whether a number says enough to give an answer away: three significant digits or more.
bool telling(double value)
{
    QString digits = QString::number(std::abs(value), 'g', 6).remove('.');
    while (digits.startsWith('0'))
        digits.remove(0, 1);
    while (digits.endsWith('0'))
        digits.chop(1);
    return !digits.contains('e') && digits.size() >= 3;
}

} // namespace

void PageTables::add(const Explanation& explanation)
{
    html += QString::fromStdString(explanationHtml(explanation));
    for (const ExplanationBlock& block : explanation.blocks) {
        collectNumbers(block.paragraph, numbers);
        for (const std::string& heading : block.headings)
            collectNumbers(heading, numbers);
        for (const auto& cells : block.rows)
            for (const ExplanationCell& cell : cells) {
                collectNumbers(cell.text, numbers);
                collectNumbers(cell.note, numbers);
            }
    }
}

void PageTables::addLine(const QString& text)
{
    html += "<p>" + text + "</p>";
    collectNumbers(text.toStdString(), numbers);
}

PageTables stageTables(const Trace& t, const Cursor& cursor, const Step& step,
                       const std::vector<int>& named, int row)
{
    PageTables tables;
    switch (step.stage) {
    case Stage::Input:
        tables.add(inputExplanation(t));
        break;
    case Stage::Transform:
        tables.add(transformExplanation(t));
        break;
    case Stage::Fit:
        tables.add(fitExplanation(t));
        break;
    case Stage::Cull: {
        constexpr int most = 24;
        if (t.polygonCount() <= most) {
            tables.add(cullExplanation(t, most));
            break;
        }
        tables.add(cullExplanation(t, named));
        tables.addLine(QStringLiteral("The polygons this lesson names; all %1 are in the step's "
                                      "polygons.csv.")
                           .arg(t.polygonCount()));
        break;
    }
    case Stage::Shade:
        tables.add(normalExplanation(t, step.polygon));
        tables.add(shadingExplanation(t, step.polygon));
        break;
    case Stage::EdgeList:
    case Stage::ZBuffer:
        addEdgeRows(tables, t, cursor.edgeList(step.polygon), row >= 0 ? row : step.scanline);
        break;
    case Stage::Image:
        tables.addLine(QString::fromStdString(t.imageSummary(t.finalBuffers)) + ".");
        break;
    }
    return tables;
}

std::vector<int> namedPolygons(const Lesson& lesson)
{
    std::set<int> named;
    for (const LessonStep& step : lesson.steps) {
        if (step.polygon)
            named.insert(*step.polygon);
        if (step.at.polygon >= 0)
            named.insert(step.at.polygon);
        if (step.prompt && step.prompt->quantity.polygon >= 0)
            named.insert(step.prompt->quantity.polygon);
        for (const Quantity& q : step.given)
            if (q.polygon >= 0)
                named.insert(q.polygon);
    }
    return {named.begin(), named.end()};
}

bool workedNeedsTables(QuantityKind kind)
{
    return kind == QuantityKind::Count || kind == QuantityKind::EdgeRow ||
           kind == QuantityKind::PixelsInRow;
}

QStringList answersIn(const PageTables& tables, const std::vector<Asked>& asked)
{
    QStringList questions;
    for (const Asked& a : asked)
        for (const double v : a.values)
            if (telling(v) &&
                std::any_of(tables.numbers.begin(), tables.numbers.end(), [v](double p) {
                    return std::abs(p - v) <= std::max(5e-4, std::abs(v) * 1e-4);
                })) {
                questions << QString::number(a.question);
                break;
            }
    return questions;
}

QString PrintedOnce::operator()(const QString& tables, const QString& where)
{
    if (tables.isEmpty())
        return tables;
    const auto at = m_where.constFind(tables);
    if (at != m_where.constEnd())
        return QStringLiteral("<p class='slide'>The numbers are as on %1.</p>").arg(*at);
    m_where.insert(tables, where);
    return tables;
}

} // namespace pipestep
