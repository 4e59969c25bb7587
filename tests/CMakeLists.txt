# SPDX-License-Identifier: MIT
# What every test runs with: no display, and under the sanitizers their options (leaks
# suppressed only inside Qt and the system libraries, each with its reason, in the file).
# A home of their own in the build tree, so a run leaves nothing in the user's (the file
# dialogs keep their history in ~/.config/QtProject.conf).
set(PIPESTEP_TEST_HOME "${CMAKE_CURRENT_BINARY_DIR}/home")
file(MAKE_DIRECTORY "${PIPESTEP_TEST_HOME}")
set(PIPESTEP_TEST_ENVIRONMENT "QT_QPA_PLATFORM=offscreen" "HOME=${PIPESTEP_TEST_HOME}"
    "XDG_CONFIG_HOME=${PIPESTEP_TEST_HOME}/.config" "XDG_CACHE_HOME=${PIPESTEP_TEST_HOME}/.cache"
    "XDG_DATA_HOME=${PIPESTEP_TEST_HOME}/.local/share" "PIPESTEP_TEST_HOME=${PIPESTEP_TEST_HOME}")
if(PIPESTEP_SANITIZE)
    list(APPEND PIPESTEP_TEST_ENVIRONMENT
        "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1"
        "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0"
        "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# One test executable per tst_<unit>.cpp, linking only what it tests.
function(pipestep_test name)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    add_executable(tst_${name} tst_${name}.cpp)
    target_link_libraries(tst_${name} PRIVATE Qt6::Test ${ARG_LIBS})
    target_compile_definitions(tst_${name} PRIVATE
        PIPESTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        PIPESTEP_COURSE_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/data/scenes")
    add_test(NAME ${name} COMMAND tst_${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${PIPESTEP_TEST_ENVIRONMENT}")
endfunction()

# The lessons' answers against a pipeline of the test's own: Python, nothing built needed.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME lesson-oracle
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/lesson_oracle.py
            ${PROJECT_SOURCE_DIR}/lessons)

# Students' renderers (tests/students/renderer.py, the course's convention, correct and with
# bugs) given to pipestep-cli diff --diagnose: a correct one is told nothing, 9 in 10 bugs are
# named so that the named mistakes draw the picture, the others told nothing known draws them.
# About two and a half minutes: in the release build only, not again under the sanitizers.
add_test(NAME student-renderers
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/students/check.py
            $<TARGET_FILE:pipestep-cli> ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes
            ${CMAKE_CURRENT_BINARY_DIR}/students)
set_tests_properties(student-renderers PROPERTIES ENVIRONMENT "${PIPESTEP_TEST_ENVIRONMENT}"
    TIMEOUT 1200)
if(PIPESTEP_SANITIZE)
    set_property(TEST student-renderers PROPERTY DISABLED TRUE)
endif()

# A COMP261 student's Java renderer writing its own numbers with docs/java/PipeStepFiles.java
# (tests/students/java: the assignment's methods, correct and with two bugs), checked stage by
# stage by pipestep-cli diff SNAPSHOT FOLDER. Needs Debian's JDK (build.sh installs it).
find_program(JAVAC javac)
if(JAVAC)
    add_test(NAME student-stages
        COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/students/stages.py
                $<TARGET_FILE:pipestep-cli> ${PROJECT_SOURCE_DIR}
                ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes ${CMAKE_CURRENT_BINARY_DIR}/stages)
    set_tests_properties(student-stages PROPERTIES ENVIRONMENT "${PIPESTEP_TEST_ENVIRONMENT}"
        TIMEOUT 600)
else()
    message(WARNING "javac not found: the student-stages test is left out (apt install "
                    "default-jdk-headless)")
endif()

pipestep_test(transforms LIBS pipestep_core)
pipestep_test(cull LIBS pipestep_core)
pipestep_test(shading LIBS pipestep_core)
pipestep_test(edgelist LIBS pipestep_core)
pipestep_test(zbuffer LIBS pipestep_core)
pipestep_test(mistakes LIBS pipestep_core)
pipestep_test(answerguard LIBS pipestep_core)
pipestep_test(convention LIBS pipestep_io Qt6::Gui)
pipestep_test(writelog LIBS pipestep_core)
pipestep_test(properties LIBS pipestep_core)
pipestep_test(cursor LIBS pipestep_core)
pipestep_test(pipeline LIBS pipestep_core)
pipestep_test(sceneloader LIBS pipestep_io)
pipestep_test(coursescenes LIBS pipestep_io)
pipestep_test(specular LIBS pipestep_io)
pipestep_test(precision LIBS pipestep_io)
pipestep_test(writers LIBS pipestep_io Qt6::Gui)
pipestep_test(handoutpages LIBS pipestep_lesson Qt6::Gui)
pipestep_test(folderupdate LIBS pipestep_io)
pipestep_test(imagecomparison LIBS pipestep_io Qt6::Gui)
pipestep_test(animation LIBS pipestep_io Qt6::Gui)
# pipestep-cli end to end, in three parts that share clitest.cpp.
foreach(name cli clifailures clifiles clilesson clidiff clianimate)
    pipestep_test(${name})
    target_sources(tst_${name} PRIVATE clitest.cpp clitest.h)
    target_compile_definitions(tst_${name} PRIVATE PIPESTEP_CLI="$<TARGET_FILE:pipestep-cli>")
    add_dependencies(tst_${name} pipestep-cli)
    target_link_libraries(tst_${name} PRIVATE Qt6::Gui)
endforeach()

pipestep_test(tablemodels LIBS pipestep_app)

# The window, driven as a user drives it, in six parts that share windowtest.cpp.
foreach(name mainwindow stepping windowruns presentation lessonwindow lessonexports compare)
    pipestep_test(${name} LIBS pipestep_app)
    target_sources(tst_${name} PRIVATE windowtest.cpp windowtest.h)
endforeach()
# The window's diagnosis of an image against pipestep-cli diff's of the same.
target_sources(tst_compare PRIVATE clitest.cpp clitest.h)
target_compile_definitions(tst_compare PRIVATE PIPESTEP_CLI="$<TARGET_FILE:pipestep-cli>")
add_dependencies(tst_compare pipestep-cli)
# The walks over every shipped prompt and every way to move check the lessons' rules, not
# memory: the release build runs them, the sanitizers' build only the rest of the file.
if(PIPESTEP_SANITIZE)
    set_property(TEST lessonexports PROPERTY DISABLED TRUE)
    add_test(NAME lessonexports-keys COMMAND tst_lessonexports showTheAnswerLetsTheRunGoOn
        theWindowsKeysWorkFromTheAnswerField aLessonOpenedAtStartTakesTheAnswerAtOnce)
    set_tests_properties(lessonexports-keys PROPERTIES ENVIRONMENT "${PIPESTEP_TEST_ENVIRONMENT}")
endif()
# The window on a screen of twice the density: the viewport drawn at its device pixels.
add_test(NAME mainwindow-scale-2 COMMAND tst_mainwindow theViewportIsSharpOnADenseScreen)
set_tests_properties(mainwindow-scale-2 PROPERTIES ENVIRONMENT
    "${PIPESTEP_TEST_ENVIRONMENT};QT_SCALE_FACTOR=2")
# The window on a 1280 x 720 projector, the screen the classroom has.
add_test(NAME mainwindow-projector COMMAND tst_presentation onAProjector)
set_tests_properties(mainwindow-projector PROPERTIES ENVIRONMENT
    "${PIPESTEP_TEST_ENVIRONMENT};QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/projector.json;PIPESTEP_PROJECTOR_TEST=1")

pipestep_test(lessons LIBS pipestep_lesson Qt6::Gui)

# The window's own options: a trace limit it cannot read stops it before any window opens.
add_test(NAME app-bad-trace-limit COMMAND pipestep --trace-limit 12x)
set_tests_properties(app-bad-trace-limit PROPERTIES ENVIRONMENT "${PIPESTEP_TEST_ENVIRONMENT}"
    PASS_REGULAR_EXPRESSION "pipestep: error: --trace-limit must be a whole number of MB, 1 or more, got '12x'")

# What a student reads does not depend on the locale: the CLI, the lessons and the window again
# under a comma-decimal one (./build.sh test generates it). Each checks that it took effect.
foreach(name cli clifailures clilesson clidiff clianimate lessons mainwindow stepping windowruns
             presentation lessonwindow compare)
    add_test(NAME ${name}-de_DE COMMAND tst_${name})
    set_tests_properties(${name}-de_DE PROPERTIES ENVIRONMENT
        "${PIPESTEP_TEST_ENVIRONMENT};LC_ALL=de_DE.UTF-8;PIPESTEP_EXPECT_LOCALE=de_DE")
endforeach()
add_subdirectory(fuzz)
add_subdirectory(bench)

# What a package installs: its desktop entry, AppStream metainfo and manual pages, checked by
# the tools the distributions check them with, where the machine has them; every source file
# with its licence line.
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
if(DESKTOP_FILE_VALIDATE)
    add_test(NAME desktop-entry COMMAND ${DESKTOP_FILE_VALIDATE}
        ${PROJECT_SOURCE_DIR}/data/pipestep.desktop)
endif()
find_program(APPSTREAMCLI appstreamcli)
if(APPSTREAMCLI)
    add_test(NAME appstream-metainfo COMMAND ${APPSTREAMCLI} validate --no-net
        ${PROJECT_SOURCE_DIR}/data/org.pipestep.PipeStep.metainfo.xml)
endif()
find_program(MAN man)
if(MAN)
    foreach(page pipestep pipestep-cli)
        add_test(NAME man-${page} COMMAND sh -c
            "MANWIDTH=80 MANPAGER=cat \"$0\" --warnings -l \"$1\" 2>&1 >/dev/null | (! grep .)"
            ${MAN} ${PROJECT_SOURCE_DIR}/data/${page}.1)
    endforeach()
endif()
add_test(NAME spdx-lines COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check-spdx.py)
# The programs' own conventions: --help and --version, and a shipped lesson found by its name.
add_test(NAME app-version COMMAND pipestep --version)
set_tests_properties(app-version PROPERTIES ENVIRONMENT "${PIPESTEP_TEST_ENVIRONMENT}"
    PASS_REGULAR_EXPRESSION "PipeStep ${PROJECT_VERSION}")
add_test(NAME app-opens-a-shipped-lesson COMMAND pipestep --lesson 05-hidden-polygons
    --quit-after-load)
set_tests_properties(app-opens-a-shipped-lesson PROPERTIES ENVIRONMENT
    "${PIPESTEP_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "pipestep: opened ")
add_test(NAME app-refuses-a-missing-lesson COMMAND pipestep --lesson no-such-lesson
    --quit-after-load)
set_tests_properties(app-refuses-a-missing-lesson PROPERTIES ENVIRONMENT
    "${PIPESTEP_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION
    "pipestep: error: --lesson: 'no-such-lesson' is neither a lesson folder nor the name of a lesson that comes with PipeStep: 01-homogeneous-coordinates, 02-")
# A bad file large enough to be read in the background (8 MB and more): waited for, refused,
# exit 2.
add_test(NAME app-waits-for-a-large-bad-file COMMAND sh -c
    "head -c 9000000 /dev/zero | tr '\\0' '1' > \"$1\" && \"$0\" --quit-after-load \"$1\"; echo exit=$?"
    $<TARGET_FILE:pipestep> ${CMAKE_CURRENT_BINARY_DIR}/large-bad-scene.txt)
set_tests_properties(app-waits-for-a-large-bad-file PROPERTIES ENVIRONMENT
    "${PIPESTEP_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION
    "large-bad-scene.txt:1: error: the line is 9000000 characters long[^=]*exit=2")
add_test(NAME cli-checks-a-shipped-lesson COMMAND pipestep-cli check 05-hidden-polygons)
set_tests_properties(cli-checks-a-shipped-lesson PROPERTIES ENVIRONMENT
    "${PIPESTEP_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "lesson \"")

# Installed anywhere, with a prefix or staged under DESTDIR, the programs find the installed
# lessons beside them, not the build's.
add_test(NAME install-prefix COMMAND sh -c
    "rm -rf \"$0\" && \"$2\" --install \"$1\" --prefix \"$0\" >/dev/null && env -u PIPESTEP_LESSONS \"$0/bin/pipestep-cli\" check 05-hidden-polygons | grep -F \"$0/share/pipestep/lessons/05-hidden-polygons/lesson.json: lesson\""
    ${CMAKE_CURRENT_BINARY_DIR}/installed ${CMAKE_BINARY_DIR} ${CMAKE_COMMAND})
add_test(NAME install-destdir COMMAND sh -c
    "rm -rf \"$0\" && DESTDIR=\"$0\" \"$2\" --install \"$1\" >/dev/null && env -u PIPESTEP_LESSONS \"$0$3/bin/pipestep-cli\" check 05-hidden-polygons | grep -F \"$0$3/share/pipestep/lessons/05-hidden-polygons/lesson.json: lesson\""
    ${CMAKE_CURRENT_BINARY_DIR}/staged ${CMAKE_BINARY_DIR} ${CMAKE_COMMAND} ${CMAKE_INSTALL_PREFIX})
set_tests_properties(install-prefix install-destdir PROPERTIES ENVIRONMENT
    "${PIPESTEP_TEST_ENVIRONMENT}")


# The web build's check program, built natively: tools/check-web-core.sh compares what the two
# print for every course scene, number for number.
add_executable(webcheck_native ${PROJECT_SOURCE_DIR}/web/webcheck.cpp)
target_link_libraries(webcheck_native PRIVATE pipestep_readers pipestep_core)
