// SPDX-License-Identifier: MIT
#pragma once

#include "animation.h"

#include <QDialog>

#include <memory>

namespace Ui {
class AnimationDialog;
}

namespace pipestep {

// File > Export animation...: from the current step to one chosen on a timeline of its own,
// at a granularity, in one of the viewport's views, at a frame rate; or a turntable. It says
// how many frames that makes, and refuses a range of more than a GIF for slides holds.
class AnimationDialog : public QDialog {
    Q_OBJECT
public:
    // `view`: the viewport's (0 image, 1 depth, 2 scene, 3 all).
    AnimationDialog(std::shared_ptr<const Trace> trace, int64_t from, ViewportView view,
                    Colormap colormap, QWidget* parent = nullptr);
    ~AnimationDialog() override;

    AnimationOptions options() const;
    // The frames the choice makes, or -1 when it cannot be made (summary() says why).
    int frameCount() const { return m_frames; }
    QString summary() const;

private:
    void update();

    std::unique_ptr<Ui::AnimationDialog> m_ui;
    std::shared_ptr<const Trace> m_trace;
    int64_t m_from;
    Colormap m_colormap;
    int m_frames = -1;
};

} // namespace pipestep
