# SPDX-License-Identifier: MIT
# The pipeline itself: C++20 and GLM, no Qt, so it can be read and tested on its own.
add_library(pipestep_core STATIC
    answerguard.cpp answerguard.h
    cull.cpp cull.h
    cursor.cpp cursor.h
    edgelist.cpp edgelist.h
    explanation.cpp explanation.h explanationparts.h explanationrender.cpp
    matrixexplanation.cpp pixelshading.cpp shadingworking.cpp
    flatrow.h
    tracerecord.h
    zbufferfill.h
    framebuffer.cpp framebuffer.h
    noinitallocator.h
    panelids.cpp panelids.h
    polygoncorners.h
    positionkey.h
    numbertext.cpp numbertext.h
    lesson.cpp lesson.h
    mistakes.cpp mistakes.h
    pipeline.cpp pipeline.h
    quantity.cpp quantity.h quantitytext.cpp
    runrules.cpp runrules.h
    scene.cpp scene.h
    scenecheck.cpp scenecheck.h
    settings.cpp settings.h
    shading.h
    shadingbreakdown.cpp shadingbreakdown.h
    step.cpp step.h
    trace.cpp trace.h
    tracebudget.cpp tracebudget.h
    viewportview.cpp viewportview.h
    transforms.cpp transforms.h
    writelog.cpp writelog.h
    zbufferreplay.cpp zbufferreplay.h
)
target_include_directories(pipestep_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No silent float <-> double conversions between GLM types: every number a person reads is a
# double, and where one becomes a float (the z-buffer's pixels) the code says so.
target_compile_definitions(pipestep_core PUBLIC GLM_FORCE_EXPLICIT_CTOR)
target_link_libraries(pipestep_core PUBLIC glm::glm
    # Number text: header-only and locale-free, so core compiles for WebAssembly as it is.
    PRIVATE fmt::fmt-header-only FastFloat::fast_float)
