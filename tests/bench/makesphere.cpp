// SPDX-License-Identifier: MIT
// Writes a UV sphere of about N triangles as an OBJ file, for the benchmarks.
//   makesphere N FILE
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

int main(int argc, char* argv[])
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: makesphere TRIANGLES FILE.obj\n");
        return 2;
    }
    const long wanted = std::atol(argv[1]);
    // 2 * slices * (stacks - 1) triangles with slices = 2 * stacks.
    const int stacks =
        std::max(3, static_cast<int>(std::lround(std::sqrt(wanted / 4.0 + 0.25) + 0.5)));
    const int slices = 2 * stacks;
    std::FILE* out = std::fopen(argv[2], "w");
    if (!out) {
        std::perror(argv[2]);
        return 1;
    }
    std::fprintf(out, "# UV sphere: %d stacks, %d slices, %d triangles\n", stacks, slices,
                 2 * slices * (stacks - 1));
    const double pi = std::numbers::pi;
    std::fprintf(out, "v 0 1 0\n");
    for (int i = 1; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const double theta = pi * i / stacks, phi = 2 * pi * j / slices;
            std::fprintf(out, "v %.7f %.7f %.7f\n", std::sin(theta) * std::cos(phi),
                         std::cos(theta), std::sin(theta) * std::sin(phi));
        }
    std::fprintf(out, "v 0 -1 0\n");
    const int bottom = 1 + (stacks - 1) * slices + 1;
    auto ring = [&](int i, int j) { return 2 + (i - 1) * slices + (j % slices); };
    // Anticlockwise seen from outside, as OBJ expects.
    for (int j = 0; j < slices; ++j)
        std::fprintf(out, "f 1 %d %d\n", ring(1, j + 1), ring(1, j));
    for (int i = 1; i < stacks - 1; ++i)
        for (int j = 0; j < slices; ++j) {
            std::fprintf(out, "f %d %d %d\n", ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
            std::fprintf(out, "f %d %d %d\n", ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
        }
    for (int j = 0; j < slices; ++j)
        std::fprintf(out, "f %d %d %d\n", bottom, ring(stacks - 1, j), ring(stacks - 1, j + 1));
    std::fclose(out);
    return 0;
}
