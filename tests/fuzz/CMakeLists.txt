# SPDX-License-Identifier: MIT
# Fuzz targets: fuzz_scene (every scene reader, from bytes), fuzz_lesson (lesson.json and its
# checks), fuzz_pipeline (a fuzzed scene run traced, a Cursor moved and asked everything) and
# fuzz_snapshot (the snapshot files pipestep-cli diff reads) and fuzz_folder (a folder's update and
# its read as a snapshot, on a small file system of the fuzzer's making) and fuzz_student (a
# student's polygons.csv, edges.csv and depth.npy, compared stage by stage).
# With PIPESTEP_FUZZ=ON (clang) they are libFuzzer programs; in every build, fuzz-replay-*
# tests feed each corpus file through the same entry point.
set(PIPESTEP_FUZZ_TARGETS scene lesson pipeline snapshot folder student)
set(PIPESTEP_FUZZ_LIBS_scene pipestep_readers)
set(PIPESTEP_FUZZ_LIBS_lesson pipestep_lesson)
set(PIPESTEP_FUZZ_LIBS_pipeline pipestep_core)
set(PIPESTEP_FUZZ_LIBS_snapshot pipestep_io)
set(PIPESTEP_FUZZ_LIBS_folder pipestep_io)
set(PIPESTEP_FUZZ_LIBS_student pipestep_io)

foreach(target ${PIPESTEP_FUZZ_TARGETS})
    add_executable(fuzz_replay_${target} replay.cpp fuzz_${target}.cpp)
    target_link_libraries(fuzz_replay_${target} PRIVATE ${PIPESTEP_FUZZ_LIBS_${target}} Qt6::Core)
    add_test(NAME fuzz-replay-${target}
        COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz-replay-${target} PROPERTIES ENVIRONMENT "${PIPESTEP_TEST_ENVIRONMENT}")
    if(PIPESTEP_FUZZ)
        add_executable(fuzz_${target} fuzz_${target}.cpp)
        target_link_libraries(fuzz_${target} PRIVATE ${PIPESTEP_FUZZ_LIBS_${target}} Qt6::Core)
        target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    endif()
endforeach()
