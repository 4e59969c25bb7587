// SPDX-License-Identifier: MIT
#pragma once

#include "step.h"
#include "trace.h"

#include <QAbstractTableModel>

#include <memory>

namespace pipestep {

// The lecture's stages in order with what each did ("968 polygons: 471 culled, ..."); the
// stage the cursor is at is marked.
class PipelineModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Row { InputRow, TransformRow, FitRow, CullRow, PolygonsRow, ImageRow, RowCount };

    explicit PipelineModel(QObject* parent = nullptr);

    void setTrace(std::shared_ptr<const Trace> trace);
    void setCurrent(const Step& step);
    static int rowOf(Stage stage);
    Step stepFor(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    QString summary(int row) const;

    std::shared_ptr<const Trace> m_trace;
    Step m_current;
    QString m_imageSummary; // stage 5 in a sentence
};

} // namespace pipestep
