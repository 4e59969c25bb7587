// SPDX-License-Identifier: MIT
#pragma once

#include "lazyrefresh.h"

#include <QDockWidget>

namespace Ui {
class ShadingPanel;
}

namespace pipestep {

class StepController;

// The lecture's Lambert formula with the current polygon's numbers put in, term by term, for
// each colour channel, the clamp included. Every number comes from the Trace.
class ShadingPanel : public QDockWidget {
    Q_OBJECT
public:
    explicit ShadingPanel(StepController* controller, QWidget* parent = nullptr);
    ~ShadingPanel() override;

    QString text() const; // what it shows, as plain text
    QString html() const; // and as the document it is

private:
    void showHtml(const QString& html);
    void refresh();
    void refreshNow();

    Ui::ShadingPanel* m_ui;
    StepController* m_controller;
    QString m_html;
    LazyRefresh* m_refresh;
};

} // namespace pipestep
