// SPDX-License-Identifier: MIT
// The write log gives back every attempt as it was made, whichever way it keeps a polygon's
// writes: write by write, or a row at a time with its depth formula and pass bits.
#include "writelog.h"

#include <QTest>

#include <cmath>
#include <vector>

using namespace pipestep;

namespace {

// A 200-pixel-wide window and four polygons:
//  p0, write by write: (3, 0) at z 1.5 passes, (4, 0) at 2.5 fails; (3, 1) at 3 passes.
//  p1, rows kept: row 2 from x = 10, 100 pixels, z = 4 + (centre - 9.75) * 0.5, the writes
//      k = 0, 3, 6, ... 99 passing (34 of them, bits across two words); row 3 from x = 0, 10
//      pixels, z = 1 + centre * 0.25, all passing.
//  p2, no writes at all.
//  p3, rows kept: row 2 from x = 10, 8 pixels at z 100, all hidden.
WriteLog fourPolygons()
{
    WriteLog log;
    log.clear(4, 200, false);
    log.beginPolygon(false);
    WriteLog::PixelRecord* pixels = log.addPixels(2);
    pixels[0] = {3, 1, 1.5f};
    pixels[1] = {4, 0, 2.5f};
    pixels = log.addPixels(1);
    pixels[0] = {203, 1, 3.0f};
    log.endPolygon(0);

    log.beginPolygon(true);
    log.addRow(2 * 200 + 10, 100, 9.75, 4.0, 0.5, 34,
               [](uint32_t pixel) { return (pixel - 410) % 3 == 0; });
    log.addRow(3 * 200, 10, 0.0, 1.0, 0.25, 10, [](uint32_t) { return true; });
    log.endPolygon(1);

    log.beginPolygon(false);
    log.endPolygon(2);

    log.beginPolygon(true);
    log.addRow(2 * 200 + 10, 8, 10.0, 100.0, 0.0, 0, [](uint32_t) { return false; });
    log.endPolygon(3);
    return log;
}

} // namespace

class TestWriteLog : public QObject {
    Q_OBJECT
private slots:
    void positionsCountEveryAttempt();
    void eachWriteComesBackAsMade();
    void rowsEndWhereTheirWritesEnd();
    void passedWritesCountedUpToAPosition();
    void replayPutsOnlyPassedWrites();
    void replayInPartsEqualsReplayAtOnce();
    void attemptsAtOnePixelInOrder();
    void rowsAreKeptOnlyWhenThatIsSmaller();
};

void TestWriteLog::positionsCountEveryAttempt()
{
    const WriteLog log = fourPolygons();
    QCOMPARE(log.size(), size_t(3 + 110 + 0 + 8));
    QCOMPARE(log.polygonBegin(1), size_t(3));
    QCOMPARE(log.polygonBegin(2), size_t(113));
    QCOMPARE(log.polygonEnd(2), size_t(113));
    QCOMPARE(log.polygonOf(0), 0);
    QCOMPARE(log.polygonOf(2), 0);
    QCOMPARE(log.polygonOf(3), 1);
    QCOMPARE(log.polygonOf(112), 1);
    QCOMPARE(log.polygonOf(113), 3); // p2 made none
    QCOMPARE(log.polygonOf(120), 3);
}

void TestWriteLog::eachWriteComesBackAsMade()
{
    const WriteLog log = fourPolygons();
    auto check = [&](size_t position, uint32_t pixel, bool passed, float depth) {
        const DepthWrite w = log.at(position);
        QCOMPARE(w.pixel, pixel);
        QCOMPARE(w.passed, passed);
        QCOMPARE(w.depth, depth);
    };
    check(0, 3, true, 1.5f);
    check(1, 4, false, 2.5f);
    check(2, 203, true, 3.0f);
    // p1's row 2: centre 10.5 + k, z = 4 + (0.75 + k) * 0.5 = 4.375 + 0.5 k.
    check(3, 410, true, 4.375f);
    check(3 + 1, 411, false, 4.875f);
    check(3 + 63, 473, true, 35.875f);  // the last bit of the first word
    check(3 + 64, 474, false, 36.375f); // the first of the second
    check(3 + 99, 509, true, 53.875f);
    // Row 3: z = 1 + (0.5 + k) * 0.25.
    check(103, 600, true, 1.125f);
    check(112, 609, true, 3.375f);
    check(113, 410, false, 100.0f);
    check(120, 417, false, 100.0f);
}

void TestWriteLog::rowsEndWhereTheirWritesEnd()
{
    const WriteLog log = fourPolygons();
    QCOMPARE(log.endOfRow(0, 0), size_t(2));
    QCOMPARE(log.endOfRow(0, 1), size_t(3));
    QCOMPARE(log.endOfRow(1, 1), size_t(3)); // before its first row
    QCOMPARE(log.endOfRow(1, 2), size_t(103));
    QCOMPARE(log.endOfRow(1, 3), size_t(113));
    QCOMPARE(log.endOfRow(1, 7), size_t(113));
    QCOMPARE(log.endOfRow(3, 2), size_t(121));
}

