# SPDX-License-Identifier: MIT
# Benchmarks are not tests: run-bench.sh builds spheres and layers with makesphere and
# makelayers and times them with pipestep-cli bench. Each runs under ctest in a short mode, not
# for its figures (no timing is checked) but so that none can go stale: it must still run, and
# measure what it says.
add_executable(makesphere makesphere.cpp)
add_executable(makelayers makelayers.cpp)

# The window's redraw after a step or a scrub, on a big scene (see run-bench.sh).
add_executable(guibench guibench.cpp)
target_link_libraries(guibench PRIVATE pipestep_app Qt6::Test)
target_compile_definitions(guibench PRIVATE
    PIPESTEP_DESKTOP_SCREEN="${CMAKE_CURRENT_SOURCE_DIR}/desktop.json")

add_test(NAME bench-cli-short COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/run-bench.sh --short)
set_tests_properties(bench-cli-short PROPERTIES ENVIRONMENT "${PIPESTEP_TEST_ENVIRONMENT}"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PASS_REGULAR_EXPRESSION "frames=1 .*traced_median_ms=.*animate by polygon: ")
# The window's drag, steps and scrubs on the course's monkey: the drag must turn the view
# (guibench says "the view did not turn" and fails when its drag reaches the wrong view).
add_test(NAME bench-gui-short COMMAND guibench ${PROJECT_SOURCE_DIR}/tests/data/scenes/comp261-a-monkey.txt 600x600)
set_tests_properties(bench-gui-short PROPERTIES ENVIRONMENT
    "${PIPESTEP_TEST_ENVIRONMENT};QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/desktop.json"
    PASS_REGULAR_EXPRESSION "drag_ms=.*step_ms=.*compare_step_ms=")
