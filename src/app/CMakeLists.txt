# SPDX-License-Identifier: MIT
# pipestep: the Qt Widgets debugger. Panels are a class here and a Designer form in ui/.
set(CMAKE_AUTOUIC_SEARCH_PATHS ${PROJECT_SOURCE_DIR}/ui)

# Everything but main.cpp, so the GUI tests link the real panels.
add_library(pipestep_app STATIC
    aboutbox.cpp aboutbox.h
    appicon.cpp appicon.h
    animationdialog.cpp animationdialog.h
    currentrow.h
    decimalspinbox.h
    timelinebar.cpp timelinebar.h
    typednumber.h
    swatch.h
    debuggerkeys.cpp debuggerkeys.h
    drawordermodel.cpp drawordermodel.h
    edgelistmodel.cpp edgelistmodel.h
    edgelistpanel.cpp edgelistpanel.h
    fittedcolumns.cpp fittedcolumns.h
    answercover.cpp answercover.h
    answercovering.cpp answercovering.h
    lessoncatalogue.cpp lessoncatalogue.h
    lessonpanel.cpp lessonpanel.h
    lessonsession.cpp lessonsession.h
    lighttablemodel.cpp lighttablemodel.h
    mainwindow.cpp mainwindow.h
    matrixpanel.cpp matrixpanel.h
    operationtablemodel.cpp operationtablemodel.h
    panel.cpp panel.h
    panelexport.cpp panelexport.h
    panels.h
    pipelinemodel.cpp pipelinemodel.h
    pipelinepanel.cpp pipelinepanel.h
    pixelhistorymodel.cpp pixelhistorymodel.h
    pixelpanel.cpp pixelpanel.h
    lazyrefresh.cpp lazyrefresh.h
    polygonsortmodel.cpp polygonsortmodel.h
    polygonspanel.cpp polygonspanel.h
    polygontablemodel.cpp polygontablemodel.h
    presentationmode.cpp presentationmode.h
    rasterview.cpp rasterview.h
    recentfiles.cpp recentfiles.h
    rerunmemory.cpp rerunmemory.h
    statusreport.cpp statusreport.h
    sceneopener.cpp sceneopener.h
    sceneopening.cpp sceneopening.h
    scenepanel.cpp scenepanel.h
    settingsedit.cpp settingsedit.h
    shadingpanel.cpp shadingpanel.h
    shortcutsdialog.cpp shortcutsdialog.h
    stepcontroller.cpp stepcontroller.h
    steppingcontrols.cpp steppingcontrols.h
    viewactions.cpp viewactions.h
    viewportpanel.cpp viewportpanel.h
    comparerun.cpp comparerun.h
    compareview.cpp compareview.h
    compareactions.cpp compareactions.h
    imagecompare.cpp imagecompare.h
    imagecomparepanel.cpp imagecomparepanel.h
    ledgercompare.cpp ledgercompare.h
    windowexports.cpp windowexports.h
    windowtidy.cpp windowtidy.h
)
target_include_directories(pipestep_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pipestep_app PUBLIC pipestep_lesson Qt6::Widgets Qt6::Concurrent)
target_compile_definitions(pipestep_app PUBLIC PIPESTEP_VERSION="${PROJECT_VERSION}")

# The icon the window shows, the one the desktop menu shows when installed.
set(PIPESTEP_ICONS)
foreach(size 16 24 32 48 64 128 256)
    list(APPEND PIPESTEP_ICONS ${PROJECT_SOURCE_DIR}/data/icons/pipestep-${size}.png)
endforeach()
qt_add_resources(pipestep_app "icons" PREFIX "/icons" BASE ${PROJECT_SOURCE_DIR}/data/icons
    FILES ${PIPESTEP_ICONS})

add_executable(pipestep main.cpp)
target_link_libraries(pipestep PRIVATE pipestep_app)
