// SPDX-License-Identifier: MIT
#include "step.h"

#include <array>

namespace pipestep {

namespace {
constexpr std::array<const char*, stageCount> names = {"input", "transform", "fit",      "cull",
                                                       "shade", "edge-list", "z-buffer", "image"};
constexpr std::array<const char*, stageCount> titles = {"Input", "Transform", "Fit",      "Cull",
                                                        "Shade", "Edge list", "Z-buffer", "Image"};
constexpr std::array<const char*, stageCount> numbers = {"0", "1", "2", "3", "4a", "4b", "4c", "5"};
constexpr std::array<const char*, 3> granularities = {"stage", "polygon", "scanline"};
} // namespace

std::string stageName(Stage stage)
{
    return names[static_cast<int>(stage)];
}

std::string stepTitle(const Step& step)
{
    std::string title = stageTitle(step.stage);
    if (step.polygon >= 0)
        title.append(", polygon ").append(std::to_string(step.polygon));
    if (step.scanline >= 0)
        title.append(", scanline ").append(std::to_string(step.scanline));
    return title;
}

std::string stageTitle(Stage stage)
{
    return titles[static_cast<int>(stage)];
}

std::string lectureNumber(Stage stage)
{
    return numbers[static_cast<int>(stage)];
}

std::string stageHeading(Stage stage)
{
    if (stage == Stage::Input)
        return stageTitle(stage);
    std::string heading = "Stage ";
    heading += lectureNumber(stage);
    heading += ", ";
    heading += stageTitle(stage);
    return heading;
}

std::string longestStageTitle()
{
    std::string longest;
    for (const char* title : titles)
        if (std::string(title).size() > longest.size())
            longest = title;
    return longest;
}

const std::vector<LectureStep>& lectureSteps()
{
    static const std::vector<LectureStep> steps = {
        {"0", "Input"},
        {"1", "Transform"},
        {"2", "Fit"},
        {"3", "Cull"},
        {"4", "Shade, edge list, z-buffer"},
        {"5", "Image"},
    };
    return steps;
}

std::optional<Stage> stageFromName(const std::string& name)
{
    for (int i = 0; i < stageCount; ++i)
        if (name == names[i])
            return static_cast<Stage>(i);
    return std::nullopt;
}

std::string granularityName(Granularity granularity)
{
    return granularities[static_cast<int>(granularity)];
}

std::optional<Granularity> granularityFromName(const std::string& name)
{
    for (int i = 0; i < 3; ++i)
        if (name == granularities[i])
            return static_cast<Granularity>(i);
    return std::nullopt;
}

} // namespace pipestep
