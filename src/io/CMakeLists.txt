# SPDX-License-Identifier: MIT
# Files in and out: the scene and lesson readers and the export writers. QtCore and QtGui,
# no widgets.
add_library(pipestep_io STATIC
    animation.cpp animation.h
    exportjson.cpp exportjson.h
    exporttables.cpp exporttables.h
    folderjournal.cpp folderjournal.h
    folderupdate.cpp folderupdate.h
    gifencoder.cpp gifencoder.h
    gifpalette.cpp gifpalette.h
    imagecomparison.cpp imagecomparison.h
    comparisonfiles.cpp comparisonfiles.h
    diagnosis.cpp diagnosis.h
    npy.cpp npy.h
    outputnames.cpp outputnames.h
    pathkind.cpp pathkind.h
    pngfile.cpp pngfile.h
    snapshot.cpp snapshot.h
    snapshotdiff.cpp snapshotdiff.h
    stagereport.cpp stagereport.h
    studentfiles.cpp studentfiles.h
    stopsignals.cpp stopsignals.h
    lessonreader.cpp lessonreader.h
    loaderror.cpp loaderror.h
    regularfile.cpp regularfile.h
    runlimits.cpp runlimits.h
    settingsjson.cpp settingsjson.h
    shippedlessons.cpp shippedlessons.h
    sceneloader.cpp sceneloader.h
    wholefile.cpp wholefile.h
    writepieces.h
)
target_include_directories(pipestep_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pipestep_io PUBLIC pipestep_core pipestep_readers pipestep_draw Qt6::Core
    Qt6::Gui PRIVATE GIF::GIF)
