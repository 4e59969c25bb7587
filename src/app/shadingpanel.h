// SPDX-License-Identifier: MIT
#pragma once

#include "lazyrefresh.h"
#include "panel.h"

namespace Ui {
class ShadingPanel;
}

namespace pipestep {

class StepController;

// The lecture's Lambert formula with the current polygon's numbers put in, term by term, for
// each colour channel, the clamp included. Every number comes from the Trace.
class ShadingPanel : public Panel {
    Q_OBJECT
public:
    std::optional<QImage> snapshotPicture(const QString& at) const override;
    explicit ShadingPanel(StepController* controller, QWidget* parent = nullptr);
    ~ShadingPanel() override;

    QString text() const; // what it shows, as plain text
    QString html() const; // and as the document it is

private:
    void showStep() override { refresh(); }
    void showHtml(const QString& html);
    void refresh();
    void refreshNow();

    Ui::ShadingPanel* m_ui;
    QString m_html;
    LazyRefresh* m_refresh;
};

} // namespace pipestep
