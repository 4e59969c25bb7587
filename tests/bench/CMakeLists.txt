# Benchmarks are not tests: run-bench.sh builds spheres with makesphere and times them with
# pipestep-cli bench. Nothing here runs under ctest.
add_executable(makesphere makesphere.cpp)
