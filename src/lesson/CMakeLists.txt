# SPDX-License-Identifier: MIT
# A lesson run: each step's own run of the pipeline, its prompts checked against the Trace, and
# the handout and worksheet written from it.
add_library(pipestep_lesson STATIC
    handout.cpp handout.h
    handoutpages.cpp handoutpages.h
    handouttables.cpp handouttables.h
    lessonanimations.cpp lessonanimations.h
    lessonhandout.cpp lessonhandout.h
    lessonrun.cpp lessonrun.h
    stepcheck.cpp stepcheck.h
)
target_include_directories(pipestep_lesson PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pipestep_lesson PUBLIC pipestep_io pipestep_draw)
