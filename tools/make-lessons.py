#!/usr/bin/env python3
"""Writes lessons/NN-topic/: each lesson's scene (the course's format A) and its lesson.json.

The answers to the prompts are worked out here, from the lecture's formulas, by a small
pipeline of this script's own (Python, double precision) that shares nothing with PipeStep's
code; `pipestep-cli check lessons/*` and the tests then hold PipeStep's Trace to them.
Every polygon is wound anticlockwise as seen from outside, so n = (v2 - v1) x (v3 - v2) is
the outward normal and a face towards the viewer has n.z < 0.
"""
import json
import math
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent / "lessons"

# ---------------------------------------------------------------- vectors and matrices


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def scale(a, s):
    return [x * s for x in a]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def length(a):
    return math.sqrt(dot(a, a))


def unit(a):
    return scale(a, 1 / length(a))


def matmul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def apply(m, p):
    return [m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3] for r in range(3)]


def identity():
    return [[1.0 if r == c else 0.0 for c in range(4)] for r in range(4)]


def translation(d):
    m = identity()
    for r in range(3):
        m[r][3] = d[r]
    return m


def scaling(s):
    m = identity()
    for r in range(3):
        m[r][r] = s[r]
    return m


def rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    m = identity()
    if axis == "x":
        m[1][1], m[1][2], m[2][1], m[2][2] = c, -s, s, c
    elif axis == "y":
        m[0][0], m[0][2], m[2][0], m[2][2] = c, s, -s, c
    else:
        m[0][0], m[0][1], m[1][0], m[1][1] = c, -s, s, c
    return m


# ---------------------------------------------------------------- the lecture's pipeline


def operation_matrix(op):
    kind = op["operation"]
    if kind == "translate":
        return translation([op["x"], op["y"], op["z"]])
    if kind == "scale":
        return scaling([op["x"], op["y"], op["z"]])
    return rotation(kind[-1], op["degrees"])


def run(scene, settings):
    """Stages 1 to 4a, and a brute-force z-buffer, for the answers."""
    width, height = settings.get("size", [600, 600])
    ops = identity()
    for op in settings.get("operations", []):
        ops = matmul(operation_matrix(op), ops)
    view = settings.get("view", {})
    v = matmul(rotation("x", view.get("rotate_x_degrees", 0)),
               rotation("y", view.get("rotate_y_degrees", 0)))
    mv = matmul(v, ops)
    viewed = [[apply(mv, p) for p in poly] for poly, _ in scene["polygons"]]
    f = identity()
    xs = [p[0] for poly in viewed for p in poly]
    ys = [p[1] for poly in viewed for p in poly]
    w, h = max(xs) - min(xs), max(ys) - min(ys)
    if settings.get("fit", True):
        s = min(width / w, height / h)
        f = scaling([s, s, s])
        f[0][3] = (width - s * w) / 2 - s * min(xs)
        f[1][3] = (height - s * h) / 2 - s * min(ys)
    m = matmul(f, mv)
    lights = [(unit(apply_direction(v, l["direction"])), l.get("intensity", [1, 1, 1]))
              for l in settings.get("lights", scene["lights"])]
    ambient = settings.get("ambient", [0.5, 0.5, 0.5])
    out = {"combined": m, "fit": f, "width": width, "height": height, "lights": lights,
           "box": (w, h), "polygons": []}
    for (poly, reflectance) in scene["polygons"]:
        screen = [apply(m, p) for p in poly]
        a, b = sub(screen[1], screen[0]), sub(screen[2], screen[1])
        n = cross(a, b)
        if length(n) <= 1e-6 * length(a) * length(b):
            status = "degenerate"
        elif n[2] > 0:
            status = "culled"
        elif (max(p[0] for p in screen) <= 0 or min(p[0] for p in screen) >= width or
              max(p[1] for p in screen) <= 0 or min(p[1] for p in screen) >= height):
            status = "clipped"
        else:
            status = "visible"
        record = {"screen": screen, "normal": n, "status": status}
        if status != "degenerate":
            record["unit"] = unit(n)
        if status == "visible":
            cosines = [dot(record["unit"], d) for d, _ in lights]
            light = [ambient[c] + sum(i[c] * max(0, k) for (_, i), k in zip(lights, cosines))
                     for c in range(3)]
            record["cosines"] = cosines
            record["colour"] = [min(1, light[c] * reflectance[c] / 255) for c in range(3)]
        out["polygons"].append(record)
    return out


def apply_direction(m, d):
    return [m[r][0] * d[0] + m[r][1] * d[1] + m[r][2] * d[2] for r in range(3)]


def covers(screen, px, py):
    """Whether the pixel centre (px, py) is inside a convex polygon facing the viewer."""
    n = len(screen)
    for k in range(n):
        a, b = screen[k], screen[(k + 1) % n]
        if (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]) > 0:
            return False
    return True


def depth_at(screen, px, py):
    v0, v1, v2 = screen[0], screen[1], screen[2]
    n = cross(sub(v1, v0), sub(v2, v1))
    return v0[2] - (n[0] * (px - v0[0]) + n[1] * (py - v0[1])) / n[2]


# ---------------------------------------------------------------- scenes


def outward(polygon, centre):
    n = cross(sub(polygon[1], polygon[0]), sub(polygon[2], polygon[1]))
    middle = [sum(v[i] for v in polygon) / len(polygon) for i in range(3)]
    return polygon if dot(n, sub(middle, centre)) > 0 else list(reversed(polygon))


def turn(p, yaw, pitch):
    return apply(matmul(rotation("x", pitch), rotation("y", yaw)), p)


