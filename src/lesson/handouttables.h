// SPDX-License-Identifier: MIT
#pragma once

#include "cursor.h"
#include "explanation.h"
#include "lesson.h"

#include <QHash>
#include <QString>
#include <QStringList>

#include <vector>

namespace pipestep {

// A step's tables on paper: their HTML, and every number their cells, headings and lines
// print, which decide whether the page would give an answer away.
struct PageTables {
    QString html;
    std::vector<double> numbers;

    void add(const Explanation& explanation);
    void addLine(const QString& text); // a paragraph of its own
};

// The numbers of the stage the step is at, as core explains them: the same working the
// panels show. A large scene's cull table has the rows of the polygons the lesson names; an
// edge list the rows around `row` (or the step's scanline).
PageTables stageTables(const Trace& t, const Cursor& cursor, const Step& step,
                       const std::vector<int>& named, int row = -1);

// The polygons a lesson names: those it selects, steps at and asks or gives about.
std::vector<int> namedPolygons(const Lesson& lesson);

// Whether an answer's working needs its stage's table beside it: a count its cull table, a row
// its edge list. The others' working has every number it uses (the matrices, the normal, the
// pixel's history), so the table would print them twice.
bool workedNeedsTables(QuantityKind kind);

// A question's answer, to keep off the pages before it (and off a worksheet's every page).
struct Asked {
    int question = 0;
    size_t step = 0;
    std::vector<double> values;
};

// The questions whose answers the tables print: a number of three significant digits or more
// that is one of the answer's values (4.9375, 0.809, 285; not 6, 0.5 or 150, which any page
// has).
QStringList answersIn(const PageTables& tables, const std::vector<Asked>& asked);

// Tables printed once: a later page that would repeat them says where they are.
class PrintedOnce {
public:
    QString operator()(const QString& tables, const QString& where);

private:
    QHash<QString, QString> m_where;
};

} // namespace pipestep
