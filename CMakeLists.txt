# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.21)
project(PipeStep VERSION 0.1.0 DESCRIPTION "A step-through debugger for the z-buffer pipeline"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The web page's build (emcmake cmake, ./build.sh web): core and the readers compiled to
# WebAssembly, and the page around them; nothing of Qt.
if(EMSCRIPTEN)
    add_compile_options(-Wall -Wextra -Werror)
    include(cmake/WebLibraries.cmake)
    add_subdirectory(src/core)
    add_subdirectory(src/readers)
    add_subdirectory(web)
    return()
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(FastFloat REQUIRED)
find_package(GIF 5 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent Test)
qt_standard_project_setup()

add_compile_options(-Wall -Wextra)
# ./build.sh (the test command, and so CI) builds with every warning an error; a build elsewhere,
# with another compiler's new warnings, need not.
option(PIPESTEP_WERROR "Treat compiler warnings as errors" OFF)
if(PIPESTEP_WERROR)
    add_compile_options(-Werror)
endif()

# The suite proves memory safety: everything built with AddressSanitizer (leaks included) and
# UndefinedBehaviorSanitizer, the first finding fatal. ./build.sh sanitize builds and tests it.
option(PIPESTEP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PIPESTEP_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
        -fno-omit-frame-pointer -O1)
    add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets (tests/fuzz), clang only: everything instrumented for coverage and built with
# AddressSanitizer and UndefinedBehaviorSanitizer. Configure with CXX=clang++-14.
option(PIPESTEP_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(PIPESTEP_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "PIPESTEP_FUZZ needs clang: CXX=clang++-14 cmake ...")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
        -fno-omit-frame-pointer -g)
    add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src/core)
add_subdirectory(src/readers)
add_subdirectory(src/draw)
add_subdirectory(src/io)
add_subdirectory(src/lesson)
add_subdirectory(src/cli)
add_subdirectory(src/app)

# The lessons that come with PipeStep sit beside the programs, in ../share/pipestep/lessons, as
# installed; in the build folder that is a link to the sources' lessons/ (for src/app and
# src/cli, and for tests/), so the programs find them the same way wherever they run.
foreach(place src/share/pipestep share/pipestep)
    file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${place})
    if(NOT EXISTS ${CMAKE_BINARY_DIR}/${place}/lessons)
        file(CREATE_LINK ${PROJECT_SOURCE_DIR}/lessons ${CMAKE_BINARY_DIR}/${place}/lessons
            SYMBOLIC)
    endif()
endforeach()

include(GNUInstallDirs)
# The documentation goes where the package's name says (share/doc/pipestep), as Debian has it.
set(PIPESTEP_DOCDIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/pipestep)
install(TARGETS pipestep pipestep-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY lessons/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pipestep/lessons)
install(FILES data/pipestep.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES data/org.pipestep.PipeStep.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES data/icons/pipestep.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 16 24 32 48 64 128 256)
    install(FILES data/icons/pipestep-${size}.png
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
        RENAME pipestep.png)
endforeach()
install(FILES data/pipestep.1 data/pipestep-cli.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES README.md LICENSE data/copyright DESTINATION ${PIPESTEP_DOCDIR})
install(DIRECTORY docs/screenshots DESTINATION ${PIPESTEP_DOCDIR}/docs) # as README.md links them

# cpack -G DEB in the build folder: pipestep_VERSION_ARCH.deb, its dependencies worked out from
# the programs (dpkg-shlibdeps), and the font the pictures' text is drawn in.
set(CPACK_PACKAGE_NAME pipestep)
set(CPACK_PACKAGE_VENDOR "The PipeStep authors")
set(CPACK_PACKAGE_CONTACT "The PipeStep authors <authors@pipestep.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "step-through debugger for the z-buffer rendering pipeline, for teaching")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "PipeStep runs the z-buffer rendering pipeline of a university lecture on 3D
graphics one step at a time: transforms, the view rotation, fitting to the
window, removing polygons that face away, flat Lambert shading, edge lists,
the z-buffer and the image, then Gouraud and Phong shading. Every number is
shown as the lecture writes it, for students to check by hand.

It comes with 14 lessons that ask students to predict the next number, writes
handouts and worksheets (HTML and PDF), compares runs and a student's own
renderer's image with the lecture's, and exports snapshots and animated GIFs
for slides. It installs the window (pipestep), a command-line tool for
scripts and marking (pipestep-cli), the lessons and their manual pages.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION education)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
include(CPack)

include(CTest)
if(BUILD_TESTING)
    add_subdirectory(tests)
endif()
