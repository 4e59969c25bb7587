# SPDX-License-Identifier: MIT
# Pictures of a run: the image and the depth heatmap with its legend, the wireframe with its
# labels. QtGui painting, no files and no widgets.
add_library(pipestep_draw STATIC
    animationframes.cpp animationframes.h
    colormap.cpp colormap.h
    colormapdata.cpp colormapdata.h
    colourimage.cpp colourimage.h
    depthheatmap.cpp depthheatmap.h
    pixeldifference.cpp pixeldifference.h
    printedpixels.cpp printedpixels.h
    labellayout.cpp labellayout.h
    selectedpolygon.cpp selectedpolygon.h
    wireframe.cpp wireframe.h
    wireframelegend.cpp wireframelegend.h
)
target_include_directories(pipestep_draw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(pipestep_draw PUBLIC pipestep_core Qt6::Core Qt6::Gui PRIVATE Threads::Threads)