void TestWriteLog::passedWritesCountedUpToAPosition()
{
    const WriteLog log = fourPolygons();
    QCOMPARE(log.passedBefore(0, 0), 0u);
    QCOMPARE(log.passedBefore(0, 2), 1u);
    QCOMPARE(log.passedBefore(0, 3), 2u);
    QCOMPARE(log.passedBefore(1, 2), 0u);       // before it began
    QCOMPARE(log.passedBefore(1, 3 + 64), 22u); // k = 0, 3, ..., 63
    QCOMPARE(log.passedBefore(1, 103), 34u);
    QCOMPARE(log.passedBefore(1, 108), 39u);
    QCOMPARE(log.passedBefore(1, 500), 44u);
    QCOMPARE(log.passedBefore(3, 121), 0u);
}

void TestWriteLog::replayPutsOnlyPassedWrites()
{
    const WriteLog log = fourPolygons();
    FrameBuffer buffers;
    buffers.reset(200, 4, false);
    log.replay(buffers, 0, log.size());
    QCOMPARE(buffers.owner[3], 0);
    QCOMPARE(buffers.depth[3], 1.5f);
    QCOMPARE(buffers.owner[4], -1);
    QVERIFY(std::isinf(buffers.depth[4]));
    QCOMPARE(buffers.owner[203], 0);
    QCOMPARE(buffers.owner[410], 1); // p3's 100 did not pass there
    QCOMPARE(buffers.depth[410], 4.375f);
    QCOMPARE(buffers.owner[411], -1);
    QCOMPARE(buffers.owner[509], 1);
    QCOMPARE(buffers.depth[509], 53.875f);
    QCOMPARE(buffers.owner[510], -1);
    for (int k = 0; k < 10; ++k) {
        QCOMPARE(buffers.owner[600 + k], 1);
        QCOMPARE(buffers.depth[600 + k], 1.0f + (0.5f + k) * 0.25f);
    }
    QCOMPARE(buffers.owner[610], -1);
}

void TestWriteLog::replayInPartsEqualsReplayAtOnce()
{
    const WriteLog log = fourPolygons();
    FrameBuffer once, parts;
    once.reset(200, 4, false);
    log.replay(once, 0, log.size());
    // Cut inside a polygon kept write by write, inside a row, between rows, at an empty one.
    for (const std::vector<size_t>& cuts :
         {std::vector<size_t>{1, 50, 103, 113}, {3, 67}, {2, 4, 5, 120}}) {
        parts.reset(200, 4, false);
        size_t from = 0;
        for (size_t cut : cuts) {
            log.replay(parts, from, cut);
            from = cut;
        }
        log.replay(parts, from, log.size());
        QVERIFY(parts.owner == once.owner);
        QVERIFY(parts.depth == once.depth);
    }
    // Up to a point inside p1's first row: its writes k < 10 only.
    parts.reset(200, 4, false);
    log.replay(parts, 0, 13);
    QCOMPARE(parts.owner[419], 1);  // k = 9
    QCOMPARE(parts.owner[422], -1); // k = 12, not reached
}

void TestWriteLog::attemptsAtOnePixelInOrder()
{
    const WriteLog log = fourPolygons();
    std::vector<std::pair<size_t, int>> seen;
    std::vector<bool> passed;
    log.forEachAttempt(410, log.size(), [&](size_t position, int polygon, const DepthWrite& w) {
        seen.push_back({position, polygon});
        passed.push_back(w.passed);
    });
    QCOMPARE(seen, (std::vector<std::pair<size_t, int>>{{3, 1}, {113, 3}}));
    QCOMPARE(passed, (std::vector<bool>{true, false}));
    seen.clear();
    log.forEachAttempt(410, 113, [&](size_t position, int polygon, const DepthWrite&) {
        seen.push_back({position, polygon});
    });
    QCOMPARE(seen.size(), size_t(1)); // p3's attempt comes at 113, not before
    seen.clear();
    log.forEachAttempt(4, log.size(), [&](size_t position, int polygon, const DepthWrite&) {
        seen.push_back({position, polygon});
    });
    QCOMPARE(seen, (std::vector<std::pair<size_t, int>>{{1, 0}}));
}

void TestWriteLog::rowsAreKeptOnlyWhenThatIsSmaller()
{
    // 5 pixels a row on average: 8 bytes each beat a 40-byte row record and its word of pass
    // bits (48 > 40); from 6 pixels, 48 bytes a row are no more than 8 a write.
    QVERIFY(!WriteLog::keepsRows(5 * 100 + 99, 100));
    QVERIFY(WriteLog::keepsRows(6 * 100, 100));
    QCOMPARE(WriteLog::mostBytes(599, 100, 100, false), uint64_t(599 * 8));
    QCOMPARE(WriteLog::mostBytes(600, 100, 100, false), uint64_t(100 * 40 + 100 * 8));
    // Smooth shading keeps each write's colour, 12 bytes, either way.
    QCOMPARE(WriteLog::mostBytes(599, 100, 100, true), uint64_t(599 * 20));
}

QTEST_APPLESS_MAIN(TestWriteLog)
#include "tst_writelog.moc"
