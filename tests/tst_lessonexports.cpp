// SPDX-License-Identifier: MIT
// What a file written while a lesson's question is open holds: what the screen shows and no
// more. Every shipped prompt, exported at every step of its run before it is answered, checked
// by what each kind of quantity is read from: the ledger's cells, the arrays' pixels, the
// matrix's files, the manifest's lights, counts and mistakes.
#include "lessonpanel.h"
#include "lessonrun.h"
#include "quantity.h"
#include "windowtest.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>

using namespace pipestep;
using namespace pipestep::windowtest;

namespace {

// A polygons.csv row by its polygon, each cell by its column's name.
QMap<QString, QString> ledgerRow(const QString& path, int polygon)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    const QStringList header = QString::fromUtf8(file.readLine()).trimmed().split(',');
    while (!file.atEnd()) {
        const QStringList cells = QString::fromUtf8(file.readLine()).trimmed().split(',');
        if (cells.value(0).toInt() != polygon)
            continue;
        QMap<QString, QString> row;
        for (int c = 0; c < header.size(); ++c)
            row[header[c]] = cells.value(c);
        return row;
    }
    return {};
}

// A pixel of a 2-D .npy array (version 1 header, little-endian float32 or int32), as a double.
std::optional<double> npyPixel(const QString& path, int x, int y)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    const QByteArray bytes = file.readAll();
    const int headerLength = uchar(bytes[8]) | (uchar(bytes[9]) << 8);
    const QByteArray header = bytes.mid(10, headerLength);
    const int columns = QRegularExpression(R"(\((\d+), (\d+)\))").match(header).captured(2).toInt();
    const qsizetype at = 10 + headerLength + (qsizetype(y) * columns + x) * 4;
    if (header.contains("<f4")) {
        float v;
        std::memcpy(&v, bytes.constData() + at, 4);
        return v;
    }
    int32_t v;
    std::memcpy(&v, bytes.constData() + at, 4);
    return v;
}

bool isNumber(const QString& cell)
{
    bool ok = false;
    cell.toDouble(&ok);
    return ok;
}

} // namespace

class TestLessonExports : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void anExportHoldsNoAnswerBeforeItIsGiven();

private:
    // What step `t`'s question would give away in the snapshot in `folder`, if anything.
    QStringList leaksOf(const Quantity& q, bool open, int selected, const QString& folder);
    QTemporaryDir m_settings;
    MainWindow* m_window = nullptr;
};

