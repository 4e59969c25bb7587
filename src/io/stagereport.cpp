// SPDX-License-Identifier: MIT
#include "stagereport.h"

#include "convention.h"
#include "edgelist.h"
#include "polygoncorners.h"

#include <QFileInfo>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace pipestep {

namespace {

QString n4(double v)
{
    return QString::number(v, 'f', 4);
}
QString vec(glm::dvec3 v)
{
    return QStringLiteral("(%1, %2, %3)").arg(n4(v.x), n4(v.y), n4(v.z));
}
QString bytes(const int c[3])
{
    return QStringLiteral("(%1, %2, %3)").arg(c[0]).arg(c[1]).arg(c[2]);
}

bool whole(const Trace& t)
{
    return t.settings.convention == Convention::Comp261;
}

// A stage being compared: counts, and the first value that differs. Only the first is
// described, so that a z-buffer differing in every pixel builds one formula, not a million.
struct Stage {
    StageFinding f;
    // Counts one more difference: true when it is the first, to be described.
    bool differs() { return f.differing++ == 0; }
    void describe(const QString& where, int polygon, const QString& value, const QString& theirs,
                  const QString& ours, const QString& words, const QString& formula)
    {
        f.where = where;
        f.polygon = polygon;
        f.value = value;
        f.theirs = theirs;
        f.ours = ours;
        f.words = words;
        f.formula = formula;
    }
};
Stage stage(const char* name, const char* units)
{
    Stage s;
    s.f.stage = QString::fromLatin1(name);
    s.f.units = QString::fromLatin1(units);
    return s;
}

QString lineOf(const StudentTable& t, const StudentTable::Row& row)
{
    return QStringLiteral("%1:%2").arg(QFileInfo(t.file).fileName()).arg(row.line);
}

// Their first row for each of the lecture's polygons, null where they wrote none.
using PolygonRows = std::vector<const StudentTable::Row*>;
PolygonRows rowsByPolygon(const StudentTable& t, int count)
{
    PolygonRows rows(static_cast<size_t>(count), nullptr);
    for (const StudentTable::Row& row : t.rows) {
        const std::optional<double> p = t.number(row, QStringLiteral("polygon"));
        if (p && *p >= 0 && *p < count && *p == std::floor(*p) && !rows[static_cast<size_t>(*p)])
            rows[static_cast<size_t>(*p)] = &row;
    }
    return rows;
}

PolygonCorners screenCorners(const Trace& t, int p)
{
    return cornersOf(*t.scene, t.screenVertices, t.scene->polygons[p]);
}

// n = a x b written out for polygon p, in screen space as stage 3 has it.
QString normalFormula(const Trace& t, int p)
{
    const glm::dvec3 a = t.screenVertex(p, 1) - t.screenVertex(p, 0);
    const glm::dvec3 b = t.screenVertex(p, 2) - t.screenVertex(p, 1);
    return QStringLiteral("n = a x b with a = v2 - v1 = %1, b = v3 - v2 = %2 (screen space, "
                          "after the view rotation and the fit): n = %3, n^ = n / |n| = %4")
        .arg(vec(a), vec(b), vec(t.polygons[p].normal), vec(t.polygons[p].unitNormal()));
}

void compareNormals(const Trace& t, const StudentTable& csv, const PolygonRows& rows,
                    std::vector<StageFinding>& out)
{
    if (!csv.has("nx") || !csv.has("ny") || !csv.has("nz"))
        return;
    Stage s = stage("normal", "polygons");
    for (int p = 0; p < t.polygonCount(); ++p) {
        const StudentTable::Row* row = rows[p];
        if (!row || t.polygons[p].status == PolygonStatus::Degenerate)
            continue;
        const auto x = csv.number(*row, "nx"), y = csv.number(*row, "ny"),
                   z = csv.number(*row, "nz");
        if (!x || !y || !z)
            continue;
        ++s.f.checked;
        const glm::dvec3 theirs(*x, *y, *z);
        const glm::dvec3 ours = t.polygons[p].unitNormal();
        const double length = glm::length(theirs);
        const glm::dvec3 unit = length > 0.0 ? theirs / length : theirs;
        if (length > 0.0 && glm::length(unit - ours) <= 1e-4)
            continue; // the same direction: a normal not divided by |n| is not a fault here
        if (!s.differs())
            continue;
        QString words = QStringLiteral("polygon %1's normal: yours n = %2, the lecture's n^ = %3")
                            .arg(p)
                            .arg(vec(theirs), vec(ours));
        if (length > 0.0 && glm::dot(unit, ours) < -0.9999)
            words += QStringLiteral(": the other way round, as b x a would give it");
        s.describe(lineOf(csv, *row), p, "nx,ny,nz", vec(theirs), vec(ours), words,
                   normalFormula(t, p));
    }
    if (s.f.checked > 0)
        out.push_back(s.f);
}

void compareCull(const Trace& t, const StudentTable& csv, const PolygonRows& rows,
                 std::vector<StageFinding>& out)
{
    if (!csv.has("status"))
        return;
    Stage s = stage("cull", "polygons");
    for (int p = 0; p < t.polygonCount(); ++p) {
        const StudentTable::Row* row = rows[p];
        const PolygonStatus status = t.polygons[p].status;
        if (!row || status == PolygonStatus::Degenerate)
            continue;
        const QString word = csv.text(*row, "status").toLower();
        bool culled = false;
        if (word == "culled" || word == "hidden" || word == "true")
            culled = true;
        else if (word != "visible" && word != "false" && word != "clipped")
            continue; // empty, "?" or a word of their own: not compared
        ++s.f.checked;
        const bool ours = status == PolygonStatus::Culled;
        if (culled == ours)
            continue;
        const double nz = t.polygons[p].unitNormal().z;
        if (s.differs())
            s.describe(
                lineOf(csv, *row), p, "status", culled ? "culled" : "visible",
                ours ? "culled" : "visible",
                QStringLiteral("polygon %1: yours %2, the lecture's %3")
                    .arg(p)
                    .arg(culled ? "culled" : "visible", ours ? "culled" : "visible"),
                QStringLiteral("culled when n.z > 0 (it faces away from the viewer, who looks "
                               "along +z): n^.z = %1 %2 0; ")
                        .arg(n4(nz), nz > 0 ? ">" : "<=") +
                    normalFormula(t, p));
    }
    if (s.f.checked > 0)
        out.push_back(s.f);
}

// The lights of polygon p's sum, written out: "a = (..), I_1 = (..), cos_1 = .., R = (..)/255".
QString shadingNumbers(const Trace& t, int p)
{
    QString text = QStringLiteral("a = %1").arg(vec(t.settings.ambient));
    for (int k = 0; k < t.lightCount(); ++k)
        text += QStringLiteral(", I_%1 = %2, d^_%1 = %3, cos_%1 = n^ . d^_%1 = %4")
                    .arg(k + 1)
                    .arg(vec(t.viewLights[k].intensity), vec(t.viewLights[k].direction),
                         n4(t.cosine(p, k)));
    const glm::dvec3 r = t.scene->polygons[p].reflectance;
    return text + QStringLiteral(", R = (%1, %2, %3)/255").arg(r.x).arg(r.y).arg(r.z);
}

void compareCosines(const Trace& t, const StudentTable& csv, const PolygonRows& rows,
                    std::vector<StageFinding>& out)
{
    Stage s = stage("cosine", "polygons");
    for (int p = 0; p < t.polygonCount(); ++p) {
        const StudentTable::Row* row = rows[p];
        if (!row || t.polygons[p].status != PolygonStatus::Visible)
            continue;
        for (int k = 0; k < t.lightCount(); ++k) {
            const QString column =
                k == 0 ? QStringLiteral("cos") : QStringLiteral("cos%1").arg(k + 1);
            const std::optional<double> theirs = csv.number(*row, column);
            if (!theirs)
                continue;
            ++s.f.checked;
            const double ours = t.cosine(p, k);
            if (std::abs(*theirs - ours) <= 1e-4)
                continue;
            if (s.differs())
                s.describe(
                    lineOf(csv, *row), p, column, n4(*theirs), n4(ours),
                    QStringLiteral("polygon %1's cosine with light %2: yours %3, the lecture's %4")
                        .arg(p)
                        .arg(k + 1)
                        .arg(n4(*theirs), n4(ours)),
                    QStringLiteral("cos = n^ . d^, d^ the unit direction towards the light after "
                                   "the view rotation: ") +
                        shadingNumbers(t, p));
        }
    }
    if (s.f.checked > 0)
        out.push_back(s.f);
}

void compareColours(const Trace& t, const StudentTable& csv, const PolygonRows& rows,
                    std::vector<StageFinding>& out)
{
    if (!csv.has("r") || !csv.has("g") || !csv.has("b"))
        return;
    // 0-1 as PipeStep writes them, or 0-255 when any is above 1.
    bool eightBit = false;
    for (const StudentTable::Row& row : csv.rows)
        for (const char* c : {"r", "g", "b"})
            if (const auto v = csv.number(row, c); v && *v > 1.0 + 1e-9)
                eightBit = true;
    Stage s = stage("colour", "polygons");
    const bool truncate = whole(t);
    for (int p = 0; p < t.polygonCount(); ++p) {
        const StudentTable::Row* row = rows[p];
        if (!row || t.polygons[p].status != PolygonStatus::Visible)
            continue;
        const auto r = csv.number(*row, "r"), g = csv.number(*row, "g"), b = csv.number(*row, "b");
        if (!r || !g || !b)
            continue;
        ++s.f.checked;
        int theirs[3], ours[3];
        bool same = true;
        const double channels[3] = {*r, *g, *b};
        for (int c = 0; c < 3; ++c) {
            theirs[c] = static_cast<int>(std::lround(eightBit ? channels[c] : channels[c] * 255.0));
            ours[c] = colourByte(t.polygons[p].colour[c], truncate);
            same = same && std::abs(theirs[c] - ours[c]) <= 1; // one level is rounding
        }
        if (same)
            continue;
        if (s.differs())
            s.describe(
                lineOf(csv, *row), p, "r,g,b", bytes(theirs), bytes(ours),
                QStringLiteral("polygon %1's colour in 8 bits: yours %2, the lecture's %3")
                    .arg(p)
                    .arg(bytes(theirs), bytes(ours)),
                QStringLiteral("O_c = min(1, (a_c + sum_k I_kc max(0, cos_k)) R_c), in 8 bits "
                               "%1: ")
                        .arg(truncate ? "(int) (255 O) (comp261)" : "round(255 O)") +
                    shadingNumbers(t, p) +
                    QStringLiteral(", O = %1").arg(vec(t.polygons[p].colour)));
    }
    if (s.f.checked > 0)
        out.push_back(s.f);
}

// Which rows an edge list holds, in the convention's words, for polygon p.
QString rowsFormula(const Trace& t, int p, const std::vector<EdgeRow>& rows)
{
    const PolygonCorners screen = screenCorners(t, p);
    double lo = screen[0].y, hi = lo;
    for (int k = 1; k < screen.count; ++k) {
        lo = std::min(lo, screen[k].y);
        hi = std::max(hi, screen[k].y);
    }
    const QString span = rows.empty()
                             ? QStringLiteral("none")
                             : QStringLiteral("%1 to %2").arg(rows.front().y).arg(rows.back().y);
    if (whole(t))
        return QStringLiteral("the rows are ceil(ymin) to floor(ymax), sampled at whole y "
                              "(comp261): ymin = %1, ymax = %2, rows %3 (inside the window)")
            .arg(n4(lo), n4(hi), span);
    return QStringLiteral("the rows are those whose centre y + 0.5 lies in [ymin, ymax): ymin = "
                          "%1, ymax = %2, rows %3 (inside the window)")
        .arg(n4(lo), n4(hi), span);
}

QString crossingFormula(const Trace& t, int p, const EdgeRow& row, bool left)
{
    const int edge = left ? row.leftEdge : row.rightEdge;
    const double sample = row.y + sampleOffset(t.settings.convention);
    if (edge < 0)
        return QStringLiteral("row %1 holds the polygon's bottom, its vertices at ymax").arg(row.y);
    const int count = t.polygonVertexCount(p);
    glm::dvec3 a = t.screenVertex(p, edge), b = t.screenVertex(p, (edge + 1) % count);
    if (a.y > b.y)
        std::swap(a, b);
    return QStringLiteral("along edge v%1 - v%2 from %3 down to %4, at y = %5: t = (y - a.y) / "
                          "(b.y - a.y) = %6, x = a.x + t (b.x - a.x) = %7, z = a.z + t (b.z - "
                          "a.z) = %8")
        .arg(edge + 1)
        .arg((edge + 1) % count + 1)
        .arg(vec(a), vec(b), n4(sample), n4((sample - a.y) / (b.y - a.y)),
             n4(left ? row.xL : row.xR), n4(left ? row.zL : row.zR));
}

void compareEdges(const Trace& t, const StudentTable& csv, std::vector<StageFinding>& out)
{
    Stage s = stage("edges", "rows");
    // Their rows by polygon and y.
    std::map<int, std::map<int, const StudentTable::Row*>> theirs;
    for (const StudentTable::Row& row : csv.rows) {
        const auto p = csv.number(row, "polygon"), y = csv.number(row, "y");
        if (p && y && *p == std::floor(*p) && *y == std::floor(*y) && *p >= 0 &&
            *p < t.polygonCount() && *y >= 0 && *y < t.height())
            theirs[static_cast<int>(*p)].emplace(static_cast<int>(*y), &row);
    }
    const QString file = QFileInfo(csv.file).fileName();
    std::vector<EdgeRow> rows;
    for (int p = 0; p < t.polygonCount(); ++p) {
        if (t.polygons[p].status != PolygonStatus::Visible)
            continue;
        edgeList(screenCorners(t, p), t.height(), rows, nullptr, t.rules.edgeList);
        const std::map<int, const StudentTable::Row*>& mine = theirs[p];
        for (const EdgeRow& row : rows) {
            ++s.f.checked;
            const auto it = mine.find(row.y);
            if (it == mine.end()) {
                if (s.differs())
                    s.describe(file, p, "y", "", QString::number(row.y),
                               QStringLiteral("polygon %1: your edge list has no row %2")
                                   .arg(p)
                                   .arg(row.y),
                               rowsFormula(t, p, rows));
                continue;
            }
            const StudentTable::Row& r = *it->second;
            const struct {
                const char* column;
                double ours;
                bool left, depth;
            } values[] = {{"xl", row.xL, true, false},
                          {"xr", row.xR, false, false},
                          {"zl", row.zL, true, true},
                          {"zr", row.zR, false, true}};
            for (const auto& v : values) {
                const std::optional<double> their = csv.number(r, v.column);
                if (!their)
                    continue;
                const double tolerance = v.depth ? 1e-3 * std::max(1.0, std::abs(v.ours)) : 1e-3;
                if (std::abs(*their - v.ours) <= tolerance)
                    continue;
                const QString name =
                    QString::fromLatin1(v.column).replace(1, 1, v.left ? "L" : "R");
                if (s.differs())
                    s.describe(lineOf(csv, r), p, name, n4(*their), n4(v.ours),
                               QStringLiteral("polygon %1, row %2: %3 yours %4, the lecture's %5")
                                   .arg(p)
                                   .arg(row.y)
                                   .arg(name, n4(*their), n4(v.ours)),
                               crossingFormula(t, p, row, v.left));
                break;
            }
        }
        // Rows of theirs the lecture's has not (a vertex within float rounding of a whole row
        // is not counted: their floats may put it either side).
        const PolygonCorners screen = screenCorners(t, p);
        for (const auto& [y, r] : mine) {
            const bool listed = std::any_of(rows.begin(), rows.end(),
                                            [y = y](const EdgeRow& row) { return row.y == y; });
            bool rounding = false;
            for (int k = 0; k < screen.count; ++k)
                rounding = rounding ||
                           std::abs(screen[k].y - (y + sampleOffset(t.settings.convention))) < 1e-3;
            if (listed || rounding)
                continue;
            ++s.f.checked;
            if (s.differs())
                s.describe(
                    lineOf(csv, *r), p, "y", QString::number(y), "",
                    QStringLiteral("polygon %1: your edge list has row %2, the lecture's has not")
                        .arg(p)
                        .arg(y),
                    rowsFormula(t, p, rows));
        }
    }
    out.push_back(s.f);
}

void compareDepth(const Trace& t, const StudentDepth& depth, std::vector<StageFinding>& out)
{
    Stage s = stage("depth", "pixels");
    const FrameBuffer& buffers = t.finalBuffers;
    const QString file = QFileInfo(depth.file).fileName();
    if (depth.width != buffers.width || depth.height != buffers.height) {
        s.f.checked = 1;
        if (s.differs())
            s.describe(file, -1, "shape",
                       QStringLiteral("%1 x %2").arg(depth.width).arg(depth.height),
                       QStringLiteral("%1 x %2").arg(buffers.width).arg(buffers.height),
                       QStringLiteral("%1 is %2 x %3 values, the window %4 x %5 pixels")
                           .arg(file)
                           .arg(depth.width)
                           .arg(depth.height)
                           .arg(buffers.width)
                           .arg(buffers.height),
                       QStringLiteral("depth.npy holds a[y][x], shape (height, width)"));
        out.push_back(s.f);
        return;
    }
    const double offset = sampleOffset(t.settings.convention);
    for (int y = 0; y < buffers.height; ++y)
        for (int x = 0; x < buffers.width; ++x) {
            const size_t i = static_cast<size_t>(y) * buffers.width + x;
            const double theirs = depth.values[i];
            const bool theirsEmpty = !std::isfinite(theirs) || std::abs(theirs) >= 1e30;
            const int owner = buffers.owner[i];
            const double ours = buffers.depth[i];
            ++s.f.checked;
            if (theirsEmpty && owner < 0)
                continue;
            if (!theirsEmpty && owner >= 0 &&
                std::abs(theirs - ours) <= 1e-3 * std::max(1.0, std::abs(ours)))
                continue;
            if (!s.differs())
                continue;
            const QString theirText = theirsEmpty ? QStringLiteral("empty") : n4(theirs);
            const QString ourText = owner < 0 ? QStringLiteral("empty") : n4(ours);
            QString formula = QStringLiteral("the z-buffer keeps the nearest, smallest z; along a "
                                             "row z = zL + (x_s - xL) (zR "
                                             "- zL) / (xR - xL) at x_s = %1")
                                  .arg(offset > 0 ? "x + 0.5" : "x (comp261)");
            if (owner >= 0) {
                std::vector<EdgeRow> rows;
                edgeList(screenCorners(t, owner), t.height(), rows, nullptr, t.rules.edgeList);
                for (const EdgeRow& row : rows)
                    if (row.y == y)
                        formula += QStringLiteral(": polygon %1 nearest there, its row %2 has xL = "
                                                  "%3, zL = %4, xR = %5, zR = %6")
                                       .arg(owner)
                                       .arg(y)
                                       .arg(n4(row.xL), n4(row.zL), n4(row.xR), n4(row.zR));
            } else
                formula +=
                    QStringLiteral(": no polygon covers pixel (%1, %2), so it keeps +infinity")
                        .arg(x)
                        .arg(y);
            s.describe(file, owner, "z", theirText, ourText,
                       QStringLiteral("pixel (%1, %2): your depth %3, the lecture's %4")
                           .arg(x)
                           .arg(y)
                           .arg(theirText, ourText),
                       formula);
        }
    out.push_back(s.f);
}

} // namespace

