// SPDX-License-Identifier: MIT
#pragma once

class QWidget;

namespace pipestep {

// Help > About PipeStep: the version, what it is for, the licence and where the credits are.
void showAboutBox(QWidget* parent);

} // namespace pipestep
