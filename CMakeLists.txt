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

find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(fmt REQUIRED)
find_package(FastFloat REQUIRED)
find_package(GIF 5 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent Test)
qt_standard_project_setup()

add_compile_options(-Wall -Wextra)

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
add_subdirectory(src/draw)
add_subdirectory(src/io)
add_subdirectory(src/lesson)
add_subdirectory(src/cli)
add_subdirectory(src/app)

include(CTest)
if(BUILD_TESTING)
    add_subdirectory(tests)
endif()
