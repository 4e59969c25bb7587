// SPDX-License-Identifier: MIT
#pragma once

#include "cursor.h"
#include "pixeldifference.h"
#include "settings.h"

#include <QImage>
#include <QObject>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace pipestep {

class StepController;

// Compare mode. The run shown when it starts is A, kept as it was; the controller's run, edited
// as ever (its settings, or another scene of as many polygons), is B. A's cursor follows B's to
// the same (stage, polygon, scanline), or the nearest A has; at each move the two images and
// their difference are made again. Stopping goes back to A alone.
class CompareRun : public QObject {
    Q_OBJECT
public:
    explicit CompareRun(StepController* controller, QObject* parent = nullptr);

    bool active() const { return m_cursor.has_value(); }
    void start();
    // A is a run of the controller's scene made elsewhere (a lesson's step compares with it).
    void startWith(std::shared_ptr<const Trace> a);
    void stop();    // back to A alone, its settings or scene as they were
    void abandon(); // compare mode ends, and the run shown stays shown

    const Trace& a() const { return m_cursor->trace(); }
    const Cursor& aCursor() const { return *m_cursor; }
    // Whether A has B's step itself (not only the nearest one).
    bool aHasTheStep() const { return m_sameStep; }
    // Whether the pixels compare: the two windows are of one size.
    bool comparable() const { return !m_kinds.empty(); }
    const QImage& imageA() const { return m_imageA; }
    const QImage& imageB() const { return m_imageB; }
    const QImage& difference() const { return m_difference; }
    const std::array<int64_t, kPixelDifferences>& counts() const { return m_counts; }
    // What B changes from A, in words, with B's values ("gouraud shading"), or "another scene".
    QString whatDiffers() const;
    // The same of A ("flat shading"); "as it was" when B changes nothing yet or its scene.
    QString whatAHas() const;

signals:
    void changed(); // started, stopped, or A, B or their difference moved on

private:
    void follow();
    void forget(); // run A and its pictures
    void begin(std::shared_ptr<const Trace> a);

    StepController* m_controller;
    std::shared_ptr<const Scene> m_scene; // A's
    Settings m_settings;
    std::optional<Cursor> m_cursor;
    bool m_sameStep = true;
    QImage m_imageA, m_imageB, m_difference;
    // What the pictures were made from, so that a move makes again only the rows it wrote.
    std::vector<QRgb> m_paletteA, m_paletteB;
    std::shared_ptr<const Trace> m_madeB;
    size_t m_madeAt[2] = {0, 0}; // A's and B's log positions
    std::vector<PixelDifference> m_kinds;
    std::array<int64_t, kPixelDifferences> m_counts{};
};

} // namespace pipestep
