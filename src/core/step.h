// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace pipestep {

// The lecture's stages in order; Shade, EdgeList and ZBuffer repeat for every visible polygon.
enum class Stage { Input, Transform, Fit, Cull, Shade, EdgeList, ZBuffer, Image };
constexpr int stageCount = 8;

// How far one step goes: to the next stage, the next polygon, or the next scanline.
enum class Granularity { Stage, Polygon, Scanline };

// A point in a run. `polygon` is set for Shade, EdgeList and ZBuffer; `scanline` for ZBuffer:
// the z-buffer holds the polygon's rows up to and including that y. A polygon that covers no
// scanline has one ZBuffer step, with scanline -1.
struct Step {
    Stage stage = Stage::Input;
    int polygon = -1;
    int scanline = -1;

    bool operator==(const Step&) const = default;
};

std::string stageName(Stage stage);  // "input", "transform", ..., "edge-list", "z-buffer"
std::string stageTitle(Stage stage); // "Input", "Transform", ..., "Edge list", "Z-buffer"
// The lecture's number of a stage: "0" for the input, "1" to "3", "4a" to "4c", "5".
std::string lectureNumber(Stage stage);
// A heading for a stage's working: "Stage 4b, Edge list"; the input's is "Input".
std::string stageHeading(Stage stage);
// The longest title a stage has, for a label that must not change width as the steps go.
std::string longestStageTitle();

// The lecture's six steps, as the Pipeline panel lists them: "4 Shade, edge list, z-buffer".
struct LectureStep {
    const char* number;
    const char* title;
};
const std::vector<LectureStep>& lectureSteps();
// What a step is, as the window, the handouts and the lessons name it: "Z-buffer, polygon 3,
// scanline 7", "Cull".
std::string stepTitle(const Step& step);
std::optional<Stage> stageFromName(const std::string& name);
std::string granularityName(Granularity granularity); // "stage", "polygon", "scanline"
std::optional<Granularity> granularityFromName(const std::string& name);

} // namespace pipestep