const StageFinding* StageReport::first() const
{
    for (const StageFinding& s : stages)
        if (s.differing > 0)
            return &s;
    return nullptr;
}

StageReport compareStages(const Trace& lecture, const StudentFiles& theirs)
{
    StageReport report;
    if (theirs.polygons) {
        const StudentTable& csv = *theirs.polygons;
        const PolygonRows rows = rowsByPolygon(csv, lecture.polygonCount());
        compareNormals(lecture, csv, rows, report.stages);
        compareCull(lecture, csv, rows, report.stages);
        compareCosines(lecture, csv, rows, report.stages);
        compareColours(lecture, csv, rows, report.stages);
    }
    if (theirs.edges)
        compareEdges(lecture, *theirs.edges, report.stages);
    if (theirs.depth)
        compareDepth(lecture, *theirs.depth, report.stages);
    return report;
}

QString stageLine(const StageFinding& s)
{
    QString line =
        QStringLiteral("stage %1: %2 %3 compared, ").arg(s.stage).arg(s.checked).arg(s.units);
    if (s.differing == 0)
        return line + QStringLiteral("all the lecture's");
    line += QStringLiteral("%1 differ\n  first: %2: %3\n  the lecture's: %4")
                .arg(s.differing)
                .arg(s.where, s.words, s.formula);
    return line;
}

QString firstStageLine(const StageReport& report)
{
    const StageFinding* s = report.first();
    if (!s)
        return QStringLiteral("first_stage=none");
    auto field = [](QString v) { return v.isEmpty() ? QStringLiteral("-") : v.replace(' ', ""); };
    return QStringLiteral("first_stage=%1 polygon=%2 value=%3 yours=%4 lecture=%5")
        .arg(s->stage)
        .arg(s->polygon)
        .arg(field(s->value), field(s->theirs), field(s->ours));
}

} // namespace pipestep
