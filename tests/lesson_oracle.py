#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The lessons' answers, worked out again by a pipeline of this file's own.

For every prompt of every lesson (lessons/NN-topic/lesson.json) the prompt's quantity is
evaluated here from the lesson's scene and settings, in double precision, by the lecture's
formulas (the z-buffer holds float32, as PipeStep's does); nothing of PipeStep's code is used
and nothing needs building. A lesson whose answer differs from this is named with its folder,
its step and both values, and the run fails.

    python3 tests/lesson_oracle.py [LESSONS_FOLDER]

Before the lessons, it checks itself: a copy of a lesson with one answer made wrong must fail,
named by folder and step.
"""
import copy
import json
import re
import math
import pathlib
import shutil
import struct
import sys
import tempfile

# ---------------------------------------------------------------- vectors and matrices


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def length(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = length(a)
    return [x / n for x in a]


def identity():
    return [[1.0 if r == c else 0.0 for c in range(4)] for r in range(4)]


def matmul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def transform_point(m, p):
    return [m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3] for r in range(3)]


def transform_direction(m, d):
    return [m[r][0] * d[0] + m[r][1] * d[1] + m[r][2] * d[2] for r in range(3)]


def rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    m = identity()
    i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]  # right-handed, about the axis
    m[i][i], m[i][j], m[j][i], m[j][j] = c, -s, s, c
    return m


def operation_matrix(op):
    kind = op["operation"]
    m = identity()
    if kind == "translate":
        for r, key in enumerate("xyz"):
            m[r][3] = op[key]
    elif kind == "scale":
        for r, key in enumerate("xyz"):
            m[r][r] = op[key]
    else:
        m = rotation(kind[-1], op["degrees"])
    return m


def float32(v):
    return struct.unpack("f", struct.pack("f", v))[0]


# ---------------------------------------------------------------- scenes


def read_scene(path):
    """COMP261 format A (light first, a polygon a line, colour last) or B (count first,
    colour first, comma separated, light last)."""
    lines = [line.strip() for line in path.read_text().splitlines() if line.strip()]
    polygons = []
    if "," not in lines[0] and len(lines[0].split()) == 1:  # format B
        for line in lines[1:1 + int(lines[0])]:
            v = [float(x) for x in line.split(",")]
            polygons.append(([v[i:i + 3] for i in range(3, len(v), 3)], v[:3]))
        light = [float(x) for x in lines[1 + int(lines[0])].split(",")]
    else:
        light = [float(x) for x in lines[0].split()]
        for line in lines[1:]:
            v = [float(x) for x in line.split()]
            polygons.append(([v[i:i + 3] for i in range(0, len(v) - 3, 3)], v[-3:]))
    return {"polygons": polygons, "lights": [{"direction": light, "intensity": [1, 1, 1]}]}


def merged(settings, change):
    """A step's settings over the lesson's: each field given replaces the one before."""
    out = copy.deepcopy(settings)
    for key, value in change.items():
        if key == "view":
            out["view"] = {**out.get("view", {}), **value}
        else:
            out[key] = value
    return out


# ---------------------------------------------------------------- the lecture's pipeline


class Run:
    def __init__(self, scene, settings):
        self.width, self.height = settings.get("size", [600, 600])
        self.mistakes = settings.get("mistakes", [])
        # Where rows and pixels are sampled: centres, or whole numbers (the comp261 convention).
        self.offset = 0.0 if settings.get("convention") == "comp261" else 0.5
        ops = identity()
        for op in settings.get("operations", []):
            ops = matmul(operation_matrix(op), ops)  # the first to act on the right
        view = settings.get("view", {})
        v = matmul(rotation("x", view.get("rotate_x_degrees", 0)),
                   rotation("y", view.get("rotate_y_degrees", 0)))
        mv = matmul(v, ops)
        viewed = [transform_point(mv, p) for poly, _ in scene["polygons"] for p in poly]
        self.fit = identity()
        if settings.get("fit", True) and viewed:
            lo = [min(p[i] for p in viewed) for i in range(2)]
            size = [max(p[i] for p in viewed) - lo[i] for i in range(2)]
            window = [self.width, self.height]
            fits = [window[i] / size[i] for i in range(2) if size[i] > 0]
            s = min(fits) if fits else 1.0
            for r in range(3):
                self.fit[r][r] = s
            for r in range(2):
                self.fit[r][3] = (window[r] - s * size[r]) / 2 - s * lo[r]
        self.combined = matmul(self.fit, mv)
        lights = settings.get("lights", scene["lights"])
        self.world_lights = [l["direction"] for l in lights]
        self.lights = [(unit(transform_direction(v, l["direction"])), l.get("intensity", [1, 1, 1]))
                       for l in lights]
        ambient = settings.get("ambient", [0.5, 0.5, 0.5])
        specular = settings.get("specular", {})
        ks, exponent = specular.get("strength", 0.0), specular.get("exponent", 20.0)
        self.flat = settings.get("shading", "flat") == "flat"
        self.model = [poly for poly, _ in scene["polygons"]]
        self.polygons = []
        for poly, reflectance in scene["polygons"]:
            screen = [transform_point(self.combined, p) for p in poly]
            a, b = sub(screen[1], screen[0]), sub(screen[2], screen[1])
            n = cross(a, b)
            xs, ys = [p[0] for p in screen], [p[1] for p in screen]
            if length(n) <= 1e-6 * length(a) * length(b):
                status = "degenerate"
            elif n[2] > 0:
                status = "culled"
            elif max(xs) <= 0 or min(xs) >= self.width or max(ys) <= 0 or min(ys) >= self.height:
                status = "clipped"
            else:
                status = "visible"
            record = {"screen": screen, "normal": n, "status": status}
            if status != "degenerate":
                record["unit"] = unit(n)
            if status == "visible":
                cosines = [dot(record["unit"], d) for d, _ in self.lights]
                lit = [ambient[c] + sum(i[c] * max(0.0, k) for (_, i), k in zip(self.lights, cosines))
                       for c in range(3)]
                record["cosines"] = cosines
                colour = [lit[c] * reflectance[c] / 255 for c in range(3)]
                if ks > 0:
                    # Phong's highlight: r = 2 (n . d) n - d, r . v = -r_z, v = (0, 0, -1).
                    n = record["unit"]
                    record["reflections"] = []
                    for (d, i), k in zip(self.lights, cosines):
                        r = [2 * k * n[j] - d[j] for j in range(3)]
                        record["reflections"].append(-r[2])
                        if k > 0:
                            colour = [colour[c] + ks * i[c] * max(0.0, -r[2]) ** exponent
                                      for c in range(3)]
                record["colour"] = [min(1.0, c) for c in colour]
                record["rows"] = self.edge_list(screen)
                record["end"] = self.end_row(screen, record["rows"])
            self.polygons.append(record)

    def edge_list(self, screen):
        """Scanline y is covered iff ymin <= y + 0.5 < ymax; an edge a -> b (a.y < b.y)
        crosses it iff a.y <= y + 0.5 < b.y, x and z linear along it."""
        rows = {}
        count = len(screen)
        for k in range(count):
            a, b = screen[k], screen[(k + 1) % count]
            if a[1] == b[1]:
                continue
            if a[1] > b[1]:
                a, b = b, a
            first = max(0, math.ceil(a[1] - self.offset))
            for y in range(first, self.height):
                centre = y + self.offset
                if centre < a[1]:
                    continue
                if centre >= b[1]:
                    break
                t = (centre - a[1]) / (b[1] - a[1])
                rows.setdefault(y, []).append((a[0] + t * (b[0] - a[0]), a[2] + t * (b[2] - a[2])))
        out = {}
        for y, crossings in rows.items():
            (xl, zl), (xr, zr) = min(crossings), max(crossings)
            out[y] = (xl, zl, xr, zr)
        return dict(sorted(out.items()))

    def end_row(self, screen, rows):
        """Under comp261 the row y = ymax, when ymax is whole, is in the edge list with the
        polygon's bottom, and not drawn; its y, or None."""
        ymax = max(v[1] for v in screen)
        if self.offset or ymax != math.floor(ymax) or not 0 <= ymax < self.height:
            return None
        bottom = sorted((v[0], v[2]) for v in screen if v[1] == ymax)
        rows[int(ymax)] = (bottom[0][0], bottom[0][1], bottom[-1][0], bottom[-1][1])
        return int(ymax)

    def span(self, row):
        """Pixel x is covered iff xL <= x + 0.5 < xR (comp261: xL <= x < xR), in the window."""
        xl, _, xr, _ = row
        first = max(0, math.ceil(xl - self.offset))
        end = min(self.width, math.ceil(xr - self.offset))
        return range(first, max(first, end))

    def zbuffer(self, at):
        """The z-buffer after the steps up to `at`, polygon by polygon in file order, row by
        row; with each polygon's passed writes counted."""
        depth = [[math.inf] * self.width for _ in range(self.height)]
        owner = [[-1] * self.width for _ in range(self.height)]
        passed = [0] * len(self.polygons)
        stage, until, scanline = at["stage"], at.get("polygon", -1), at.get("scanline", -1)
        if stage in ("input", "transform", "fit", "cull"):
            return depth, owner, passed
        for p, record in enumerate(self.polygons):
            if record["status"] != "visible":
                continue
            if stage != "image" and p == until and stage != "z-buffer":
                break  # its Shade and Edge list steps come before it draws
            for y, row in record["rows"].items():
                if stage == "z-buffer" and p == until and scanline >= 0 and y > scanline:
                    break
                if y == record.get("end"):
                    continue  # listed, not drawn
                xl, zl, xr, zr = row
                for x in self.span(row):
                    z = zl if xr == xl else zl + (x + self.offset - xl) * (zr - zl) / (xr - xl)
                    z = float32(z)
                    if z < depth[y][x]:
                        depth[y][x], owner[y][x] = z, p
                        passed[p] += 1
            if stage != "image" and p == until:
                break
        return depth, owner, passed


# ---------------------------------------------------------------- quantities


def evaluate(run, q, at):
    name = q["name"]
    record = run.polygons[q["polygon"]] if "polygon" in q else None
    if name == "mistake":  # which of the choices the run is made with, from 1
        if len(run.mistakes) != 1:
            raise ValueError(f"the run is made with {run.mistakes}, not one mistake")
        return [q["choices"].index(run.mistakes[0]) + 1]
    if name == "model-vertex":
        return run.model[q["polygon"]][q["vertex"] - 1]
    if name == "screen-vertex":
        return record["screen"][q["vertex"] - 1]
    if name == "combined-entry":
        return [run.combined[q["row"] - 1][q["column"] - 1]]
    if name == "fit-scale":
        return [run.fit[0][0]]
    if name == "view-light":
        return run.lights[q["light"] - 1][0]
    if name == "normal":
        return record["normal"]
    if name == "normal-z":
        return [record["normal"][2]]
    if name == "unit-normal":
        return record["unit"]
    if name == "count":
        return [sum(1 for r in run.polygons if r["status"] == q["status"])]
    if name == "cosine":
        return [record["cosines"][q["light"] - 1]]
    if name == "colour":
        return record["colour"]
    if name == "reflection":
        return [record["reflections"][q["light"] - 1]]
    if name == "vertex-normal":
        # The normalised sum of the unit normals of every polygon with a vertex at that place.
        if run.flat:
            raise ValueError("flat shading has no vertex normals")
        at = run.model[q["polygon"]][q["vertex"] - 1]
        total = [0.0, 0.0, 0.0]
        for p, r in enumerate(run.polygons):
            if r["status"] != "degenerate" and any(v == at for v in run.model[p]):
                total = [t + u for t, u in zip(total, r["unit"])]
        return unit(total)
    if name == "edge-row":
        return list(record["rows"][q["scanline"]])
    if name == "pixels-in-row":
        if q["scanline"] == record.get("end"):
            return [0]  # the comp261 row at ymax: listed, not drawn
        return [len(run.span(record["rows"][q["scanline"]]))]
    depth, owner, passed = run.zbuffer(at)
    if name == "pixels-drawn":
        return [passed[q["polygon"]]]
    if name == "pixels-kept":
        return [sum(row.count(q["polygon"]) for row in owner)]
    if name == "depth":
        return [depth[q["y"]][q["x"]]]
    if name == "owner":
        return [owner[q["y"]][q["x"]]]
    if name == "pixel-colour" and run.flat:  # the owner's colour, the grey background
        p = owner[q["y"]][q["x"]]
        return run.polygons[p]["colour"] if p >= 0 else [0.5, 0.5, 0.5]
    raise ValueError(f"the oracle has no quantity '{name}'")


NUMBER = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?")


def telling(value):
    """Whether a number says enough to give an answer away: three significant digits or more
    (4.9375, 0.809, 285; not 6, 0.5 or 150, which any text has)."""
    digits = f"{abs(value):.6g}".replace(".", "").lstrip("0").rstrip("0")
    return "e" not in digits and len(digits) >= 3


def lines(text):
    return text if isinstance(text, str) else "\n".join(text)


def given_away(step, answer):
    """The answer's numbers that the step's own words (its text, its handout text and its
    question) already print."""
    words = lines(step["text"]) + "\n" + lines(step.get("handout", "")) + "\n"
    printed = [float(n) for n in NUMBER.findall(words + step["prompt"]["question"])]
    return [a for a in answer if telling(a)
            and any(abs(p - a) <= max(5e-4, abs(a) * 1e-4) for p in printed)]


# What the step's pictures show (the image, the heatmap, the scene drawn): a pixel's owner,
# its depth and colour, and the pixels a polygon has drawn or kept, as far as the step.
PICTURED = ("owner", "depth", "pixel-colour", "pixels-drawn", "pixels-kept")


def pictured(run, q, at):
    """Whether the pictures at step `at` already show the quantity's value: for the pixels of
    one row, whether the row is drawn by then."""
    if q["name"] in PICTURED:
        return evaluate(run, q, at)
    if q["name"] == "pixels-in-row" and at["stage"] in ("z-buffer", "image"):
        drawn_by = at.get("polygon", math.inf) if at["stage"] == "z-buffer" else math.inf
        if q["polygon"] < drawn_by or (q["polygon"] == drawn_by
                                        and at.get("scanline", math.inf) >= q["scanline"]):
            return evaluate(run, q, at)
    return None


def check_lesson(folder):
    """Every prompt's answer against the oracle's, and not in its own step's words; a list of
    what is wrong."""
    lesson = json.loads((folder / "lesson.json").read_text())
    scene = read_scene(folder / lesson["scene"])
    base = lesson.get("settings", {})
    wrong, prompts = [], 0
    givens, answers = [], []
    for number, step in enumerate(lesson["steps"], 1):
        if "prompt" not in step:
            if step.get("given"):
                givens.append((number, Run(scene, merged(base, step.get("settings", {}))), step))
            continue
        prompts += 1
        prompt = step["prompt"]
        q = prompt["quantity"]
        run = Run(scene, merged(base, step.get("settings", {})))
        try:
            # Where the answer is taken: the step the prompt reveals, or its own.
            values = evaluate(run, q, prompt.get("reveal", step["at"]))
            if "component" in q:
                values = [values["xyz".index(q["component"])]]
            shown = pictured(run, q, step["at"])
            given = [evaluate(run, g, step["at"]) for g in step.get("given", [])]
        except (KeyError, IndexError, ValueError) as why:
            # A polygon that is not drawn has no rows, cosine or colour; a row it has not.
            wrong.append(f"{folder.name}: step {number}: the oracle has no {q['name']} here "
                         f"({type(why).__name__}: {why})")
            continue
        answer = prompt["answer"] if isinstance(prompt["answer"], list) else [prompt["answer"]]
        told = given_away(step, answer)
        if told:
            wrong.append(f"{folder.name}: step {number}: the step's own words print its answer "
                         f"({', '.join(f'{v:g}' for v in told)}): nothing is left to predict")
        tolerance = prompt.get("tolerance", 0.01)

        def same(values):
            return len(answer) == len(values) and all(
                abs(a - v) <= tolerance for a, v in zip(answer, values))
        if shown is not None and same(shown):
            wrong.append(f"{folder.name}: step {number}: its pictures already show the answer "
                         f"({q['name']}): ask before it is drawn, with \"reveal\"")
        # (A one-number answer given away as a part of a vector, or its negative, counts too.)
        if any(same(g) or (len(answer) == 1 and telling(answer[0])
                           and any(abs(abs(v) - abs(answer[0])) <= tolerance for v in g))
               for g in given):
            wrong.append(f"{folder.name}: step {number}: a number it gives is its answer")
        givens.append((number, run, step))
        answers.append((number, answer, tolerance))
        if len(answer) != len(values) or any(abs(a - v) > tolerance for a, v in zip(answer, values)):
            shown = ", ".join(f"{v:.6g}" for v in values)
            wrong.append(f"{folder.name}: step {number}: the answer {answer} is not the oracle's "
                         f"({shown}) for {q['name']} (tolerance {tolerance})")
    # A prediction is of something not yet known: no earlier step's words print its answer
    # (a vector's parts in a row, or its telling numbers), and on the same run it is not an
    # earlier question's answer, or a part of one, again. (On another run the same answer is
    # a finding: a cosine that a view rotation leaves alone. A choice's number repeats.)
    words_before = ""
    earlier = []
    for number, step in enumerate(lesson["steps"], 1):
        prompt = step.get("prompt")
        if prompt and prompt["quantity"]["name"] != "mistake":
            answer = prompt["answer"] if isinstance(prompt["answer"], list) else [prompt["answer"]]
            tolerance = prompt.get("tolerance", 0.01)
            printed = [float(n) for n in NUMBER.findall(words_before)]

            def near(p, a):
                return abs(p - a) <= max(5e-4, abs(a) * 1e-4)
            telling_parts = [a for a in answer if telling(a)]
            told = [a for a in telling_parts if any(near(p, a) for p in printed)]
            in_a_row = len(answer) > 1 and any(
                all(near(printed[i + k], a) for k, a in enumerate(answer))
                for i in range(len(printed) - len(answer) + 1))
            if in_a_row or (told and len(told) == len(telling_parts)):
                wrong.append(f"{folder.name}: step {number}: an earlier step's words print its "
                             f"answer ({', '.join(f'{v:g}' for v in answer)})")
            settings = merged(base, step.get("settings", {}))
            for asked, before, run_settings in earlier:
                if run_settings != settings:
                    continue
                whole = len(before) == len(answer) and any(telling(a) for a in answer) and all(
                    abs(a - b) <= tolerance for a, b in zip(answer, before))
                part = len(answer) == 1 and telling(answer[0]) and len(before) > 1 and any(
                    abs(answer[0] - b) <= tolerance for b in before)
                if whole or part:
                    wrong.append(f"{folder.name}: step {number}: its answer is step {asked}'s "
                                 f"again")
            earlier.append((number, answer, settings))
        words_before += lines(step["text"]) + "\n" + lines(step.get("handout", "")) + "\n"
        if prompt:
            words_before += prompt["question"] + "\n"
    # A worksheet prints every page at once: no step gives another's answer.
    for number, run, step in givens:
        for g in step.get("given", []):
            value = evaluate(run, g, step["at"])
            for asked, answer, tolerance in answers:
                if asked != number and len(answer) == len(value) and all(
                        abs(a - v) <= tolerance for a, v in zip(answer, value)):
                    wrong.append(f"{folder.name}: step {number} gives {g['name']}, the answer "
                                 f"of step {asked}")
    return wrong, prompts


def self_check(lessons):
    """A wrong answer must be caught, and named by its folder and step."""
    source = lessons / "07-edge-lists"
    with tempfile.TemporaryDirectory() as temporary:
        copied = pathlib.Path(temporary) / source.name
        shutil.copytree(source, copied)
        lesson = json.loads((copied / "lesson.json").read_text())
        number, step = next((i, s) for i, s in enumerate(lesson["steps"], 1) if "prompt" in s)
        answer = step["prompt"]["answer"]
        step["prompt"]["answer"] = [a + 1 for a in answer] if isinstance(answer, list) else answer + 1
        (copied / "lesson.json").write_text(json.dumps(lesson))
        wrong, _ = check_lesson(copied)
        expected = f"{source.name}: step {number}: "
        if len(wrong) != 1 or not wrong[0].startswith(expected):
            sys.exit(f"lesson-oracle: a wrong answer in step {number} was not caught: {wrong}")
        # An answer its own step's text prints is caught too.
        step["prompt"]["answer"] = answer
        told = next(a for a in (answer if isinstance(answer, list) else [answer]) if telling(a))
        step["text"] = [f"The answer is {told:.4f}."]
        (copied / "lesson.json").write_text(json.dumps(lesson))
        wrong, _ = check_lesson(copied)
        if len(wrong) != 1 or "print its answer" not in wrong[0]:
            sys.exit(f"lesson-oracle: an answer printed in step {number}'s text was not caught: "
                     f"{wrong}")
    # An answer an earlier step prints, and a question asked again on the same run, are
    # caught: lesson 13's second vertex normal written into the step before it is asked, and
    # its second question made the first again.
    source = lessons / "13-vertex-normals"
    with tempfile.TemporaryDirectory() as temporary:
        copied = pathlib.Path(temporary) / source.name
        shutil.copytree(source, copied)
        lesson = json.loads((copied / "lesson.json").read_text())
        asked = [(i, s) for i, s in enumerate(lesson["steps"], 1) if "prompt" in s]
        (first, _), (second, two) = asked[0], asked[1]
        before = lesson["steps"][second - 2]
        before["text"] = before["text"] + [
            "It comes out as (" + ", ".join(f"{a:g}" for a in two["prompt"]["answer"]) + ")."]
        (copied / "lesson.json").write_text(json.dumps(lesson))
        wrong, _ = check_lesson(copied)
        if not any(f"step {second}: an earlier step's words print" in w for w in wrong):
            sys.exit(f"lesson-oracle: an answer printed before step {second} was not caught: "
                     f"{wrong}")
        lesson = json.loads((source / "lesson.json").read_text())
        two = lesson["steps"][second - 1]
        two["prompt"] = json.loads(json.dumps(lesson["steps"][first - 1]["prompt"]))
        two["text"] = ["The same question again."]
        (copied / "lesson.json").write_text(json.dumps(lesson))
        wrong, _ = check_lesson(copied)
        if not any(f"step {second}: its answer is step {first}'s again" in w for w in wrong):
            sys.exit(f"lesson-oracle: step {second} asking step {first}'s question again was not "
                     f"caught: {wrong}")
    # A question asked where its picture already shows the answer is caught: lesson 8's
    # owner of a pixel, asked at the step it reveals.
    source = lessons / "08-z-buffer"
    with tempfile.TemporaryDirectory() as temporary:
        copied = pathlib.Path(temporary) / source.name
        shutil.copytree(source, copied)
        lesson = json.loads((copied / "lesson.json").read_text())
        number, step = next((i, s) for i, s in enumerate(lesson["steps"], 1)
                            if s.get("prompt", {}).get("quantity", {}).get("name") == "owner")
        step["at"] = step["prompt"].pop("reveal")
        (copied / "lesson.json").write_text(json.dumps(lesson))
        wrong, _ = check_lesson(copied)
        if len(wrong) != 1 or "pictures already show" not in wrong[0]:
            sys.exit(f"lesson-oracle: an answer step {number}'s picture shows was not caught: "
                     f"{wrong}")


def main():
    here = pathlib.Path(__file__).resolve().parent
    lessons = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else here.parent / "lessons"
    self_check(lessons)
    failures, total = [], 0
    folders = sorted(p for p in lessons.iterdir() if (p / "lesson.json").is_file())
    for folder in folders:
        wrong, prompts = check_lesson(folder)
        failures += wrong
        total += prompts
    for line in failures:
        print(line, file=sys.stderr)
    print(f"lesson-oracle: {total} prompts in {len(folders)} lessons, {len(failures)} wrong")
    sys.exit(1 if failures or not total else 0)


if __name__ == "__main__":
    main()