void TestLessonExports::initTestCase()
{
    const QString problem = prepareWindowTests(m_settings.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void TestLessonExports::init()
{
    m_window = openWindow();
    QVERIFY(m_window);
}

void TestLessonExports::cleanup()
{
    delete m_window;
    m_window = nullptr;
}

QStringList TestLessonExports::leaksOf(const Quantity& q, bool open, int selected,
                                       const QString& folder)
{
    const QDir dir(folder);
    const QString name = quantityInfo(q.kind).name;
    QStringList leaks;
    auto absent = [&](const QString& file) {
        if (dir.exists(file))
            leaks << file;
    };
    // The ledger's cells of the polygon asked about: none may hold a number.
    auto cellsHidden = [&](const QStringList& columns) {
        const QMap<QString, QString> row = ledgerRow(dir.filePath("polygons.csv"), q.polygon);
        for (const QString& column : columns)
            if (isNumber(row.value(column)))
                leaks << QStringLiteral("polygons.csv %1 of polygon %2: %3")
                             .arg(column)
                             .arg(q.polygon)
                             .arg(row.value(column));
    };
    const QJsonObject manifest =
        QJsonDocument::fromJson([&] {
            QFile f(dir.filePath("manifest.json"));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }())
            .object();
    if (!manifest.value("withheld").isObject() ||
        manifest.value("withheld").toObject().value("reproducible").toBool(true))
        leaks << "manifest.json says nothing is withheld";
    const bool itsPolygonShown = open || selected == q.polygon;

    if (name == "screen-vertex" || name == "combined-entry" || name == "fit-scale") {
        absent("matrix.json"); // M, and M v for every vertex
        absent("vertices.csv");
        absent("panel-matrix.png");
    } else if (name == "view-light") {
        const QJsonValue d = manifest.value("lights_in_effect")
                                 .toObject()
                                 .value("lights")
                                 .toArray()
                                 .at(q.light - 1)
                                 .toObject()
                                 .value("direction_view");
        if (!d.isNull())
            leaks << "manifest.json direction_view";
        if (open)
            absent("panel-shading.png");
    } else if (name == "normal" || name == "normal-z" || name == "unit-normal") {
        cellsHidden({"nx", "ny", "nz"});
        if (itsPolygonShown)
            absent("panel-shading.png");
    } else if (name == "cosine" || name == "reflection") {
        cellsHidden({"cos"});
        if (itsPolygonShown)
            absent("panel-shading.png");
    } else if (name == "colour") {
        cellsHidden({"r", "g", "b"});
        if (itsPolygonShown)
            absent("panel-shading.png");
    } else if (name == "pixels-drawn" || name == "pixels-kept") {
        cellsHidden({name == "pixels-drawn" ? "pixels_drawn" : "pixels_final"});
        if (open)
            absent("panel-pipeline.png");
    } else if (name == "count") {
        absent("polygons.csv"); // its status column
        absent("panel-pipeline.png");
        if (!manifest.value("counts").isNull())
            leaks << "manifest.json counts";
    } else if (name == "edge-row" || name == "pixels-in-row") {
        absent("edges.csv");
        if (itsPolygonShown)
            absent("panel-edge-list.png");
    } else if (name == "depth" || name == "owner" || name == "pixel-colour") {
        const std::optional<double> depth = npyPixel(dir.filePath("depth.npy"), q.x, q.y);
        if (depth && !std::isnan(*depth))
            leaks << QStringLiteral("depth.npy (%1, %2): %3").arg(q.x).arg(q.y).arg(*depth);
        const std::optional<double> owner = npyPixel(dir.filePath("owner.npy"), q.x, q.y);
        if (owner && *owner != -2)
            leaks << QStringLiteral("owner.npy (%1, %2): %3").arg(q.x).arg(q.y).arg(*owner);
        if (open)
            absent("panel-pixel.png");
    } else if (name == "mistake") {
        if (manifest.value("settings").toObject().value("mistakes").toString() != "withheld")
            leaks << "manifest.json settings.mistakes";
        for (const char* table : {"matrix.json", "vertices.csv", "polygons.csv", "edges.csv"})
            absent(table);
    } else if (name == "vertex-normal") {
        if (itsPolygonShown)
            absent("panel-shading.png");
    }
    return leaks;
}

void TestLessonExports::anExportHoldsNoAnswerBeforeItIsGiven()
{
    // Ctrl+E at every step of every lesson, no question answered: for the step's own question
    // and each one further on in the same run, the snapshot leaves out what gives it.
    LessonPanel* lesson = m_window->lessonPanel();
    QStringList leaks;
    QSet<QString> kinds;
    int checked = 0;
    const QDir lessons(QStringLiteral(PIPESTEP_SOURCE_DIR "/lessons"));
    for (const QString& folder : lessons.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QVERIFY(m_window->openLesson(lessons.filePath(folder)));
        for (;;) {
            QCoreApplication::sendPostedEvents();
            QCoreApplication::processEvents();
            const LessonRun& run = lesson->run();
            const size_t s = size_t(lesson->stepIndex());
            std::vector<size_t> asked;
            for (size_t t = s; t < run.lesson.steps.size(); ++t)
                if (run.lesson.steps[t].prompt && run.sameRun(s, t) &&
                    run.lesson.steps[t].prompt->quantity.kind != QuantityKind::ModelVertex)
                    asked.push_back(t);
            if (!asked.empty()) {
                QTemporaryDir folder;
                QVERIFY(m_window->exportSnapshotTo(folder.path()));
                const int selected = m_window->controller().selectedPolygon();
                for (size_t t : asked) {
                    const Quantity& q = run.lesson.steps[t].prompt->quantity;
                    for (const QString& leak : leaksOf(q, t == s, selected, folder.path()))
                        leaks << QStringLiteral("%1 step %2, step %3's %4: %5")
                                     .arg(QFileInfo(lesson->path()).fileName())
                                     .arg(s + 1)
                                     .arg(t + 1)
                                     .arg(quantityInfo(q.kind).name, leak);
                    kinds << quantityInfo(q.kind).name;
                    ++checked;
                }
            }
            if (lesson->stepIndex() + 1 == lesson->stepCount())
                break;
            QTest::keyClick(m_window, Qt::Key_PageDown); // the clicker's Next
        }
    }
    QVERIFY(checked > 50);
    // Every kind a shipped lesson asks (but a vertex of the scene file, which is its input).
    for (const char* kind :
         {"screen-vertex", "fit-scale", "view-light", "normal", "cosine", "colour", "count",
          "pixels-in-row", "pixels-drawn", "depth", "owner", "mistake"})
        QVERIFY2(kinds.contains(kind), kind);
    leaks.removeDuplicates();
    QVERIFY2(leaks.isEmpty(), qPrintable(leaks.mid(0, 30).join("\n")));
}

QTEST_MAIN(TestLessonExports)
#include "tst_lessonexports.moc"
