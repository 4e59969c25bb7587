// SPDX-License-Identifier: MIT
// pipestep_web_check SCENE: reads a scene with the readers and runs it with core, as compiled to
// WebAssembly, and prints what `pipestep-cli check` and the Pipeline panel count: so that the two
// builds can be compared number for number.
#include "pipeline.h"
#include "scenereader.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

using namespace pipestep;

int main(int argc, char* argv[])
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: pipestep_web_check SCENE\n");
        return 2;
    }
    std::ifstream in(argv[1], std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto scene = std::make_shared<Scene>();
    ReadError error;
    if (!readSceneText(bytes, argv[1], false, {}, *scene, error)) {
        std::fprintf(stderr, "%s\n", error.message().c_str());
        return 2;
    }
    const std::shared_ptr<const Trace> trace = run(scene, Settings());
    if (!trace)
        return 1;
    long long drawn = 0;
    for (const int32_t owner : trace->finalBuffers.owner)
        drawn += owner >= 0;
    std::printf("%s: %d polygons, %d visible, %d culled, %lld pixels drawn\n",
                scene->format.c_str(), trace->polygonCount(),
                trace->statusCount(PolygonStatus::Visible),
                trace->statusCount(PolygonStatus::Culled), drawn);
    return 0;
}
