#pragma once

#include "step.h"
#include "trace.h"

#include <QAbstractItemModel>

#include <memory>

namespace pipestep {

// The lecture's stages in order with what each did ("968 polygons: 471 culled, ..."); under
// stage 4 the visible polygons it draws one by one, fetched as they are needed. The step the
// cursor is at is marked.
class PipelineModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Row { InputRow, TransformRow, FitRow, CullRow, PolygonsRow, ImageRow, RowCount };

    explicit PipelineModel(QObject* parent = nullptr);

    void setTrace(std::shared_ptr<const Trace> trace);
    void setCurrent(const Step& step);
    QModelIndex indexOf(const Step& step); // fetches the polygon's row if need be
    Step stepFor(const QModelIndex& index) const;

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    bool hasChildren(const QModelIndex& parent = {}) const override;
    bool canFetchMore(const QModelIndex& parent) const override;
    void fetchMore(const QModelIndex& parent) override;

private:
    QString summary(int row) const;
    QString polygonSummary(int slot) const;
    bool isCurrent(const QModelIndex& index) const;
    void fetchUpTo(int slot);

    std::shared_ptr<const Trace> m_trace;
    int m_fetched = 0; // polygon rows made so far
    bool m_fetching = false;
    bool m_fetchQueued = false;
    Step m_current;
    size_t m_pixelsDrawn = 0;
    int m_polygonsSeen = 0;
};

} // namespace pipestep
