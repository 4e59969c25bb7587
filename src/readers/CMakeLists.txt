# SPDX-License-Identifier: MIT
# The readers: the COMP261 formats, OBJ, settings and lesson JSON, from bytes to a Scene, Settings
# or Lesson, or a FILE:LINE error. No Qt and no file system (the callers read the files), so the
# window, the command line and the web page read with the same code.
add_library(pipestep_readers STATIC
    comp261reader.cpp comp261reader.h
    jsontree.cpp jsontree.h
    lessontext.cpp lessontext.h
    loadcontrol.h
    objreader.cpp objreader.h
    readerror.h
    scenereader.cpp scenereader.h
    settingsreader.cpp settingsreader.h
    textlines.cpp textlines.h
)
target_include_directories(pipestep_readers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pipestep_readers PUBLIC pipestep_core PRIVATE nlohmann_json::nlohmann_json)
