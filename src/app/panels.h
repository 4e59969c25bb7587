// SPDX-License-Identifier: MIT
#pragma once

namespace pipestep {

class EdgeListPanel;
class LessonPanel;
class MatrixPanel;
class PipelinePanel;
class PixelPanel;
class PolygonsPanel;
class ScenePanel;
class ShadingPanel;
class ViewportPanel;

// The window's panels, for the parts of the window that read more than one of them.
struct Panels {
    ViewportPanel* viewport = nullptr;
    PipelinePanel* pipeline = nullptr;
    PolygonsPanel* polygons = nullptr;
    MatrixPanel* matrix = nullptr;
    ShadingPanel* shading = nullptr;
    EdgeListPanel* edgeList = nullptr;
    PixelPanel* pixel = nullptr;
    ScenePanel* scene = nullptr;
    LessonPanel* lesson = nullptr;
};

} // namespace pipestep
