// SPDX-License-Identifier: MIT
#pragma once

#include "loadcontrol.h"
#include "loaderror.h"
#include "scene.h"

#include <QFutureWatcher>
#include <QObject>
#include <QTimer>

#include <memory>

namespace pipestep {

// Reads a scene file on a worker thread, so that a large one leaves the window responsive,
// with its progress and a Cancel; the scene shown stays until the new one is read.
class SceneOpener : public QObject {
    Q_OBJECT
public:
    explicit SceneOpener(QObject* parent = nullptr);
    ~SceneOpener() override;

    bool isOpening() const { return m_opening; }

public slots:
    void open(const QString& path); // a file being read already is given up
    void cancel();

signals:
    void started(const QString& path);
    void progress(int permille);
    void opened(const QString& path, std::shared_ptr<const Scene> scene);
    void failed(const LoadError& error);
    void cancelled(const QString& path);

private:
    struct Result {
        std::shared_ptr<const Scene> scene; // null unless read
        LoadError error;
    };
    QFutureWatcher<Result> m_watcher;
    std::shared_ptr<LoadControl> m_control;
    QString m_path;
    QString m_next; // asked for while another was being read
    bool m_opening = false;
    QTimer m_poll;
};

} // namespace pipestep
