# SPDX-License-Identifier: MIT
# pipestep-cli: the headless tool, for scripts, slides and marking.
add_executable(pipestep-cli
    animatecommand.cpp
    benchcommand.cpp
    checkcommand.cpp
    commands.h
    explaincommand.cpp
    diffcommand.cpp
    lessoncommand.cpp
    main.cpp
    rendercommand.cpp
    settingsoptions.cpp settingsoptions.h
)
target_link_libraries(pipestep-cli PRIVATE pipestep_lesson Qt6::Gui)
target_compile_definitions(pipestep-cli PRIVATE PIPESTEP_VERSION="${PROJECT_VERSION}")
