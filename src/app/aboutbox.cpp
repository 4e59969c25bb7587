// SPDX-License-Identifier: MIT
#include "aboutbox.h"

#include <QApplication>
#include <QCoreApplication>
#include <QMessageBox>

namespace pipestep {

void showAboutBox(QWidget* parent)
{
    QMessageBox::about(
        parent, QCoreApplication::translate("MainWindow", "About PipeStep"),
        QCoreApplication::translate(
            "MainWindow",
            "<p><b>PipeStep %1</b></p><p>A step-through debugger for the z-buffer rendering "
            "pipeline of the lecture: every number a student can see, check by hand and "
            "export.</p><p>Free software under the MIT licence. Its README (installed in "
            "/usr/share/doc/pipestep) credits the course and the colormaps.</p>")
            .arg(QApplication::applicationVersion()));
}

} // namespace pipestep
