// SPDX-License-Identifier: MIT
#include "sceneopener.h"

#include "sceneloader.h"

#include <QtConcurrent/QtConcurrentRun>

namespace pipestep {

SceneOpener::SceneOpener(QObject* parent) : QObject(parent)
{
    m_poll.setInterval(50);
    connect(&m_poll, &QTimer::timeout, this, [this] {
        if (m_control)
            emit progress(m_control->permille);
    });
    connect(&m_watcher, &QFutureWatcher<Result>::finished, this, [this] {
        m_poll.stop();
        m_opening = false;
        const Result result = m_watcher.result();
        const bool cancelled = m_control->cancelled;
        const QString path = m_path;
        if (!m_next.isEmpty()) {
            // Another file was asked for meanwhile: that one is what the user wants now.
            const QString next = m_next;
            m_next.clear();
            open(next);
        } else if (cancelled) {
            emit this->cancelled(path);
        } else if (result.scene) {
            emit opened(path, result.scene);
        } else {
            emit failed(result.error);
        }
    });
}

SceneOpener::~SceneOpener()
{
    if (m_control)
        m_control->cancelled = true;
    m_watcher.waitForFinished();
}

void SceneOpener::open(const QString& path)
{
    if (m_opening) {
        m_next = path;
        m_control->cancelled = true;
        return;
    }
    m_path = path;
    m_control = std::make_shared<LoadControl>();
    m_opening = true;
    emit started(path);
    m_poll.start();
    m_watcher.setFuture(QtConcurrent::run([path, control = m_control] {
        Result result;
        auto scene = std::make_shared<Scene>();
        try {
            if (loadScene(path, *scene, result.error, control.get()))
                result.scene = std::move(scene);
        } catch (const std::bad_alloc&) {
            result.error = {path, 0, QStringLiteral("there is not enough memory to read it")};
        }
        return result;
    }));
}

void SceneOpener::cancel()
{
    m_next.clear();
    if (m_control)
        m_control->cancelled = true;
}

} // namespace pipestep