def box(centre, size, yaw, pitch, colour):
    hx, hy, hz = (s / 2 for s in size)
    corners = [[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    corners = [add(turn(c, yaw, pitch), centre) for c in corners]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    out = []
    for a, b, c, d in faces:
        for t in ((a, b, c), (a, c, d)):
            out.append((outward([corners[i] for i in t], centre), colour))
    return out


def facet(centre, normal, size, colour):
    """A triangle around `centre` in the plane with this normal, wound to face along it."""
    n = unit(normal)
    u = unit(cross(n, [0, 1, 0]) if abs(n[1]) < 0.9 else cross(n, [1, 0, 0]))
    w = cross(n, u)
    corners = [add(centre, add(scale(u, size * math.cos(t)), scale(w, size * math.sin(t))))
               for t in (math.radians(90), math.radians(210), math.radians(330))]
    inside = sub(centre, n)
    return (outward(corners, inside), colour)


def number(v):
    text = f"{v:.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def write_scene(folder, name, light, polygons):
    lines = [" ".join(number(v) for v in light)]
    for polygon, colour in polygons:
        lines.append(" ".join([number(v) for vertex in polygon for v in vertex] +
                              [str(c) for c in colour]))
    (folder / name).write_text("\n".join(lines) + "\n")
    # What PipeStep reads back: the rounded coordinates.
    read = []
    for line in lines[1:]:
        values = [float(x) for x in line.split()]
        vertices = [values[i:i + 3] for i in range(0, len(values) - 3, 3)]
        read.append((vertices, values[-3:]))
    return {"polygons": read, "lights": [{"direction": light}]}


def rounded(values, digits=4):
    if isinstance(values, list):
        return [round(v, digits) + 0.0 for v in values]
    return round(values, digits) + 0.0


def write_lesson(folder, lesson):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "lesson.json").write_text(json.dumps(lesson, indent=2, ensure_ascii=False) + "\n")
    print(f"wrote {folder.relative_to(ROOT.parent)}: {len(lesson['steps'])} steps")


def prompt(question, quantity, answer, tolerance):
    return {"question": question, "quantity": quantity, "answer": rounded(answer),
            "tolerance": tolerance}


# ---------------------------------------------------------------- 1 homogeneous coordinates


def lesson1():
    folder = ROOT / "01-homogeneous-coordinates"
    folder.mkdir(parents=True, exist_ok=True)
    scene = write_scene(folder, "triangle.txt", [0, 0, -1],
                        [([[10, 5, 5], [10, 25, 5], [30, 25, 5]], (230, 140, 40))])
    ops = [{"operation": "rotate-z", "degrees": 90},
           {"operation": "scale", "x": 3, "y": 3, "z": 3},
           {"operation": "translate", "x": 300, "y": 100, "z": 0}]
    base = {"fit": False, "operations": ops}

    def v1(settings):
        return run(scene, {**base, **settings})["polygons"][0]["screen"][0]

    # The single transforms in a small window, so the triangle is large on the screen.
    small = {"size": [100, 80]}
    translate = {**small, "operations": [{"operation": "translate", "x": 20, "y": 10, "z": 0}]}
    scale3 = {**small, "operations": [{"operation": "scale", "x": 3, "y": 3, "z": 3}]}
    rotate = {**small, "operations": [{"operation": "rotate-y", "degrees": 17.188733853924695}]}
    m = run(scene, base)["combined"]
    steps = [
        {"at": {"stage": "input"}, "settings": {**small, "operations": []}, "panel": "matrix",
         "view": "scene", "polygon": 0,
         "text": ["## A point is four numbers",
                  "The scene is one triangle; its first vertex is **v1 = (10, 5, 5)**, the "
                  "point the course's own tests turn about y.",
                  "",
                  "In *homogeneous coordinates* it is written **(x, y, z, 1)**: the extra 1 "
                  "lets a translation be a 4x4 product like a scale or a rotation, so any "
                  "chain of them is one matrix.",
                  "",
                  "The Matrix panel shows each matrix row by row, the translation in the last "
                  "column. Fit is off in this lesson: the numbers are the lecture's own."]},
        {"at": {"stage": "transform"}, "settings": translate, "panel": "matrix",
         "text": ["## Translation",
                  "T = [[1, 0, 0, dx], [0, 1, 0, dy], [0, 0, 1, dz], [0, 0, 0, 1]] with "
                  "(dx, dy, dz) = (20, 10, 0). Multiplied with (x, y, z, 1), the last column "
                  "adds dx, dy and dz: that is what the 1 is for."],
         "prompt": prompt("Where does v1 = (10, 5, 5) go? Give x, y, z.",
                          {"name": "screen-vertex", "polygon": 0, "vertex": 1},
                          v1(translate), 0.001)},
        {"at": {"stage": "transform"}, "settings": scale3, "panel": "matrix",
         "text": ["## Scale",
                  "S = [[sx, 0, 0, 0], [0, sy, 0, 0], [0, 0, sz, 0], [0, 0, 0, 1]]: each "
                  "coordinate is multiplied by its own factor, here 3."],
         "prompt": prompt("Where does v1 = (10, 5, 5) go under a scale by 3?",
                          {"name": "screen-vertex", "polygon": 0, "vertex": 1},
                          v1(scale3), 0.001)},
        {"at": {"stage": "transform"}, "settings": rotate, "panel": "matrix",
         "text": ["## Rotation",
                  "About y by an angle t: x' = x cos t + z sin t, y' = y, z' = -x sin t + "
                  "z cos t. The course tests 0.3 radians, which is 17.1887 degrees "
                  "(PipeStep takes degrees; 0.3 x 180 / pi).",
                  "",
                  "cos 0.3 = 0.955336, sin 0.3 = 0.295520."],
         "prompt": prompt("Where does v1 = (10, 5, 5) go? (The course's own test gives it to "
                          "four decimals.)",
                          {"name": "screen-vertex", "polygon": 0, "vertex": 1},
                          v1(rotate), 0.001)},
        {"at": {"stage": "transform"}, "panel": "matrix",
         "text": ["## All three, as one matrix",
                  "The lesson's own operations: rotate-z 90, scale 3, translate (300, 100, 0). "
                  "The first to act stands on the right: **M = T S Rz**.",
                  "",
                  "Rz(90) turns x onto y: its top rows are (0, -1, 0, 0) and (1, 0, 0, 0). "
                  "Work out S Rz, then T (S Rz). (The window is 600 x 600 again.)"],
         "prompt": prompt("What is the entry in row 1, column 2 of M?",
                          {"name": "combined-entry", "row": 1, "column": 2}, m[0][1], 0.0001)},
        {"at": {"stage": "fit"}, "panel": "matrix",
         "text": ["## One point through M",
                  "Fit is off, so F is the identity and the screen position of a vertex is "
                  "M (x, y, z, 1). Multiply v1 = (10, 5, 5, 1) out row by row; once you "
                  "have answered, the Matrix panel shows the same working."],
         "prompt": prompt("Where does v1 = (10, 5, 5) end up?",
                          {"name": "screen-vertex", "polygon": 0, "vertex": 1}, v1({}), 0.001)},
        {"at": {"stage": "image"}, "view": "all",
         "text": ["## The triangle on the screen",
                  "Each vertex went through the same M, so the whole triangle turned, grew and "
                  "moved. Try your own: add or edit an operation in the Matrix panel and watch "
                  "M and every vertex change."]},
    ]
    write_lesson(folder, {"title": "Homogeneous coordinates: one point, three transforms",
                          "slide": "Homogeneous coordinates; translation, scale and rotation as "
                                   "4x4 matrices",
                          "scene": "triangle.txt", "settings": base, "steps": steps})


# ---------------------------------------------------------------- 2 combining transformations


def lesson2():
    folder = ROOT / "02-combining-transformations"
    folder.mkdir(parents=True, exist_ok=True)
    scene = write_scene(folder, "square.txt", [0, 0, -1],
                        [([[100, 100, 0], [100, 300, 0], [300, 300, 0]], (60, 140, 230)),
                         ([[100, 100, 0], [300, 300, 0], [300, 100, 0]], (60, 140, 230))])
    tr = [{"operation": "translate", "x": 50, "y": 100, "z": 0},
          {"operation": "rotate-x", "degrees": 30}]
    rt = [tr[1], tr[0]]
    base = {"fit": False, "operations": tr}
    other = {"operations": rt}
    m = run(scene, base)["combined"]
    mo = run(scene, {**base, **other})["combined"]
    entry = lambda r, c: {"name": "combined-entry", "row": r, "column": c}
    vertex = {"name": "screen-vertex", "polygon": 0, "vertex": 1}
    steps = [
        {"at": {"stage": "transform"}, "panel": "matrix",
         "text": ["## Translation followed by rotation",
                  "The lecture translates by (dx, dy, dz) = (50, 100, 0) and then rotates about "
                  "x by 30 degrees. The operation that acts first stands on the right, so the "
                  "one matrix is **M = Rx T**.",
                  "",
                  "Rx leaves x alone: the top row of Rx is (1, 0, 0, 0), so the top row of "
                  "Rx T is T's own top row."],
         "prompt": prompt("What is the entry in row 1, column 4 of M = Rx T?", entry(1, 4),
                          m[0][3], 0.0001)},
        {"at": {"stage": "transform"}, "panel": "matrix",
         "text": ["## The rotated translation",
                  "The other two rows carry the translation *turned by the rotation*: "
                  "row 2 ends in c dy - s dz and row 3 in s dy + c dz, with c = cos 30 = "
                  "0.866025 and s = sin 30 = 0.5."],
         "prompt": prompt("What is the entry in row 2, column 4?", entry(2, 4), m[1][3], 0.001)},
        {"at": {"stage": "transform"}, "panel": "matrix",
         "text": ["And row 3, column 4: s dy + c dz."],
         "prompt": prompt("What is the entry in row 3, column 4?", entry(3, 4), m[2][3], 0.001)},
        {"at": {"stage": "fit"}, "panel": "matrix", "polygon": 0,
         "text": ["## A corner of the square",
                  "Polygon 0's first vertex is (100, 100, 0). Translate, then rotate: "
                  "(150, 200, 0), then y' = c 200 - s 0, z' = s 200 + c 0."],
         "prompt": prompt("Where does (100, 100, 0) go under Rx T?", vertex,
                          run(scene, base)["polygons"][0]["screen"][0], 0.01)},
        {"at": {"stage": "transform"}, "settings": other, "panel": "matrix",
         "text": ["## The other order",
                  "Now rotate first and translate after: **M = T Rx**. This time the "
                  "translation acts after the rotation: does anything turn it?",
                  "",
                  "Matrix products do not commute: T Rx is not Rx T. Once you have answered, "
                  "swap the two operations yourself in the Matrix panel (Move up, Move "
                  "down)."],
         "prompt": prompt("In T Rx, what is the entry in row 2, column 4?", entry(2, 4),
                          mo[1][3], 0.001)},
        {"at": {"stage": "fit"}, "settings": other, "panel": "matrix", "polygon": 0,
         "text": ["The same corner, the other order: rotate (100, 100, 0) first, then add "
                  "(50, 100, 0)."],
         "prompt": prompt("Where does (100, 100, 0) go under T Rx?", vertex,
                          run(scene, {**base, **other})["polygons"][0]["screen"][0], 0.01)},
        {"at": {"stage": "image"}, "view": "scene",
         "text": ["## Where the square ends up",
                  "This is the square under Rx T, the lecture's order. Step back once (Page Up) "
                  "to see it under T Rx: the same square, somewhere else. Turn the view in the "
                  "Scene panel to see the two from the side."]},
    ]
    write_lesson(folder, {"title": "Combining transformations: the order matters",
                          "slide": "Combining transformations: translation followed by rotation",
                          "scene": "square.txt", "settings": base, "steps": steps})


# ---------------------------------------------------------------- 3 viewing along z


def lesson3():
    folder = ROOT / "03-viewing-along-z"
    folder.mkdir(parents=True, exist_ok=True)
    apex, base_y = [0, -120, 0], 60
    corners = [[-100, base_y, -100], [100, base_y, -100], [100, base_y, 100], [-100, base_y, 100]]
    centre = [0, 0, 0]
    polygons = [(outward([apex, corners[i], corners[(i + 1) % 4]], centre), colour)
                for i, colour in enumerate([(220, 80, 60), (80, 200, 90), (70, 110, 230),
                                            (230, 200, 60)])]
    polygons.append((outward(corners, centre), (150, 150, 150)))
    scene = write_scene(folder, "pyramid.txt", [0, 0, -1], polygons)
    base = {"view": {"rotate_x_degrees": 20, "rotate_y_degrees": 30}}
    straight = {"view": {"rotate_x_degrees": 0, "rotate_y_degrees": 0}}
    turned = run(scene, base)
    plain = run(scene, straight)
    # A side face seen in both runs.
    face = next(p for p in range(4) if turned["polygons"][p]["status"] == "visible" and
                plain["polygons"][p]["status"] == "visible")
    steps = [
        {"at": {"stage": "input"}, "view": "scene", "panel": "scene",
         "text": ["## The viewer looks along z",
                  "x runs right, y down, z away from the viewer: smaller z is nearer. The light "
                  "direction (0, 0, -1) points *towards* the light, here straight at the "
                  "viewer.",
                  "",
                  "Lights live in the world. The model operations move the model, never the "
                  "light; the view rotation V turns the whole world, polygons and lights "
                  "together."]},
        {"at": {"stage": "transform"}, "view": "scene", "panel": "matrix",
         "text": ["## The view rotation",
                  "V = Rx(20) Ry(30): turn about y by 30 degrees, then about x by 20. The "
                  "light's direction turns with it (directions have w = 0, so nothing "
                  "translates them) and is made unit length for the cosines."],
         "prompt": prompt("What is the light's direction d after V? Give x, y, z.",
                          {"name": "view-light", "light": 1},
                          turned["lights"][0][0], 0.001)},
        {"at": {"stage": "shade", "polygon": face}, "panel": "shading",
         "text": [f"## Polygon {face} and the light",
                  "Its unit normal and the light's direction have both turned by V."],
         "prompt": prompt(f"What is cos = n^ . d for polygon {face}?",
                          {"name": "cosine", "polygon": face, "light": 1},
                          turned["polygons"][face]["cosines"][0], 0.001)},
        {"at": {"stage": "shade", "polygon": face}, "settings": straight, "panel": "shading",
         "text": ["## Without the view rotation",
                  "The same polygon seen with V = I. Its normal points elsewhere on the "
                  "screen, and so does the light..."],
         "prompt": prompt(f"What is cos for polygon {face} now?",
                          {"name": "cosine", "polygon": face, "light": 1},
                          plain["polygons"][face]["cosines"][0], 0.001)},
        {"at": {"stage": "image"}, "view": "all",
         "text": ["## The same cosine",
                  "Both answers are the same: a rotation keeps angles, and the view turned the "
                  "face and the light alike. That is why the lecture rotates the light with the "
                  "polygons. Drag the scene view (or use the arrow keys in it) and watch the "
                  "cosines in the Polygons panel: they do not change. A model operation, which "
                  "leaves the light behind, does change them."]},
    ]
    write_lesson(folder, {"title": "Viewing along z: polygons and light turn together",
                          "slide": "Viewing: rotating polygons and light so the viewer looks "
                                   "along z",
                          "scene": "pyramid.txt", "settings": base, "steps": steps})
# ---------------------------------------------------------------- 4 fitting the window


def lesson4():
    folder = ROOT / "04-fitting-the-window"
    folder.mkdir(parents=True, exist_ok=True)
    scene = write_scene(folder, "far-box.txt", [0.3, -0.5, -0.81],
                        box([2200, -1600, 900], [400, 300, 200], 25, 15, (90, 170, 220)))
    base = {"fit": True}
    nofit = {"fit": False}
    shifted = {"fit": False, "operations": [{"operation": "translate", "x": -1560, "y": 1900,
                                             "z": 0}]}
    fitted = run(scene, base)
    count = lambda r, s: sum(1 for p in r["polygons"] if p["status"] == s)
    steps = [
        {"at": {"stage": "input"}, "view": "scene",
         "text": ["## Far from the window",
                  "The box's corners are in the thousands, with y negative: nowhere near the "
                  "600 x 600 window of the course. The course's bigboxes scene is like this."]},
        {"at": {"stage": "fit"}, "panel": "matrix",
         "text": ["## Fit: one scale and a translation",
                  "F scales x, y and z by the same s, so the shape (and every normal's "
                  "direction) stays the same, and shifts the result into the window, centred. "
                  "With the bounding box of all the vertices (after the view rotation) w wide "
                  "and h high, **s = min(W / w, H / h)**: it fills the window in one "
                  "direction.",
                  "",
                  f"Here the box is w = {fitted['box'][0]:.4f} wide and h = "
                  f"{fitted['box'][1]:.4f} high."],
         "prompt": prompt("What is the scale factor s?", {"name": "fit-scale"},
                          fitted["fit"][0][0], 0.0001)},
        {"at": {"stage": "fit"}, "panel": "matrix", "polygon": 0,
         "text": ["## Where a vertex lands",
                  f"F is s on the diagonal and the shift (tx, ty) = ({fitted['fit'][0][3]:.4f}, "
                  f"{fitted['fit'][1][3]:.4f}) in its last column: x' = s x + tx, "
                  "y' = s y + ty, z' = s z. Polygon 0's first vertex is "
                  f"({scene['polygons'][0][0][0][0]:g}, {scene['polygons'][0][0][0][1]:g}, "
                  f"{scene['polygons'][0][0][0][2]:g}) (no model operations, no view "
                  "rotation). Once you have answered, the Matrix panel shows F, M and the "
                  "working."],
         "prompt": prompt("Where does polygon 0's vertex 1 land? (To half a pixel.)",
                          {"name": "screen-vertex", "polygon": 0, "vertex": 1},
                          fitted["polygons"][0]["screen"][0], 0.5)},
        {"at": {"stage": "cull"}, "settings": nofit, "panel": "polygons", "view": "scene",
         "text": ["## Without fit",
                  "Switched off, nothing moves the box into the window. Stage 3 checks, after "
                  "degenerate and culled, whether a polygon is *wholly outside* 0 <= x < W, "
                  "0 <= y < H: such a polygon is clipped, and never drawn."],
         "prompt": prompt("How many polygons are clipped?",
                          {"name": "count", "status": "clipped"},
                          count(run(scene, {**base, **nofit}), "clipped"), 0.5)},
        {"at": {"stage": "cull"}, "settings": shifted, "panel": "polygons", "view": "scene",
         "text": ["## Half in, half out",
                  "Now a translation puts the box across the right edge of the window. A "
                  "polygon with any part inside stays; its edge list and spans keep only the "
                  "pixels inside. Only polygons wholly outside are clipped."],
         "prompt": prompt("How many are clipped now?", {"name": "count", "status": "clipped"},
                          count(run(scene, {**base, **shifted}), "clipped"), 0.5)},
        {"at": {"stage": "image"}, "settings": shifted, "view": "image",
         "text": ["The part of the box inside the window is drawn; the rest is not. Turn fit "
                  "back on in the Scene panel to see the whole box again."]},
    ]
    write_lesson(folder, {"title": "Fitting the window, and clipping what falls outside",
                          "slide": "Scaling to fit the window; polygons outside it",
                          "scene": "far-box.txt", "settings": base, "steps": steps})


# ---------------------------------------------------------------- 5 removing hidden polygons


def lesson5():
    folder = ROOT / "05-hidden-polygons"
    folder.mkdir(parents=True, exist_ok=True)
    scene = write_scene(folder, "cube.txt", [0.4, -0.5, -0.77],
                        box([300, 300, 300], [240, 240, 240], 30, 25, (200, 120, 60)))
    base = {"fit": False}
    r = run(scene, base)
    visible = [p for p, rec in enumerate(r["polygons"]) if rec["status"] == "visible"]
    culled = [p for p, rec in enumerate(r["polygons"]) if rec["status"] == "culled"]
    k, j = visible[0], culled[0]
    n = r["polygons"][k]["normal"]
    # The largest margin from zero so that float and double agree without doubt.
    steps = [
        {"at": {"stage": "cull"}, "panel": "polygons", "view": "scene", "polygon": k,
         "text": ["## Which way does a polygon face?",
                  "From its first three vertices: **n = (v2 - v1) x (v3 - v2)**. The files "
                  "list each polygon's vertices anticlockwise as seen from outside, so n "
                  "points out of the solid.",
                  "",
                  "The viewer looks along +z. A face turned to the viewer has n.z < 0; one "
                  "with **n.z > 0 faces away** and is culled: it cannot be seen, so it is "
                  "never shaded or drawn. Once you have answered, the scene view draws "
                  "culled polygons blue and dashed, with a legend."],
         "prompt": prompt("How many of the cube's 12 triangles are culled?",
                          {"name": "count", "status": "culled"}, len(culled), 0.5)},
        {"at": {"stage": "cull"}, "panel": "polygons", "view": "scene", "polygon": k,
         "text": [f"## The cross product of polygon {k}",
                  "With a = v2 - v1 and b = v3 - v2: n = (ay bz - az by, az bx - ax bz, "
                  "ax by - ay bx). The vertices are in the Matrix panel (multiply out polygon "
                  f"{k}) or in vertices.csv of an export."],
         "prompt": prompt(f"What is n for polygon {k}? (Not unit length: the edges are "
                          "about 240 long.)",
                          {"name": "normal", "polygon": k}, n, 2.0)},
        {"at": {"stage": "cull"}, "panel": "polygons", "view": "scene", "polygon": j,
         "text": [f"## Polygon {j}, culled",
                  f"Work out its n.z from its vertices (the Matrix panel multiplies them out: "
                  f"polygon {j}). Once you have answered, its reason in the Polygons panel "
                  "shows the same number."],
         "prompt": prompt(f"What is n.z for polygon {j}?",
                          {"name": "normal-z", "polygon": j},
                          r["polygons"][j]["normal"][2], 2.0)},
        {"at": {"stage": "cull"}, "panel": "polygons", "view": "scene", "polygon": k,
         "text": ["## A slip on the slide",
                  "The lecture's unit-normal slide lists (a1b2 - a2b1, a2b3 - a3b2, "
                  "a3b1 - a1b3) as (nx, ny, nz). That is the true cross product shifted round "
                  "by one: its 'nz', a3b1 - a1b3, is really **ny**.",
                  "",
                  "Culling on it would remove the faces whose normal points *down the screen* "
                  "(ny > 0, since y runs down) and keep faces turned away from the viewer: the "
                  "bottom of the cube would vanish and its back would show through."],
         "prompt": prompt(f"What would the slide's 'nz' be for polygon {k}?",
                          {"name": "normal", "polygon": k, "component": "y"}, n[1], 2.0)},
        {"at": {"stage": "image"}, "view": "all",
         "text": ["Only the visible half of the cube reaches stages 4 and 5. Turn the view in "
                  "the Scene panel and watch faces move between culled and visible."]},
    ]
    write_lesson(folder, {"title": "Removing hidden polygons: the cross product and n.z > 0",
                          "slide": "Back-face removal: the normal from a cross product",
                          "scene": "cube.txt", "settings": base, "steps": steps})


# ---------------------------------------------------------------- 6 Lambert shading


def lesson6():
    folder = ROOT / "06-lambert-shading"
    folder.mkdir(parents=True, exist_ok=True)
    normals = [[0, 0, -1], [0.6, 0, -0.8], [-0.6, 0, -0.8], [-0.96, 0, -0.28]]
    colours = [(200, 100, 50), (255, 255, 255), (100, 200, 100), (180, 180, 255)]
    polygons = [facet([90 + 140 * i, 300, 300], normals[i], 60, colours[i]) for i in range(4)]
    scene = write_scene(folder, "facets.txt", [0.6, 0, -0.8], polygons)
    base = {"fit": False, "ambient": [0.2, 0.2, 0.2],
            "lights": [{"direction": [0.6, 0, -0.8], "intensity": [1, 1, 1]}]}
    two = {"lights": [{"direction": [0.6, 0, -0.8], "intensity": [1, 1, 1]},
                      {"direction": [-0.6, 0, -0.8], "intensity": [0.5, 0.5, 0]}]}
    r = run(scene, base)
    r2 = run(scene, {**base, **two})
    steps = [
        {"at": {"stage": "shade", "polygon": 0}, "panel": "shading",
         "text": ["## Lambert shading",
                  "For each colour channel c: **O_c = min(1, (a_c + I_c max(0, cos)) R_c)**, "
                  "with a_c the ambient light, I_c the light's intensity, R_c = reflectance / 255, "
                  "and **cos = n^ . d^**: the cosine of the angle between the unit normal and "
                  "the direction towards the light.",
                  "",
                  "Polygon 0 faces the viewer, n^ = (0, 0, -1); the light comes from "
                  "(0.6, 0, -0.8)."],
         "prompt": prompt("What is cos for polygon 0?",
                          {"name": "cosine", "polygon": 0, "light": 1},
                          r["polygons"][0]["cosines"][0], 0.001)},
        {"at": {"stage": "shade", "polygon": 0}, "panel": "shading",
         "text": ["Its reflectance is (200, 100, 50) and the ambient light 0.2 in every "
                  "channel: (0.2 + 1 x cos) x R / 255 in each."],
         "prompt": prompt("What is polygon 0's colour? Give r, g, b (0-1).",
                          {"name": "colour", "polygon": 0}, r["polygons"][0]["colour"], 0.001)},
        {"at": {"stage": "shade", "polygon": 1}, "panel": "shading",
         "text": ["## The clamp",
                  "Polygon 1 faces the light squarely (cos = 1) and reflects everything "
                  "(255, 255, 255): a + I cos = 1.2 is more light than a screen can show. "
                  "Look at the formula again: what does min(1, ...) do with it?"],
         "prompt": prompt("What is polygon 1's colour?", {"name": "colour", "polygon": 1},
                          r["polygons"][1]["colour"], 0.001)},
        {"at": {"stage": "shade", "polygon": 3}, "panel": "shading",
         "text": ["## Lit from behind",
                  "Polygon 3 faces the viewer (it is not culled) but turns its back on the "
                  "light: cos < 0. max(0, cos) stops it taking light away; only the ambient "
                  "term is left."],
         "prompt": prompt("What is cos for polygon 3?",
                          {"name": "cosine", "polygon": 3, "light": 1},
                          r["polygons"][3]["cosines"][0], 0.001)},
        {"at": {"stage": "shade", "polygon": 2}, "settings": two, "panel": "shading",
         "text": ["## Two lights",
                  "Each light adds its own I_k max(0, cos_k), per channel: "
                  "O_c = min(1, (a_c + sum_k I_kc max(0, cos_k)) R_c). A second light from "
                  "(-0.6, 0, -0.8), yellow at half strength (0.5, 0.5, 0), shines on "
                  "polygon 2 straight on."],
         "prompt": prompt("What is polygon 2's colour with both lights?",
                          {"name": "colour", "polygon": 2}, r2["polygons"][2]["colour"], 0.001)},
        {"at": {"stage": "image"}, "settings": two, "view": "image",
         "text": ["Change the ambient light and the lights in the Scene panel and watch the "
                  "Shading panel work each colour out again."]},
    ]
    write_lesson(folder, {"title": "Lambert shading: ambient, cosine, reflectance, clamp",
                          "slide": "Flat shading: ambient and diffuse light per colour channel",
                          "scene": "facets.txt", "settings": base, "steps": steps})


# ---------------------------------------------------------------- 7 edge lists


def lesson7():
    folder = ROOT / "07-edge-lists"
    folder.mkdir(parents=True, exist_ok=True)
    scene = write_scene(folder, "pair.txt", [0, 0, -1],
                        [([[1, 1, 1], [1, 9, 1], [10, 9, 10]], (230, 120, 40)),
                         ([[1, 1, 1], [10, 9, 10], [11, 1, 11]], (60, 140, 230))])
    base = {"fit": False, "size": [12, 10]}
    steps = [
        {"at": {"stage": "edge-list", "polygon": 0}, "panel": "edge-list", "view": "all",
         "text": ["## Which scanlines?",
                  "A 12 x 10 window, large enough to count pixels by eye. Pixel (x, y) has "
                  "its centre at (x + 0.5, y + 0.5).",
                  "",
                  "Scanline y belongs to a polygon iff **ymin <= y + 0.5 < ymax**: half-open, "
                  "so a polygon ending exactly on a centre does not take that row. Polygon 0 "
                  "runs from y = 1 to y = 9: rows 1 to 8.",
                  "",
                  "An edge from a to b (a.y < b.y) crosses row y iff a.y <= y + 0.5 < b.y; "
                  "where it crosses, x and z are linear along the edge."],
         "prompt": prompt("Row 4 of polygon 0: give xL, zL, xR, zR.",
                          {"name": "edge-row", "polygon": 0, "scanline": 4},
                          [1, 1, 1 + 3.5 / 8 * 9, 1 + 3.5 / 8 * 9], 0.001)},
        {"at": {"stage": "z-buffer", "polygon": 0, "scanline": 4}, "panel": "edge-list",
         "view": "all",
         "text": ["## Which pixels?",
                  "Pixel x is covered iff **xL <= x + 0.5 < xR**, half-open again."],
         "prompt": prompt("How many pixels does polygon 0 cover on row 4?",
                          {"name": "pixels-in-row", "polygon": 0, "scanline": 4}, 4, 0.5)},
        {"at": {"stage": "z-buffer", "polygon": 1, "scanline": 4}, "panel": "edge-list",
         "view": "all",
         "text": ["## The shared edge",
                  "Polygon 1 shares the edge from (1, 1) to (10, 9): on row 4 its *left* edge "
                  "is polygon 0's *right* edge, at the same x (the xR of step 1), worked out "
                  "the same way."],
         "prompt": prompt("How many pixels does polygon 1 cover on row 4?",
                          {"name": "pixels-in-row", "polygon": 1, "scanline": 4}, 6, 0.5)},
        {"at": {"stage": "z-buffer", "polygon": 1, "scanline": 4}, "panel": "pixel",
         "pixel": [4, 4], "view": "image",
         "text": ["## Exactly once",
                  "On row 4 the shared edge is at the x you found in step 1; pixel "
                  "4's centre is 4.5, pixel 5's 5.5. Which side of the edge is each on? Every "
                  "pixel along a shared edge "
                  "goes to exactly one of the two: no crack, no pixel written twice.",
                  "",
                  "Round xL and xR and draw both ends, and pixel 5 (the edge's x rounds to 5) is "
                  "drawn twice, a second blend in a transparent scene; cut both ends and it is drawn "
                  "by neither, a crack."],
         "prompt": prompt("Which polygon owns pixel (5, 4)?",
                          {"name": "owner", "x": 5, "y": 4}, 1, 0.5)},
        {"at": {"stage": "image"}, "view": "all",
         "text": ["Step through by scanline (Ctrl+3, then F10) to watch each row fill in, and "
                  "click any pixel for its history."]},
    ]
    write_lesson(folder, {"title": "Which pixels a polygon affects: edge lists, half-open spans",
                          "slide": "Working out which pixels each polygon covers: edge lists",
                          "scene": "pair.txt", "settings": base, "steps": steps})


# ---------------------------------------------------------------- 8 the z-buffer


def lesson8():
    folder = ROOT / "08-z-buffer"
    folder.mkdir(parents=True, exist_ok=True)
    scene = write_scene(folder, "crossing.txt", [0, 0, -1],
                        [([[0, 0, 9], [0, 12, 9], [12, 12, 9]], (150, 150, 150)),
                         ([[0, 0, 0], [0, 10, 0], [10, 10, 10]], (230, 120, 40)),
                         ([[0, 0, 5], [0, 10, 5], [10, 10, 5]], (60, 140, 230))])
    base = {"fit": False, "size": [12, 12]}
    steps = [
        {"at": {"stage": "cull"}, "view": "all",
         "text": ["## Three triangles, two through each other",
                  "Polygon 0 is a flat backdrop at z = 9. Polygons 1 and 2 cover the same "
                  "pixels (x < y on rows 0 to 9): polygon 1 lies in the plane z = x, polygon "
                  "2 in z = 5, so they cross along x = 5.",
                  "",
                  "The z-buffer keeps, for every pixel, the depth of the nearest surface so "
                  "far. It starts at +infinity; a polygon writes a pixel only where its z is "
                  "**smaller** (nearer) than what the buffer holds. Watch the depth heatmap "
                  "fill in, polygon by polygon (F10)."]},
        {"at": {"stage": "z-buffer", "polygon": 0}, "view": "depth", "panel": "pixel",
         "pixel": [6, 7],
         "text": ["## The backdrop",
                  "Every z < +infinity, so polygon 0 writes every pixel it covers, all at "
                  "depth 9."]},
        {"at": {"stage": "z-buffer", "polygon": 1}, "view": "depth", "panel": "pixel",
         "pixel": [6, 7],
         "text": ["## The ramp",
                  "Polygon 1's z at pixel (x, y) is x + 0.5, the plane at the pixel's "
                  "centre: nearer than 9 everywhere it reaches, so it writes every pixel it "
                  "covers."],
         "prompt": prompt("How many pixels has polygon 1 written?",
                          {"name": "pixels-drawn", "polygon": 1}, 45, 0.5)},
        {"at": {"stage": "z-buffer", "polygon": 2, "scanline": 7}, "view": "depth",
         "panel": "pixel", "pixel": [6, 7],
         "text": ["## The flat one, row by row",
                  "On row 7, at pixel 6, polygon 2's z = 5 meets what polygon 1 left there, "
                  "its plane z = x at the centre x + 0.5. Is 5 nearer?"],
         "prompt": prompt("What depth does the z-buffer hold at pixel (6, 7) now?",
                          {"name": "depth", "x": 6, "y": 7}, 5, 0.001)},
        {"at": {"stage": "z-buffer", "polygon": 2}, "view": "depth", "panel": "pixel",
         "pixel": [2, 7],
         "text": ["Now pixel (2, 7): polygon 1 left z = 2.5 there, and polygon 2 comes with "
                  "z = 5."],
         "prompt": prompt("Which polygon owns pixel (2, 7)?",
                          {"name": "owner", "x": 2, "y": 7}, 1, 0.5)},
        {"at": {"stage": "image"}, "view": "all",
         "text": ["## Who is left",
                  "Polygon 1 keeps the pixels where x + 0.5 < 5, polygon 2 wins the rest of "
                  "rows 0 to 9, and the backdrop shows only where neither reaches. Count row "
                  "by row."],
         "prompt": prompt("How many pixels does polygon 1 keep in the image?",
                          {"name": "pixels-kept", "polygon": 1}, 35, 0.5)},
    ]
    write_lesson(folder, {"title": "The z-buffer: the nearest surface wins, pixel by pixel",
                          "slide": "The z-buffer",
                          "scene": "crossing.txt", "settings": base, "steps": steps})
    # The blocks scene of the README's first command: two boxes through each other.
    write_scene(folder, "blocks.txt", [0.5, -0.6, -0.62],
                box([0, 0, 0], [200, 120, 120], 30, 25, (230, 120, 40)) +
                box([60, -10, 10], [80, 220, 80], -25, 25, (60, 140, 230)))


# ---------------------------------------------------------------- 9 the whole pipeline


def torus(major, minor, around, across, colour):
    polygons = []
    point = lambda i, j: [
        (major + minor * math.cos(2 * math.pi * j / across)) * math.cos(2 * math.pi * i / around),
        minor * math.sin(2 * math.pi * j / across),
        (major + minor * math.cos(2 * math.pi * j / across)) * math.sin(2 * math.pi * i / around)]
    for i in range(around):
        for j in range(across):
            a, b = point(i, j), point(i + 1, j)
            c, d = point(i + 1, j + 1), point(i, j + 1)
            ring = [(major * math.cos(2 * math.pi * (i + 0.5) / around), 0,
                     major * math.sin(2 * math.pi * (i + 0.5) / around))]
            middle = list(ring[0])
            for t in ((a, b, c), (a, c, d)):
                polygons.append((outward(list(t), middle), colour))
    return polygons


def lesson9():
    folder = ROOT / "09-whole-pipeline"
    folder.mkdir(parents=True, exist_ok=True)
    scene = write_scene(folder, "torus.txt", [0.4, -0.5, -0.77],
                        torus(150, 60, 20, 10, (210, 130, 60)))
    base = {"view": {"rotate_x_degrees": 50, "rotate_y_degrees": 15}, "ambient": [0.3, 0.3, 0.3]}
    r = run(scene, base)
    visible = [p for p, rec in enumerate(r["polygons"]) if rec["status"] == "visible"]
    # A visible polygon well inside the picture, turned clearly towards the viewer.
    k = min(visible, key=lambda p: r["polygons"][p]["unit"][2])
    count = lambda s: sum(1 for p in r["polygons"] if p["status"] == s)
    steps = [
        {"at": {"stage": "input"}, "view": "scene",
         "text": ["## A whole model",
                  "A torus of 400 triangles and one light: every stage of the lecture on a "
                  "shape that hides parts of itself. Step with F10 (by polygon) or choose the "
                  "granularity in the toolbar."]},
        {"at": {"stage": "transform"}, "panel": "matrix", "view": "scene",
         "text": ["## Stage 1: the view",
                  "V = Rx(50) Ry(15) tips the ring towards the viewer. The light turns with "
                  "it."],
         "prompt": prompt("What is the light's direction after V?",
                          {"name": "view-light", "light": 1}, r["lights"][0][0], 0.001)},
        {"at": {"stage": "fit"}, "panel": "matrix", "view": "scene",
         "text": ["## Stage 2: fit",
                  f"The turned ring's box is w = {r['box'][0]:.4f} wide and h = "
                  f"{r['box'][1]:.4f} high; s = min(600 / w, 600 / h)."],
         "prompt": prompt("What is the scale factor s?", {"name": "fit-scale"},
                          r["fit"][0][0], 0.0001)},
        {"at": {"stage": "cull"}, "panel": "polygons", "view": "scene",
         "text": ["## Stage 3: cull",
                  "Faces on the far side of the ring, and on the inside of the tube facing "
                  "away, have n.z > 0. Once you have answered, the Polygons panel filters by "
                  "status."],
         "prompt": prompt("How many triangles are culled?", {"name": "count", "status": "culled"},
                          count("culled"), 0.5)},
        {"at": {"stage": "shade", "polygon": k}, "panel": "shading", "view": "scene",
         "text": [f"## Stage 4a: polygon {k}", "Its flat Lambert colour, channel by channel."],
         "prompt": prompt(f"What is cos for polygon {k}?",
                          {"name": "cosine", "polygon": k, "light": 1},
                          r["polygons"][k]["cosines"][0], 0.001)},
        {"at": {"stage": "edge-list", "polygon": k}, "panel": "edge-list", "view": "image",
         "text": ["## Stage 4b: its edge list", "The scanlines it covers and where its edges "
                  "cross them."]},
        {"at": {"stage": "z-buffer", "polygon": k}, "panel": "pixel", "view": "depth",
         "text": ["## Stage 4c: its z-buffer",
                  "The depth heatmap after this polygon. Where the ring overlaps itself, the "
                  "z-buffer keeps the nearer part: click such a pixel for its history."]},
        {"at": {"stage": "image"}, "view": "all",
         "text": ["## Stage 5: the image",
                  "Every visible polygon drawn, each a single flat colour."]},
        {"at": {"stage": "image"}, "settings": {"shading": "gouraud"}, "view": "image",
         "panel": "shading", "polygon": k,
         "text": ["## Gouraud shading",
                  "Each vertex gets a normal of its own, the normalised average of the face "
                  "normals that meet there; the Lambert colour is worked out at the vertices "
                  "and interpolated along the edges and spans, like z."]},
        {"at": {"stage": "image"}, "settings": {"shading": "phong"}, "view": "image",
         "panel": "shading", "polygon": k,
         "text": ["## Phong shading",
                  "The vertex normals themselves are interpolated, and the formula is applied "
                  "at every pixel: smoother still where the light changes quickly."]},
    ]
    write_lesson(folder, {"title": "The whole pipeline on a model",
                          "slide": "The z-buffer rendering pipeline, end to end; Gouraud and "
                                   "Phong interpolation",
                          "scene": "torus.txt", "settings": base, "steps": steps})


if __name__ == "__main__":
    for make in (lesson1, lesson2, lesson3, lesson4, lesson5, lesson6, lesson7, lesson8, lesson9):
        make()
