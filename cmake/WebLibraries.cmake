# SPDX-License-Identifier: MIT
# The header-only libraries core and the readers use, for the web build: Debian installs them in
# /usr/include, which the WebAssembly compiler must not search whole (its C library is its own),
# so each is linked into an include folder of the build and given the target name its package
# gives it natively.
set(PIPESTEP_WEB_INCLUDE ${CMAKE_BINARY_DIR}/web-include)
file(MAKE_DIRECTORY ${PIPESTEP_WEB_INCLUDE})
foreach(library glm fmt fast_float nlohmann)
    if(NOT EXISTS /usr/include/${library})
        message(FATAL_ERROR "/usr/include/${library} is missing: ./build.sh web installs it")
    endif()
    if(NOT EXISTS ${PIPESTEP_WEB_INCLUDE}/${library})
        file(CREATE_LINK /usr/include/${library} ${PIPESTEP_WEB_INCLUDE}/${library} SYMBOLIC)
    endif()
endforeach()
foreach(target glm::glm fmt::fmt-header-only FastFloat::fast_float nlohmann_json::nlohmann_json)
    add_library(${target} INTERFACE IMPORTED)
    target_include_directories(${target} SYSTEM INTERFACE ${PIPESTEP_WEB_INCLUDE})
endforeach()
target_compile_definitions(fmt::fmt-header-only INTERFACE FMT_HEADER_ONLY)
