// SPDX-License-Identifier: MIT
// Writes N quads that each cover a W x H window, for the depth-complexity benchmarks: in screen
// coordinates, so they are drawn with --no-fit, one behind another 10 units apart.
//   makelayers N back-to-front|front-to-back W H FILE.obj
// Back to front, every write passes (each quad is nearer than the one before); front to
// back, only the first quad's do.
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char* argv[])
{
    if (argc != 6 || (std::strcmp(argv[2], "back-to-front") != 0 &&
                      std::strcmp(argv[2], "front-to-back") != 0)) {
        std::fprintf(stderr, "usage: makelayers N back-to-front|front-to-back W H FILE.obj\n");
        return 2;
    }
    const int n = std::atoi(argv[1]), width = std::atoi(argv[3]), height = std::atoi(argv[4]);
    const bool backToFront = std::strcmp(argv[2], "back-to-front") == 0;
    std::FILE* out = std::fopen(argv[5], "w");
    if (!out) {
        std::perror(argv[5]);
        return 1;
    }
    std::fprintf(out, "# %d quads covering a %dx%d window, %s\n", n, width, height, argv[2]);
    const int corners[4][2] = {
        {-1, -1}, {width + 1, -1}, {width + 1, height + 1}, {-1, height + 1}};
    for (int i = 0; i < n; ++i) {
        const int z = backToFront ? (n - i) * 10 : (i + 1) * 10;
        // OBJ has y up and z towards the viewer; the screen has y down and z away from it.
        for (const auto& c : corners)
            std::fprintf(out, "v %d %d %d\n", c[0], -c[1], -z);
    }
    for (int i = 0; i < n; ++i)
        std::fprintf(out, "f %d %d %d %d\n", 4 * i + 1, 4 * i + 4, 4 * i + 3, 4 * i + 2);
    std::fclose(out);
    return 0;
}
