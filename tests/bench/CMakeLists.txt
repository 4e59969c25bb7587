# SPDX-License-Identifier: MIT
# Benchmarks are not tests: run-bench.sh builds spheres and layers with makesphere and
# makelayers and times them with pipestep-cli bench. Nothing here runs under ctest.
add_executable(makesphere makesphere.cpp)
add_executable(makelayers makelayers.cpp)

# The window's redraw after a step or a scrub, on a big scene (see run-bench.sh).
add_executable(guibench guibench.cpp)
target_link_libraries(guibench PRIVATE pipestep_app Qt6::Test)
target_compile_definitions(guibench PRIVATE
    PIPESTEP_DESKTOP_SCREEN="${CMAKE_CURRENT_SOURCE_DIR}/desktop.json")
