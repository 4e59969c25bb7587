#pragma once

#include <QByteArray>
#include <QString>

namespace pipestep {

// Writes the whole file or nothing (QSaveFile): a reader never sees half of it, and a failed
// write leaves what was there before. `error` says why on failure.
bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString& error);

} // namespace pipestep
