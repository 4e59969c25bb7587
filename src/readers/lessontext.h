// SPDX-License-Identifier: MIT
#pragma once

#include "lesson.h"
#include "readerror.h"

#include <functional>
#include <string>
#include <string_view>

namespace pipestep {

// What a lesson's words may be at most, so that a page shows them and a file of megabytes of
// one title is refused with its line rather than laid out for minutes.
struct LessonLimits {
    static constexpr size_t title = 200;     // characters of the title, and of the slide
    static constexpr size_t sceneName = 255; // a file's name
    static constexpr size_t text = 8000;     // a step's text, and its handout
    static constexpr size_t question = 4000; // a prompt's question
    static constexpr size_t steps = 1000;    // steps of a lesson
    static constexpr size_t given = 32;      // numbers a step gives
    static constexpr size_t choices = 16;    // a question's choices
};

// What the file system says of the scene a lesson names (a plain name inside its folder by
// then): what is wrong ("is not in the lesson's folder"), or "" when it is there.
using LessonSceneCheck = std::function<std::string(const std::string& scene)>;

// Reads a lesson from its lesson.json text: its shape (the JSON, the fields and their types,
// stage and quantity names, that the scene is a plain name of a file beside it, every text
// within LessonLimits). `sceneCheck` asks the file system about the scene, in its turn; what
// needs a run is checked by loadLesson. On failure `lesson` is left as it was and `error` (its
// file as given) has the line and what is wrong.
bool readLessonText(std::string_view text, const std::string& file,
                    const LessonSceneCheck& sceneCheck, Lesson& lesson, ReadError& error);

} // namespace pipestep
