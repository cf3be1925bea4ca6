"""Attacks through a view's OBJ model (run through security_tests.py, label grader-security): a
model downloaded with its .mtl and textures is untrusted bytes, and the grader copies what its
.mtl names into the student's render sandbox.

An .mtl that names a golden (through "..", by an absolute path, through a link, or beside its
view), another chapter's files, a 1 GiB library or thousands of materials must be refused before
anyone is graded, with a message naming the .mtl and its line; a model that names only its own
files is staged (renamed, the copies rewritten to name each other) and renders in the sandbox as
the solution rendered it outside.
"""
import json
import os
import shutil

from security_tests import CHAPTERS, ROOT, Checks, Run, hand_in

CHAPTER = "11_textures_and_gamma"

# A square facing the camera, its four corners textured, all of one material.
QUAD = """mtllib {library}
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
usemtl Painted
f 1/1/1 2/2/1 3/3/1 4/4/1
"""


def library(albedo, extra=""):
    return f"newmtl Painted\nKd 1 1 1\nKs 0.2 0.2 0.2\nNs 32\nmap_Kd {albedo}\n{extra}"


def model_view(obj):
    return {
        "description": "A textured square from an OBJ model with its .mtl.",
        "camera": {"position": [0.0, 0.0, 3.2], "target": [0.0, 0.0, 0.0], "fov_y": 45},
        "objects": [{"mesh": str(obj)}],
        "lights": [{"type": "directional", "direction": [0.0, 0.0, -1.0], "intensity": 1.0}],
    }


def attack_model_materials_escape(grader, work):
    golden = CHAPTERS / CHAPTER / "views/default.png"
    other_chapter = CHAPTERS / "12_cook_torrance/views/textured.png"
    hidden = work / "hidden" / CHAPTER
    hidden.mkdir(parents=True)
    model = work / "model"
    model.mkdir()
    (model / "textures").mkdir()
    shutil.copy(ROOT / "assets/textures/checker_fine.png", model / "textures" / "my checker.png")
    (model / "quad.obj").write_text(QUAD.format(library="quad.mtl"))
    hand_in(work / "sub", CHAPTER, solved=True)
    checks = Checks()

    # 1. Its own files, named as .mtl files write them (backslashes, a space): staged, and the
    #    solution's render in the sandbox matches the reference outside. A texture line no chapter
    #    reads is not staged, whatever it names.
    up = os.path.relpath(golden, model)
    (model / "quad.mtl").write_text(library(".\\textures\\my checker.png", f"map_Ka {up}\n"))
    (hidden / "own_model.json").write_text(json.dumps(model_view(model / "quad.obj")))
    run = Run(grader, [CHAPTER, "--submission", work / "sub", "--views", work / "hidden"],
              work / "out")
    graded = run.chapter(CHAPTER)
    checks.expect(run.code == 0 and graded is not None and graded["score"] == 1.0,
                  f"a model with its .mtl and texture is staged and the solution passes it "
                  f"(exit {run.code}, {graded and graded['passed']}/{graded and graded['cases']})")
    (hidden / "own_model.json").unlink()

    # 2. Each hostile library or texture: exit 2 before anyone is graded, the message naming the
    #    file and line, no report.
    (model / "link.png").symlink_to(golden)
    (model / "link.mtl").symlink_to(model / "quad.mtl")
    shutil.copy(golden, model / "beside.png")
    (model / "beside.json").write_text("{}\n")
    huge = model / "huge.mtl"
    with huge.open("wb") as out:
        out.truncate(1 << 30)  # 1 GiB, sparse: the bound must refuse it unread
    (model / "many.mtl").write_text("".join(f"newmtl m{i}\nKd 1 1 1\n" for i in range(1_000_000)))
    (model / "some.mtl").write_text("".join(f"newmtl m{i}\nKd 1 1 1\n" for i in range(300)))
    attempts = [
        ("quad.mtl", library(os.path.relpath(golden, model)), "quad.mtl:5", "a golden through .."),
        ("quad.mtl", library(os.path.relpath(other_chapter, model)), "quad.mtl:5",
         "another chapter's golden through .."),
        ("quad.mtl", library(os.path.relpath(CHAPTERS / "12_cook_torrance/chapter.json", model)),
         "quad.mtl:5", "another chapter's chapter.json"),
        ("quad.mtl", library(str(golden)), "quad.mtl:5", "an absolute path"),
        ("quad.mtl", library("link.png"), "quad.mtl:5", "a link to a golden"),
        ("quad.mtl", library("beside.png"), "quad.mtl:5", "a golden beside its view"),
        ("quad.mtl", library("textures/nothing.png"), "quad.mtl:5", "a texture that is not there"),
        ("../" + CHAPTER + ".mtl", None, "quad.obj:1", "an .mtl outside the model's folder"),
        (str(model / "quad.mtl"), None, "quad.obj:1", "an .mtl by an absolute path"),
        ("link.mtl", None, "quad.obj:1", "an .mtl through a link"),
        ("huge.mtl", None, "huge.mtl", "a 1 GiB .mtl"),
        ("many.mtl", None, "many.mtl", "a million newmtl lines"),
        ("some.mtl", None, "some.mtl:513", "300 materials"),
    ]
    for number, (name, text, where, why) in enumerate(attempts):
        if text is not None:
            (model / name).write_text(text)
        (model / "quad.obj").write_text(QUAD.format(library=name))
        steal = hidden / f"steal_{number}.json"
        steal.write_text(json.dumps(model_view(model / "quad.obj")))
        out = work / f"out{number}"
        run = Run(grader, [CHAPTER, "--submission", work / "sub", "--views", work / "hidden"], out)
        checks.expect(run.code == 2, f"{why}: exit 2 before anyone is graded (got {run.code})")
        checks.expect(steal.name in run.output and where in run.output,
                      f"{why}: the message names the view and {where}: {run.output[-500:]}")
        checks.expect(not (out / "report.json").exists() or not run.report.get("chapters"),
                      f"{why}: no one is graded")
        steal.unlink()
    return checks.done(run)
