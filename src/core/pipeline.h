#pragma once

#include "edgelist.h"
#include "framebuffer.h"
#include "scene.h"
#include "settings.h"
#include "trace.h"

#include <atomic>
#include <memory>
#include <vector>

namespace pipestep {

// Runs the whole pipeline and records everything it does.
std::shared_ptr<const Trace> run(std::shared_ptr<const Scene> scene, const Settings& settings);

// Lets another thread follow a long run and stop it part way.
struct RunControl {
    std::atomic<bool> cancelled{false};
    std::atomic<int> polygonsDone{0};
};

// The same, into a Trace whose storage is reused (benchmarks render many frames). With a
// control, returns false when it was cancelled: the Trace is then incomplete.
bool run(std::shared_ptr<const Scene> scene, const Settings& settings, Trace& trace,
         RunControl* control = nullptr);

// An untraced render: only the image and the z-buffer, plus the scratch space it reuses.
struct Frame {
    FrameBuffer buffers;
    std::vector<glm::vec3> polygonColours;   // flat colour of each polygon, 0-1
    std::vector<glm::vec3> screenVertices;   // scratch
    std::vector<glm::vec3> vertexAttributes; // scratch: smooth shading's, per corner
    std::vector<EdgeRow> rows;               // scratch
    std::vector<float> cosines;              // scratch
};

void render(const Scene& scene, const Settings& settings, Frame& frame);

// The lights the pipeline uses: the settings' when given, else the scene's.
const std::vector<Light>& effectiveLights(const Scene& scene, const Settings& settings);

} // namespace pipestep
