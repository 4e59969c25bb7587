// SPDX-License-Identifier: MIT
#pragma once

#include "settings.h"
#include "step.h"

#include <optional>
#include <string>
#include <vector>

namespace pipestep {

// What a prompt asks for: one of the quantities of quantity.h's table.
enum class QuantityKind {
    ModelVertex,
    ScreenVertex,
    CombinedEntry,
    FitScale,
    ViewLight,
    Normal,
    NormalZ,
    UnitNormal,
    Cosine,
    Colour,
    Count,
    EdgeRow,
    PixelsInRow,
    PixelsDrawn,
    PixelsKept,
    Depth,
    Owner,
    Reflection,   // r_k . v of a polygon's light, on a shiny surface
    PixelColour,  // the colour a pixel shows at the step
    VertexNormal, // a vertex's unit normal, under Gouraud and Phong shading
    Mistake,      // which of a list of mistakes on purpose the run is made with
};

// A number or vector of the run a prompt asks for, with the fields its kind needs. Vertices
// and lights count from 1 as the lecture does (v1, v2, v3; light 1); polygons from 0 as
// everywhere else.
struct Quantity {
    QuantityKind kind = QuantityKind::ModelVertex;
    int polygon = -1;
    int vertex = 0;
    int light = 1;
    int row = 0, column = 0;
    int x = -1, y = -1;
    int scanline = -1;
    std::string status;
    std::vector<std::string> choices; // mistake: the names offered, numbered from 1
    int component = -1;               // 0, 1, 2 for x, y, z of a vector quantity; -1 for all of it
};

struct Prompt {
    std::string question; // Markdown
    Quantity quantity;
    std::vector<double> answer; // as the author worked it out: one number or a vector
    double tolerance = 0.01;    // absolute, on every component
    // Predict, then reveal: where the answer is taken, a step after the one that asks. The
    // student sees the run before it happens; once answered, the window moves on to it.
    // Without one, the answer is the asking step's own.
    std::optional<Step> reveal;
};

// An animation of a step's run for slides, from the step's "at" to `to` (pipestep-cli animate
// LESSON, the handout's animations).
struct LessonAnimation {
    Step to;
    Granularity by = Granularity::Polygon;
    int fps = 10;
    std::string view; // the viewport's view; empty: the step's own, else the image
    int line = 0;     // where "animate" is in lesson.json
};

struct LessonStep {
    int line = 0; // where it starts in lesson.json
    // Where its fields are, for messages about them.
    int atLine = 0, polygonLine = 0, pixelLine = 0, quantityLine = 0, answerLine = 0;
    int settingsLine = 0, compareLine = 0, revealLine = 0, givenLine = 0, promptLine = 0;
    Settings settings; // the lesson's, with what this step changes
    bool ownSettings = false;
    // Run A of a comparison: this step's settings with what "compare" changes. The step's own
    // run is B, the one stepped through and asked about.
    std::optional<Settings> compare;
    Step at;
    std::optional<int> polygon; // to select
    std::optional<std::pair<int, int>> pixel;
    std::string panel; // to bring forward: "pipeline", "viewport", "matrix", ...
    std::string view;  // the viewport's: "image", "depth", "scene" or "all"
    std::string text;  // Markdown
    // The text on paper, where `text` tells what to do in the window (empty: `text` serves).
    std::string handout;
    // Numbers of the run a handout prints with the step, so that a worksheet has the data its
    // question needs (in the window the panels show them).
    std::vector<Quantity> given;
    std::optional<Prompt> prompt;
    std::optional<LessonAnimation> animate;
};

// A guided walk through the lecture on one scene of its own.
struct Lesson {
    std::string folder; // absolute
    std::string title;
    std::string slide; // the lecture slide it goes with
    std::string scene; // a file in `folder`
    Settings settings;
    int settingsLine = 1; // where they are in lesson.json
    std::vector<LessonStep> steps;
};

// Reads "0.96", "(1, 2, 3)", "1 2 3" or "1,2,3" as typed into a prompt. Where the answer is
// one number (`expected` == 1), "0,83" is 0.83, as a comma-decimal keyboard writes it. Empty
// when it is not a list of numbers, or a list longer than any answer (maxAnswerNumbers).
std::vector<double> parseAnswer(const std::string& text, size_t expected = 0);
constexpr size_t maxAnswerNumbers = 16;

// Whether every component is within the tolerance.
bool answerMatches(const std::vector<double>& expected, const std::vector<double>& given,
                   double tolerance);

std::string answerText(const std::vector<double>& values);

} // namespace pipestep
