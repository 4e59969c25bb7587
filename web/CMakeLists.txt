# SPDX-License-Identifier: MIT
# The web page: core and the readers, compiled to WebAssembly. A check that they compile and run
# there as they do natively: a course scene read and run, its counts printed, under Node.
add_executable(pipestep_web_check webcheck.cpp)
target_link_libraries(pipestep_web_check PRIVATE pipestep_readers pipestep_core)
target_link_options(pipestep_web_check PRIVATE -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1)
