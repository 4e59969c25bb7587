// SPDX-License-Identifier: MIT
// fuzz_student: any bytes as the three number files of a student's folder pipestep-cli diff
// reads, in turn polygons.csv, edges.csv and depth.npy, cut apart at "\n--8<--\n" (a file not
// given is missing), each compared stage by stage with a run of lesson 7's pair of triangles.
// Nothing may crash, hang or read out of bounds, and a refusal says why.
#include "pipeline.h"
#include "stagereport.h"

#include <cstdint>
#include <cstdlib>

namespace {
// Lesson 7's pair in a 12 x 10 window, unfitted: made once, as the lecture's side.
const pipestep::Trace& lecture()
{
    static const std::shared_ptr<const pipestep::Trace> trace = [] {
        auto scene = std::make_shared<pipestep::Scene>();
        scene->addPolygon({{1, 1, 1}, {1, 9, 1}, {10, 9, 10}}, {230, 120, 40});
        scene->addPolygon({{1, 1, 1}, {10, 9, 10}, {11, 1, 11}}, {60, 140, 230});
        scene->lights.push_back(pipestep::Light{});
        pipestep::Settings settings;
        settings.width = 12;
        settings.height = 10;
        settings.fit = false;
        return pipestep::run(scene, settings);
    }();
    return *trace;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QList<QByteArray> files;
    const QByteArray cut("\n--8<--\n");
    for (qsizetype from = 0; from <= bytes.size() && files.size() < 3;) {
        const qsizetype at = bytes.indexOf(cut, from);
        files << bytes.mid(from, at < 0 ? -1 : at - from);
        if (at < 0)
            break;
        from = at + cut.size();
    }
    pipestep::StudentFiles theirs;
    QString error;
    auto refused = [&](bool read) {
        if (!read && error.isEmpty())
            std::abort(); // a refusal says why
        return !read;
    };
    if (files.size() > 0 && refused(pipestep::parseStudentTable("polygons.csv", files[0],
                                                                theirs.polygons.emplace(), error)))
        return 0;
    if (files.size() > 1 &&
        refused(pipestep::parseStudentTable("edges.csv", files[1], theirs.edges.emplace(), error)))
        return 0;
    if (files.size() > 2 &&
        refused(pipestep::parseStudentDepth("depth.npy", files[2], theirs.depth.emplace(), error)))
        return 0;
    const pipestep::StageReport report = pipestep::compareStages(lecture(), theirs);
    for (const pipestep::StageFinding& stage : report.stages)
        if (stage.differing > stage.checked)
            std::abort();
        else
            pipestep::stageLine(stage);
    pipestep::firstStageLine(report);
    return 0;
}
