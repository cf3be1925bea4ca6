#!/usr/bin/env python3
"""Tests of the grader itself, run by CTest (label `grader`).

    grader_tests.py GRADER solutions    every chapter's solution scores 100%
    grader_tests.py GRADER starters     no untouched exercise starter passes
    grader_tests.py GRADER formulas     formula cases graded on the student's functions: a
                                        mistake no view shows fails them, named by its hint
    grader_tests.py GRADER failures     crash, hang, compile errors, NaN, missing files: failed
                                        tests with clear messages, and the other chapters go on
    grader_tests.py GRADER empty        an empty submission fails every chapter, no crash
    grader_tests.py GRADER mutations    chapters/*/chapter.json: mistakes fail, rewrites pass;
                                        the hints' rates per chapter (right, wrong, none),
                                        no wrong hint (SHADELAB_MUTATION_CHAPTERS="10 12":
                                        only those)
    grader_tests.py GRADER batch        a class of two, in parallel, resumed on the second run
    grader_tests.py GRADER gradescope   setup.sh (its build done) bakes the references, then
                                        run_autograder in an emulated /autograder folder renders
                                        none
    grader_tests.py GRADER references   the references' cache: a second grade renders none (the
                                        JSON report's references counts), an edited view or
                                        solution shader renders again, old trees pruned, the
                                        cache private and anonymous, baked, raced by two graders
    grader_tests.py GRADER isolation    a broken exercise fails only its chapter: grading 05 never
                                        builds 09, and a failed run leaves no stale report
    grader_tests.py GRADER classroom    the GitHub Classroom workflow's commands, run locally in a
                                        folder laid out as a student repository and a pinned
                                        upstream copy

    grader_tests.py GRADER halves09     exercise 09 with only its C++ or only its GLSL done: each
                                        half passes its own check, the other names the field
    grader_tests.py GRADER course       ./shadelab course export --release 04-05: no solution
                                        line of a stripped exercise anywhere in the export, one
                                        commit; built and self-graded there with the README's
                                        command, the starters fail (05 naming 04 as the reason),
                                        the starters completed as their TODOs ask pass
    grader_tests.py GRADER course_complete
                                        every exercise released in an export, every starter
                                        completed as its TODOs ask: built there, every chapter
                                        graded, full marks
    grader_tests.py GRADER course_tests the course copy's own ./shadelab test (export 04-05): with
                                        the starters only "exercise NN not done yet" results
                                        besides passes; completed, all pass

GRADER is the shadelab_grade executable. Each command exits 0 when its checks hold.
"""
import html
import json
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path
from xml.etree import ElementTree

ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = ROOT / "chapters"
sys.path.insert(0, str(CHAPTERS))
import chapter_declaration  # noqa: E402  (the one reader of chapter.json)


def exercise_chapters():
    return sorted(p.name for p in CHAPTERS.iterdir() if (p / "exercise").is_dir())


def exercise_files(chapter):
    return sorted(p.name for p in (CHAPTERS / chapter / "exercise").iterdir()
                  if p.is_file() and p.name != "README.md")


def solution_submission(folder, chapters=None):
    """A submission made of the chapters' own (solution) files, laid out as NN_name/FILE."""
    for chapter in chapters or exercise_chapters():
        (folder / chapter).mkdir(parents=True, exist_ok=True)
        for name in exercise_files(chapter):
            shutil.copy(CHAPTERS / chapter / name, folder / chapter / name)
    return folder


def grade(grader, *args, out, hints=False):
    """Runs the grader (without hints, unless asked: they cost a first render of every known
    mistake); returns (exit code, the JSON report, its text output)."""
    extra = [] if hints else ["--no-hints"]
    run = subprocess.run([grader, *map(str, args), *extra, "--format", "text", "--out", str(out)],
                         capture_output=True, text=True, timeout=900)
    report_path = out / "report.json"
    report = json.loads(report_path.read_text()) if report_path.exists() else None
    return run.returncode, report, run.stdout + run.stderr


def chapter(report, name):
    return next(c for c in report["chapters"] if c["chapter"] == name)


class Checks:
    def __init__(self):
        self.failures = []

    def expect(self, condition, what):
        print(("ok   " if condition else "FAIL ") + what)
        if not condition:
            self.failures.append(what)

    def done(self, output=""):
        if self.failures and output:
            print("--- grader output ---\n" + output)
        return 1 if self.failures else 0


def test_solutions(grader, work):
    # An instructor's hidden view for chapter 06, graded like the rest but reported by name.
    hidden = work / "hidden/06_phong"
    hidden.mkdir(parents=True)
    shutil.copy(CHAPTERS / "06_phong/views/default.json", hidden / "secret_highlight.json")
    code, report, output = grade(grader, "--submission", solution_submission(work / "sub"),
                                 "--views", work / "hidden", out=work / "out")
    checks = Checks()
    checks.expect(code == 0, f"the solutions exit 0 (got {code})")
    for c in report["chapters"]:
        checks.expect(c["score"] == 1.0, f"{c['chapter']} scores 100% ({c['passed']}/{c['cases']})")
    secret = [r for r in chapter(report, "06_phong")["results"] if r["view"] == "secret_highlight"]
    checks.expect(len(secret) == 1 and secret[0]["hidden"] and secret[0]["passed"],
                  "the hidden view is graded")
    checks.expect(secret and "images" not in secret[0] and secret[0]["message"] == "passed",
                  "the hidden view is reported by name only")
    checks.expect(not (work / "out/06_phong/secret_highlight.actual.png").exists(),
                  "no image of the hidden view is written")
    return checks.done(output)


def test_starters(grader, work):
    code, report, output = grade(grader, out=work / "out")
    checks = Checks()
    checks.expect(code == 1, f"the starters exit 1 (got {code})")
    # Every chapter with an exercise, counted from the folders: an empty report passes nothing.
    graded = [c["chapter"] for c in report["chapters"]] if report else []
    expected = sorted(p.parent.name for p in CHAPTERS.glob("[0-9][0-9]_*/exercise"))
    checks.expect(expected and graded == expected,
                  f"every chapter with an exercise is graded ({len(graded)} of {len(expected)})")
    for c in report["chapters"] if report else []:
        checks.expect(c["score"] < 1.0, f"{c['chapter']} starter does not pass ({c['passed']}/{c['cases']})")
    return checks.done(output)


def edit(path, find, replace):
    text = path.read_text()
    assert text.count(find) == 1, f"{path}: '{find}' must occur once"
    path.write_text(text.replace(find, replace))


def test_formulas(grader, work):
    """The chapters' formula cases graded on the student's functions: a mistake the images
    cannot show (srgb_decode as pow(c, 2.2) is at most a few 255ths off in every view of chapter
    11) fails its formula cases, named by its hint; one in chapter 12 too. A C++ exercise's cases
    (03's) too, run by a probe built from the student's files: as written, where the transpose
    without the inverse fails and is named, and at inputs varied for the run, where the inverse
    without the transpose fails (03's graded cases as written are a diagonal stretch, whose
    inverse is its own transpose, and a singular matrix, where the fallback decides)."""
    sub = solution_submission(work / "sub")
    edit(sub / "11_textures_and_gamma/srgb.glsl",
         "return encoded <= 0.04045 ? encoded / 12.92 : pow((encoded + 0.055) / 1.055, 2.4);",
         "return pow(encoded, 2.2);")
    edit(sub / "12_cook_torrance/brdf.glsl", "return F0 + (1.0 - F0) * (x2 * x2 * x)",
         "return F0 + (1.0 - F0) * (x2 * x2)")
    solution_line_03 = "return glm::transpose(glm::inverse(linear));"
    edit(sub / "03_inverse_transpose/normal_matrix.cpp", solution_line_03,
         "return glm::transpose(linear);")
    code, report, output = grade(grader, "03", "11", "12", "--submission", sub,
                                 out=work / "out", hints=True)
    checks = Checks()
    checks.expect(code == 1 and report is not None, f"the mistakes fail (exit {code})")
    if report is None:
        return checks.done(output)
    for name, mistake, shown in (("11_textures_and_gamma", "pow(c, 2.2)", "srgb_decode("),
                                 ("12_cook_torrance", "fourth power", "F_Schlick("),
                                 ("03_inverse_transpose", "transpose without the inverse",
                                  "carried(")):
        results = chapter(report, name)["results"]
        formulas = [r for r in results if r["view"].startswith("formula_")]
        failing = [r for r in results if not r["passed"]]
        for r in failing:
            print(f"     {name}/{r['view']}: {r['message']} | hint: {r.get('hint', '')}")
        checks.expect(len(formulas) >= 2, f"{name}: {len(formulas)} formula cases graded")
        checks.expect(any(r["view"].startswith("formula_") for r in failing),
                      f"{name}: a formula case fails")
        checks.expect(all(mistake in r.get("hint", "") for r in failing
                          if r["view"].startswith("formula_")),
                      f"{name}: every failing formula case names the mistake ({mistake})")
        checks.expect(all(shown in r["message"] and " gave " in r["message"] and
                          "expected" in r["message"]
                          for r in failing if r["view"].startswith("formula_")),
                      f"{name}: the message says what {shown}...) gave and what was expected")
    # Right at the graded inputs as written, wrong in general: only the varied inputs show it.
    sub_03 = work / "sub_03"
    solution_submission(sub_03, ["03_inverse_transpose"])
    edit(sub_03 / "03_inverse_transpose/normal_matrix.cpp", solution_line_03,
         "return glm::inverse(linear);")
    code_03, report_03, output_03 = grade(grader, "03", "--submission", sub_03,
                                          out=work / "out_03", hints=True)
    formulas_03 = [r for r in chapter(report_03, "03_inverse_transpose")["results"]
                   if r["view"].startswith("formula_")] if report_03 else []
    for r in formulas_03:
        print(f"     03 inverse only/{r['view']}: {r['message']}")
    checks.expect(code_03 == 1 and any(not r["passed"] for r in formulas_03),
                  "03, the inverse without the transpose: a formula case fails")
    checks.expect(all("is right as written, but at this run's inputs" in r["message"]
                      for r in formulas_03 if not r["passed"]),
                  "03: each says it is right as written and wrong at the run's inputs, with them")
    views = [r for r in chapter(report, "11_textures_and_gamma")["results"]
             if not r["view"].startswith("formula_")]
    checks.expect(views and all(r["passed"] for r in views),
                  "11: every view passes (only the formulas can show pow(c, 2.2))")
    return checks.done(output + output_03)


def test_failures(grader, work):
    sub = solution_submission(work / "sub")
    # A C++ exercise that crashes, one that does not compile, a shader that does not compile,
    # one that never ends, one that writes NaN, a missing file, and (below) a disk filler and a
    # misnamed function.
    edit(sub / "01_flat_normals/face_normals.cpp", "const glm::vec3 perpendicular",
         "if (a.x > -1e30F) *static_cast<volatile int*>(nullptr) = 1;\n  const glm::vec3 perpendicular")
    edit(sub / "03_inverse_transpose/normal_matrix.cpp", "const float det =", "const float det = oops +")
    edit(sub / "02_smooth_normals/smooth.frag", "vec3 normal = normalize(v_normal);",
         "vec3 normal = normalize(v_normal)")
    # Mesa's llvmpipe caps a loop at 65535 iterations, so "endless" needs a heavy body to hang.
    heavy = "".join(f"    x = sin(x * 1.3 + {i}.0) + 2.0;\n" for i in range(64))
    edit(sub / "05_lambert/diffuse.glsl", "  return saturate(dot(normal, to_light))",
         "  float x = radiance.r + 1.0;\n  while (x > 0.0) {\n" + heavy + "  }\n"
         "  return min(x, 1.0) * saturate(dot(normal, to_light))")
    edit(sub / "04_ambient/ambient.glsl", "return ambient_color * surface_color;",
         "float zero = surface_color.r - surface_color.r;\n  return vec3(zero / zero);")
    (sub / "06_phong/specular.glsl").unlink()
    # A C++ exercise that tries to fill the disk: the file size limit stops it.
    edit(sub / "09_light_structs/light_buffer.cpp", "Light pack_light(const shadelab::LightSpec& spec) {",
         "Light pack_light(const shadelab::LightSpec& spec) {\n  if (FILE* f = std::fopen(\"big\", \"wb\")) {\n"
         "    static char block[1 << 20];\n    for (int i = 0; i < 4096; ++i) std::fwrite(block, 1, sizeof block, f);\n"
         "    std::fclose(f);\n  }")
    edit(sub / "09_light_structs/light_buffer.cpp", "#include <cstring>", "#include <cstdio>\n#include <cstring>")
    # A C++ exercise whose function is misnamed: it compiles, and the link fails where the
    # chapter's given code calls it.
    edit(sub / "10_light_culling/tile_bounds.cpp", "TileRange sphere_tiles(", "TileRange sphere_tile(")
    code, report, output = grade(grader, "--submission", sub, "--timeout", "4", out=work / "out")
    checks = Checks()
    checks.expect(code == 1, f"exit 1 when something fails (got {code})")
    messages = {c["chapter"]: c["results"][0]["message"] for c in report["chapters"]}
    for name, c in messages.items():
        print(f"     {name}: {c}")
    checks.expect("signal" in messages["01_flat_normals"] and
                  "Segmentation" in messages["01_flat_normals"], "a segfault is a failed test")
    checks.expect("does not compile" in messages["03_inverse_transpose"] and
                  str(sub / "03_inverse_transpose/normal_matrix.cpp") in messages["03_inverse_transpose"],
                  "a C++ compile error names the student's file and line")
    checks.expect("smooth.frag:" in messages["02_smooth_normals"] and "error" in messages["02_smooth_normals"]
                  or "smooth.frag" in chapter(report, "02_smooth_normals")["results"][0].get("details", ""),
                  "a GLSL compile error names the shader file and line")
    checks.expect("timed out" in messages["05_lambert"], "an endless shader loop times out")
    checks.expect("NaN or Inf" in messages["04_ambient"], "NaN is caught on the float target")
    checks.expect("missing" in messages["06_phong"] and "specular.glsl" in messages["06_phong"],
                  "a missing file is named")
    checks.expect("signal" in messages["09_light_structs"] and "File size" in messages["09_light_structs"],
                  "writing a huge file is stopped by the file size limit")
    checks.expect("undefined" in messages["10_light_culling"] and
                  "sphere_tiles" in messages["10_light_culling"],
                  "a link error names the missing function")
    for name in ("07_attenuation", "08_point_and_spot_lights"):
        checks.expect(chapter(report, name)["score"] == 1.0, f"{name} is still graded and passes")
    return checks.done(output)


def test_empty(grader, work):
    (work / "empty").mkdir()
    code, report, output = grade(grader, "--submission", work / "empty", out=work / "out")
    checks = Checks()
    checks.expect(code == 1, f"exit 1 (got {code})")
    checks.expect(report is not None and all(c["score"] == 0 for c in report["chapters"]),
                  "every chapter scores 0")
    checks.expect(all("missing" in c["results"][0]["message"] for c in report["chapters"]),
                  "each says what is missing")
    return checks.done(output)


def test_mutations(grader, work):
    """Every grader mutation graded as a submission (the solution with that one edit), with hints:
    mistakes must lose points, rewrites must not. For each mistake the catalogue's rates: caught,
    named by its own hint, named by another mistake's hint (a wrong hint, which fails the test),
    or no hint; a table per chapter and the totals. SHADELAB_MUTATION_CHAPTERS="10 12" grades
    only those chapters (the hints render every known mistake once: slow on a small machine)."""
    only = os.environ.get("SHADELAB_MUTATION_CHAPTERS", "").split()
    cases = [{**case, "chapter": name} for name, data in chapter_declaration.chapters(CHAPTERS)
             for case in chapter_declaration.grader_mutations(data)
             if not only or any(name.startswith(o.zfill(2)) or name == o for o in only)]
    # One grading round per case number: chapters are independent, so a round grades one case
    # of every chapter at once.
    rounds = {}
    for case in cases:
        rounds.setdefault(case["chapter"], []).append(case)
    count = max(len(v) for v in rounds.values())
    tally = {"mistake": [0, 0], "rewrite": [0, 0]}
    false_hints = 0  # hints given for a correct rewrite
    rates = {}  # chapter -> the mistakes' counts: caught, right hint, wrong hint, no hint
    checks = Checks()
    outputs = ""
    # Every round is one "student" of a batch: the references are rendered once, and two
    # rounds are graded at a time (with hints, so that their rates are measured too).
    klass = work / "class"
    for i in range(count):
        batch = [v[i] for v in rounds.values() if i < len(v)]
        sub = solution_submission(klass / f"round{i:02d}", [c["chapter"] for c in batch])
        for case in batch:
            edit(sub / case["chapter"] / case["file"], case["find"], case["replace"])
    run = subprocess.run([grader, *rounds.keys(), "--batch", str(klass), "-j", "2", "--timeout",
                          "20", "--out", str(work / "out")], capture_output=True, text=True,
                         timeout=3000)
    outputs += run.stdout + run.stderr
    for i in range(count):
        batch = [v[i] for v in rounds.values() if i < len(v)]
        report_path = work / "out" / "students" / f"round{i:02d}" / "report.json"
        report = json.loads(report_path.read_text()) if report_path.exists() else None
        if report is None or not report["chapters"]:
            checks.expect(False, f"round {i}: the grader wrote no report")
            continue
        for case in batch:
            result = chapter(report, case["chapter"])
            caught = result["score"] < 1.0
            kind = case["kind"]
            good = caught if kind == "mistake" else not caught
            tally[kind][0] += good
            tally[kind][1] += 1
            verdict = "caught" if caught else "accepted"
            hints = [r.get("hint", "") for r in result["results"] if not r["passed"]]
            if kind == "mistake":
                row = rates.setdefault(case["chapter"], {"mistakes": 0, "caught": 0, "right": 0,
                                                         "wrong": 0, "none": 0})
                row["mistakes"] += 1
                row["caught"] += caught
                named = hint_verdict(case["what"], hints)
                row[named] += 1
                if named != "right":
                    given = [f"{r['view']}: {r['hint']}" for r in result["results"]
                             if not r["passed"] and r.get("hint")]
                    print(f"     {named} hint: '{case['what']}' ({case['chapter']}): {given}")
                checks.expect(named != "wrong",
                              f"{case['chapter']}: no other mistake's hint for '{case['what']}'")
                for r in result["results"]:
                    if not r["passed"] and r["view"] in heat_map_views(case["chapter"]):
                        checks.expect("lights per tile" in r.get("explanation", ""),
                                      f"{case['chapter']}/{r['view']}: a heat map's feedback "
                                      f"counts lights per tile: {r.get('explanation', '')!r} "
                                      f"({r['message']})")
            if kind == "rewrite":
                false_hints += sum(1 for h in hints if h)
            checks.expect(good, f"{case['chapter']}: {kind} '{case['what']}' {verdict} "
                                f"({result['passed']}/{result['cases']})")
    print(f"mutation suite: mistakes caught {tally['mistake'][0]}/{tally['mistake'][1]}, "
          f"rewrites accepted {tally['rewrite'][0]}/{tally['rewrite'][1]}")
    print(rates_table(rates))
    total = {k: sum(r[k] for r in rates.values()) for k in ("mistakes", "right", "caught")}
    rate = total["right"] / total["caught"] if total["caught"] else 0.0
    print(f"hints: {total['right']}/{total['caught']} caught mistakes named by their own hint "
          f"({100 * rate:.0f}%), {false_hints} hints on correct rewrites")
    checks.expect(rate >= 0.9, f"a hint names at least 90% of the caught mistakes ({100 * rate:.0f}%)")
    checks.expect(false_hints == 0, f"no hint is given for a correct rewrite ({false_hints})")
    return checks.done(outputs)


def hint_verdict(what, hints):
    """How the failing cases' hints name a mistake whose hint is `what`: "wrong" when any names
    another mistake (a student sent the wrong way), else "right" when one names it, else "none"."""
    given = {h for h in hints if h}
    if given - {what}:
        return "wrong"
    return "right" if what in given else "none"


def heat_map_views(chapter_name):
    """The chapter's views whose image is a heat map of lights per tile ("output": "heat_map")."""
    views = set()
    for path in (CHAPTERS / chapter_name / "views").glob("*.json"):
        options = json.loads(path.read_text()).get("options", {})
        if options.get("output") == "heat_map":
            views.add(path.stem)
    return views


def rates_table(rates):
    """The catalogue's rates, one row per chapter and the totals, as a Markdown table."""
    lines = ["| chapter | mistakes | caught | right hint | wrong hint | no hint |",
             "|---|---:|---:|---:|---:|---:|"]
    rows = list(sorted(rates.items()))
    rows.append(("total", {k: sum(r[k] for r in rates.values())
                           for k in ("mistakes", "caught", "right", "wrong", "none")}))
    for name, r in rows:
        lines.append(f"| {name} | {r['mistakes']} | {r['caught']} | {r['right']} | {r['wrong']} "
                     f"| {r['none']} |")
    return "\n".join(lines)


def newest(folder):
    return max(p.stat().st_mtime for p in folder.rglob("*"))


def test_batch(grader, work):
    klass = work / "class"
    solution_submission(klass / "ada", ["01_flat_normals", "04_ambient"])
    (klass / "bob" / "04_ambient").mkdir(parents=True)  # bob only started chapter 04
    shutil.copy(CHAPTERS / "04_ambient/exercise/ambient.glsl", klass / "bob/04_ambient")
    args = ["01", "04", "--batch", klass, "-j", "2", "--no-hints"]
    env = dict(os.environ, SHADELAB_REFERENCE_CACHE=str(work / "cache"))
    first = subprocess.run([grader, *map(str, args), "--out", str(work / "out")],
                           capture_output=True, text=True, timeout=900, env=env)
    second = subprocess.run([grader, *map(str, args), "--out", str(work / "out")],
                            capture_output=True, text=True, timeout=900, env=env)
    checks = Checks()
    book = (work / "out/gradebook.csv").read_text().splitlines()
    print("\n".join("     " + line for line in book))
    checks.expect(first.returncode == 0, "the batch runs")
    checks.expect(book[0] == "student,score,max_score,01_flat_normals,04_ambient,note,commit",
                  "gradebook header")
    checks.expect(book[1].startswith("ada,2,2"), "ada scores 2 of 2")
    checks.expect(book[2].startswith("bob,") and not book[2].startswith("bob,2"), "bob does not")
    checks.expect("graded 2" in first.stdout, "the first run grades both")
    checks.expect("graded 0, up to date 2" in second.stdout, "the second run grades nobody again")
    views = sum(len(list((CHAPTERS / c / "views").glob("*.json")))
                for c in ("01_flat_normals", "04_ambient"))
    checks.expect(f"references: {views} rendered, 0 from the cache" in first.stdout and
                  f"references: 0 rendered, {views} from the cache" in second.stdout,
                  "the first run renders the references once for the class, the second none")
    for student in ("ada", "bob"):
        checks.expect((work / "out/students" / student / "report.html").exists(),
                      f"{student} has a report in OUT/students/{student}/")
    return checks.done(first.stdout + first.stderr + second.stdout)


def test_gradescope(grader, work):
    root = work / "autograder"
    solution_submission(root / "submission", ["01_flat_normals", "05_lambert"])
    # The image's source folder, whose ./shadelab build is done already (this build): setup.sh
    # then only bakes the references, into SOURCE/build/reference-cache.
    source = root / "source"
    source.mkdir()
    (source / "shadelab").write_text("#!/bin/sh\n# built already: the grader under test\n")
    (source / "shadelab").chmod(0o755)
    env = dict(os.environ, AUTOGRADER_ROOT=str(root),
               SHADELAB_GRADER=str(Path(grader).resolve()), SHADELAB_CHAPTERS="01 05")
    env.pop("SHADELAB_REFERENCE_CACHE", None)
    setup = subprocess.run(["bash", str(ROOT / "grader/gradescope/setup.sh")], env=env,
                           capture_output=True, text=True, timeout=900)
    run = subprocess.run(["bash", str(ROOT / "grader/gradescope/run_autograder")], env=env,
                         capture_output=True, text=True, timeout=900)
    checks = Checks()
    views = sum(len(list((CHAPTERS / c / "views").glob("*.json")))
                for c in ("01_flat_normals", "05_lambert"))
    checks.expect(setup.returncode == 0 and f"references: {views} rendered" in setup.stdout,
                  f"setup.sh bakes the {views} references ({setup.returncode}: "
                  f"{(setup.stdout + setup.stderr)[-500:]})")
    checks.expect(stat.S_IMODE((source / "build/reference-cache").stat().st_mode) == 0o700,
                  "into a private folder beside the build")
    report_path = root / "results/shadelab/report.json"
    counts = json.loads(report_path.read_text()).get("references") if report_path.exists() else None
    checks.expect(counts == {"rendered": 0, "from_cache": views, "given": 0},
                  f"run_autograder renders no reference ({counts})")
    results_path = root / "results/results.json"
    checks.expect(results_path.exists(), "results/results.json is written")
    if results_path.exists():
        results = json.loads(results_path.read_text())
        checks.expect(set(results) >= {"score", "execution_time", "tests"}, "top-level keys")
        checks.expect(results["score"] == 20.0, f"score 20 of 20 (got {results['score']})")
        # Each chapter is a test with its points, each view one with a status and no points.
        chapters = [t for t in results["tests"] if "/" not in t["name"]]
        views = [t for t in results["tests"] if "/" in t["name"]]
        checks.expect([t["name"] for t in chapters] == ["01_flat_normals", "05_lambert"] and
                      all(t["score"] == t["max_score"] == 10.0 for t in chapters),
                      "one test of 10 points per chapter")
        checks.expect(sum(t["score"] for t in chapters) == results["score"],
                      "the total is the sum of the chapters' points")
        checks.expect(views and all(set(t) == {"name", "status", "output", "visibility"} and
                                    t["status"] == "passed" for t in views),
                      "each view is a test with name, status, output and visibility")
    return checks.done(run.stdout + run.stderr)


def test_references(grader, work):
    cache = work / "cache"
    sub = solution_submission(work / "sub", ["04_ambient"])
    hidden = work / "hidden"
    (hidden / "04_ambient").mkdir(parents=True)
    view = json.loads((CHAPTERS / "04_ambient/views/default.json").read_text())
    (hidden / "04_ambient/secret_corner.json").write_text(json.dumps(view))
    views = len(list((CHAPTERS / "04_ambient/views").glob("*.json"))) + 1
    checks = Checks()
    outputs = []

    def run(name, *extra, into=cache):
        code, report, output = grade(grader, "04", "--submission", sub, "--views", hidden,
                                     "--reference-cache", into, *extra, out=work / name)
        outputs.append(f"--- {name}\n{output[-3000:]}")
        counts = report.get("references") if report else None
        checks.expect(code == 0 and report["score"] == 1, f"{name}: 04 passes (exit {code})")
        return counts

    def trees(folder=cache):
        return sorted(p.name for p in folder.iterdir())

    first = run("first")
    checks.expect(first == {"rendered": views, "from_cache": 0, "given": 0},
                  f"the first grade renders all {views} references ({first})")
    second = run("second")
    checks.expect(second == {"rendered": 0, "from_cache": views, "given": 0},
                  f"a second grade renders none, all {views} from the cache ({second})")
    checks.expect(stat.S_IMODE(cache.stat().st_mode) == 0o700, "the cache is private (0700)")
    names = [str(p.relative_to(cache)) for p in cache.rglob("*")]
    checks.expect(not any(word in n for n in names for word in ("secret", "corner", "default")),
                  f"no entry is named after a view ({names[:4]})")
    tree = trees()
    entries = [p for p in cache.rglob("image.pfm")]
    checks.expect(len(tree) == 1 and len(entries) == views and
                  all(p.with_suffix(".seconds").exists() for p in entries),
                  f"one tree, an image and its time per view ({tree}, {len(entries)})")

    # Five older trees (another solution's, say): storing keeps the newest four with this one.
    for number in range(5):
        old = cache / f"{number:016x}"
        old.mkdir()
        os.utime(old, (1e9 + number, 1e9 + number))
    view["camera"]["position"][0] += 0.5
    (hidden / "04_ambient/secret_corner.json").write_text(json.dumps(view))
    edited = run("view_edited")
    checks.expect(edited == {"rendered": 1, "from_cache": views - 1, "given": 0},
                  f"an edited view renders itself alone ({edited})")
    kept = trees()
    checks.expect(len(kept) == 4 and tree[0] in kept and "0000000000000004" in kept and
                  "0000000000000000" not in kept, f"the four newest trees are kept ({kept})")

    # A solution shader edited (a comment appended, removed again at once): a new tree.
    shader = CHAPTERS / "04_ambient/ambient.frag"
    original = shader.read_bytes()
    try:
        shader.write_bytes(original + b"\n// grader_tests.py references: an edited solution\n")
        changed = run("shader_edited")
    finally:
        shader.write_bytes(original)
    checks.expect(changed == {"rendered": views, "from_cache": 0, "given": 0},
                  f"an edited solution shader renders every reference again ({changed})")
    back = run("shader_back")
    checks.expect(back == {"rendered": 0, "from_cache": views, "given": 0},
                  f"the solution as it was finds its tree again ({back})")
    off = run("off", "--no-reference-cache")
    checks.expect(off == {"rendered": views, "from_cache": 0, "given": 0},
                  f"--no-reference-cache renders every reference ({off})")

    # Baked ahead (a Gradescope image's setup), then graded with none rendered.
    baked = work / "baked"
    bake = subprocess.run([grader, "04", "--views", str(hidden), "--reference-cache", str(baked),
                           "--bake-references"], capture_output=True, text=True, timeout=900)
    checks.expect(bake.returncode == 0 and f"references: {views} rendered" in bake.stdout,
                  f"--bake-references renders them ({bake.returncode}: {bake.stdout.strip()})")
    after = run("after_bake", into=baked)
    checks.expect(after is not None and after["rendered"] == 0, f"then none is rendered ({after})")
    every = sum(len(list((CHAPTERS / c / "views").glob("*.json"))) for c in exercise_chapters())
    bake = subprocess.run([grader, "--reference-cache", str(baked), "--bake-references"],
                          capture_output=True, text=True, timeout=900)
    checks.expect(bake.returncode == 0 and f"references: {every - views + 1} rendered, "
                  f"{views - 1} already" in bake.stdout,
                  f"with no chapter named it bakes every chapter's {every} views, 04's from before "
                  f"({bake.returncode}: {bake.stdout.strip()})")

    # Two graders racing on an empty cache: both finish, and every entry is whole.
    raced = work / "raced"
    both = [subprocess.Popen([grader, "04", "--submission", str(sub), "--views", str(hidden),
                              "--reference-cache", str(raced), "--no-hints", "--format", "json",
                              "--out", str(work / f"race{n}")],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            for n in (1, 2)]
    ends = [p.communicate(timeout=900) for p in both]
    checks.expect(all(p.returncode == 0 for p in both),
                  f"two graders at once both pass ({[p.returncode for p in both]}: "
                  f"{[e[1][-300:] for e in ends]})")
    images = list(raced.rglob("image.pfm"))
    checks.expect(len(images) == views and not list(raced.glob(".incoming-*")) and
                  all(p.with_suffix(".seconds").exists() for p in images),
                  f"the raced cache holds {views} whole entries and no half-written one "
                  f"({len(images)})")
    return checks.done("\n".join(outputs))


def test_isolation(grader, work):
    sub = solution_submission(work / "sub", ["05_lambert", "09_light_structs"])
    edit(sub / "09_light_structs/light_buffer.cpp", "Light pack_light(", "Light pack_light(oops ")
    checks = Checks()
    code, report, output = grade(grader, "05", "--submission", sub, out=work / "only05")
    checks.expect(code == 0 and report["chapters"][0]["score"] == 1.0,
                  f"grading 05 with a broken 09 next to it passes ({code})")
    checks.expect("09_light_structs" not in output and "light_buffer" not in output,
                  "grading 05 never builds 09")
    code, report, output = grade(grader, "05", "09", "--submission", sub, out=work / "both")
    checks.expect(code == 1 and chapter(report, "05_lambert")["score"] == 1.0,
                  "graded together, 05 still passes")
    message = chapter(report, "09_light_structs")["results"][0]["message"]
    checks.expect("does not compile" in message and "light_buffer.cpp" in message,
                  f"09 fails with its own compile error: {message}")
    # A run that cannot grade (a hidden view the solution cannot render) must not leave the
    # earlier report in place looking current.
    hidden = work / "hidden/05_lambert"
    hidden.mkdir(parents=True)
    (hidden / "broken.json").write_text('{"camera": {"fov": 1000}}\n')
    code, report, output = grade(grader, "05", "--submission", sub, "--views", work / "hidden",
                                 out=work / "only05")
    checks.expect(code == 2, f"the failed run exits 2 ({code})")
    text = (work / "only05/report.txt").read_text()
    checks.expect(text.startswith("no grade: grading failed"), f"the old report is replaced: {text[:80]}")
    checks.expect(not (work / "only05/report.html").exists(), "no stale HTML report is left")
    return checks.done(output)


def test_halves09(grader, work):
    """Exercise 09's GLSL struct and C++ packing, each done without the other: each half earns
    its own check, and the other one's names a field and its offset."""
    checks = Checks()
    outputs = ""
    for done, starter, passes, fails, named in (
            ("light_buffer.cpp", "light_block.glsl", "cpp_packing", "struct_layout", "offset"),
            ("light_block.glsl", "light_buffer.cpp", "struct_layout", "cpp_packing", "range")):
        sub = solution_submission(work / done, ["09_light_structs"])
        shutil.copy(CHAPTERS / "09_light_structs/exercise" / starter, sub / "09_light_structs")
        code, report, output = grade(grader, "09", "--submission", sub, out=work / f"out-{done}")
        outputs += output
        results = {r["view"]: r for r in chapter(report, "09_light_structs")["results"]}
        checks.expect(results[passes]["passed"], f"only {done} done: {passes} passes")
        checks.expect(not results[fails]["passed"] and named in results[fails].get("details", ""),
                      f"only {done} done: {fails} fails, naming a {named}: "
                      f"{results[fails].get('details', '')[:200]!r}")
    return checks.done(outputs)


def test_classroom(grader, work):
    """The workflow's own commands, in order, as GitHub Actions would run them."""
    import re
    workflow = (ROOT / ".github/workflows/classroom.yml").read_text()
    prepare = re.search(r"run: (bash upstream/grader/classroom/prepare .*)", workflow).group(1)
    steps = re.findall(r"test-name: (\S+)\n\s+command: (.*)\n\s+timeout: (\d+)\n"
                       r"\s+max-score: (\d+)", workflow)
    runners = re.search(r"runners: (.*)", workflow).group(1).split(",")
    checks = Checks()
    checks.expect([s[0] for s in steps] == exercise_chapters(),
                  "one command-grader step per chapter with an exercise")
    checks.expect(len(runners) == len(steps), "the reporter reads every step")
    checks.expect("checks: write" in workflow, "the workflow may write check runs")
    # The student's repository: 01 and 04 done, 06 "solved" by editing the solution to the
    # starter (graded against the pinned copy, it still fails), every other exercise deleted.
    student = work / "student"
    for chapter in ("01_flat_normals", "04_ambient", "06_phong"):
        shutil.copytree(CHAPTERS / chapter, student / "chapters" / chapter)
    for chapter in ("01_flat_normals", "04_ambient"):
        for name in exercise_files(chapter):
            shutil.copy(CHAPTERS / chapter / name, student / "chapters" / chapter / "exercise" / name)
    shutil.copy(CHAPTERS / "06_phong/exercise/specular.glsl", student / "chapters/06_phong/specular.glsl")
    # The pinned upstream copy: this checkout, already built.
    (work / "upstream").symlink_to(ROOT)
    run = subprocess.run(prepare, shell=True, cwd=work, capture_output=True, text=True,
                         timeout=900)
    checks.expect(run.returncode == 0, f"the prepare step succeeds ({run.stderr[-500:]})")
    points = 0
    total = 0
    outputs = ""
    env = dict(os.environ, SHADELAB_GRADE_ARGS="--no-hints")
    for name, command, minutes, max_score in steps:
        step = subprocess.run(command, shell=True, cwd=work, capture_output=True, text=True,
                              timeout=60 * int(minutes), env=env)
        outputs += step.stdout + step.stderr
        total += int(max_score)
        points += int(max_score) if step.returncode == 0 else 0
        print(f"     {name}: exit {step.returncode}")
    checks.expect(total == 10 * len(exercise_chapters()), f"the total is fixed: {total}")
    checks.expect(points == 20, f"01 and 04 earn their points, nothing else does ({points}/{total})")
    return checks.done(outputs)


def solution_only_lines(chapters):
    """Per stripped exercise file, the lines of its solution (stripped of spaces, 16 characters
    or more) that no other file of the repository holds, even within a longer line, but the
    places the export rewrites (the book's pages, chapter.json's mutations): text that must not
    reach a student. (A line shipped elsewhere too, as given code, is not the answer; what an
    export does not hide, the maths in C++, book/grading.md says.)"""
    files = subprocess.run(["git", "-C", str(ROOT), "ls-files"], capture_output=True, text=True,
                           check=True).stdout.split()
    solutions = {f"chapters/{c}/{f}" for c in chapters for f in exercise_files(c)}
    rewritten = {n for n in files if n.startswith("book/") or n.endswith("chapter.json")}
    elsewhere = []
    for name in files:
        if name in solutions or name in rewritten or not (ROOT / name).is_file():
            continue
        try:
            elsewhere.append((ROOT / name).read_text())
        except UnicodeDecodeError:
            continue
    shipped = "\n".join(elsewhere)
    return {name: [line.strip() for line in (ROOT / name).read_text().splitlines()
                   if len(line.strip()) >= 16 and line.strip() not in shipped]
            for name in sorted(solutions)}


def exported_course(grader, name, *options):
    """A fresh course export under the build folder's test-output/NAME (there, so that a shared
    compiler cache (CCACHE_BASEDIR) serves its build: the same files at the same paths relative
    to its root), made with course_export.py OPTIONS; returns (the folder, the export's run)."""
    build_dir = Path(grader).resolve().parents[1]
    export = build_dir / "test-output" / name
    shutil.rmtree(export, ignore_errors=True)
    export.parent.mkdir(parents=True, exist_ok=True)
    run = subprocess.run([sys.executable, str(ROOT / "grader/course_export.py"), str(export),
                          "--source-root", str(ROOT), "--bin", str(build_dir / "bin"), *options],
                         capture_output=True, text=True, timeout=900)
    return export, run


def test_course(grader, work):
    """The course export, end to end: exported, searched for solution text, built and graded
    with the student README's command, then graded again with the solutions handed in."""
    checks = Checks()
    export, run = exported_course(grader, "course-export", "--release", "04-05")
    outputs = run.stdout + run.stderr
    checks.expect(run.returncode == 0, f"the export is written (exit {run.returncode})")
    if run.returncode != 0:
        return checks.done(outputs)
    course = json.loads((export / "course.json").read_text())
    checks.expect(course["released"] == ["04_ambient", "05_lambert"] and
                  course["solved"] == ["01_flat_normals", "02_smooth_normals",
                                       "03_inverse_transpose"],
                  f"04-05 released, 01-03 solved: {course['released']}, {course['solved']}")
    stripped = course["stripped"]
    # 1. No solution text of a stripped exercise anywhere: sources, book pages and the built
    #    site, chapter.json, and (one commit, nothing uncommitted) the git history.
    leaks = []
    texts = {}
    for path in export.rglob("*"):
        if ".git" in path.relative_to(export).parts or path.is_symlink() or not path.is_file():
            continue
        try:
            texts[path] = path.read_text()
        except UnicodeDecodeError:
            continue
        if path.suffix == ".html":  # the site's code is highlighted: one tag per token
            texts[path] = html.unescape(re.sub(r"<[^>]*>", "", texts[path]))
    searched = 0
    for name, lines in solution_only_lines(stripped).items():
        for line in lines:
            searched += 1
            leaks += [f"{p.relative_to(export)}: {line}" for p, t in texts.items() if line in t]
    checks.expect(searched > 20, f"{searched} solution-only lines searched for")
    checks.expect(not leaks, "no solution line in the export: " + "; ".join(leaks[:5]))
    for chapter_name in stripped:
        for file in exercise_files(chapter_name):
            link = export / "chapters" / chapter_name / file
            checks.expect(link.is_symlink() and os.readlink(link) == f"exercise/{file}",
                          f"chapters/{chapter_name}/{file} links to the student's exercise/{file}")
        mutations = chapter_declaration.load(export / "chapters" / chapter_name /
                                             "chapter.json")["mutations"]
        checks.expect(all(m["file"] not in exercise_files(chapter_name) for m in mutations),
                      f"{chapter_name}: no mutation entry on an exercise file is left")
    checks.expect((export / "book/site/index.html").is_file(), "the book is prebuilt")
    checks.expect("!solution" not in (export / "book/05_lambert.md").read_text(),
                  "book/05_lambert.md has no solution block")
    git = lambda *a: subprocess.run(["git", "-C", str(export), *a], capture_output=True,
                                    text=True).stdout.strip()
    checks.expect(git("rev-list", "--count", "HEAD") == "1" and git("status", "--porcelain") == "",
                  "a fresh history: one commit, nothing left out of it")
    # 2. The README's self-check on the starters: built there, the released chapters graded
    #    against the goldens, every one failing with words that say why.
    def self_check(*args):
        run = subprocess.run([str(export / "shadelab"), "grade", *args, "--format", "json"],
                             capture_output=True, text=True, timeout=1800, cwd=export)
        try:
            return run.returncode, json.loads(run.stdout), run.stderr
        except json.JSONDecodeError:
            return run.returncode, None, run.stdout + run.stderr
    code, report, output = self_check()
    outputs += output
    checks.expect(code == 1 and report is not None, f"the starters fail the self-check ({code})")
    if report is None:
        return checks.done(outputs)
    graded = [c["chapter"] for c in report["chapters"]]
    checks.expect(graded == ["04_ambient", "05_lambert"], f"the released chapters: {graded}")
    for result in report["chapters"]:
        # Some views pass with a starter (04's views without ambient light): the chapter fails.
        checks.expect(result["passed"] < result["cases"], f"{result['chapter']}: the starter "
                                                          f"fails ({result['passed']}/"
                                                          f"{result['cases']} pass)")
        failing = [r for r in result["results"] if not r["passed"]]
        checks.expect(all(r.get("explanation") for r in failing),
                      f"{result['chapter']}: every failing view says what is wrong")
    note = chapter(report, "05_lambert").get("note", "")
    checks.expect("04_ambient" in note and "fix that first" in note,
                  f"05 names the failing exercise 04 as a reason: {note!r}")
    code, alone, output = self_check("05")
    note = chapter(alone, "05_lambert").get("note", "") if alone else ""
    checks.expect("04_ambient" in note and "not graded in this run" in note,
                  f"05 alone asks for 04 to be graded too: {note!r}")
    # 3. The starters completed as their TODOs ask (into exercise/, as a student would):
    #    everything passes.
    checks.expect(complete_starters(export, course["released"], checks),
                  "the released starters are completed")
    code, report, output = self_check()
    outputs += output
    checks.expect(code == 0 and report is not None and report["all_passed"],
                  f"the completed starters pass the self-check ({code})")
    if checks.failures == []:
        shutil.rmtree(export, ignore_errors=True)
    return checks.done(outputs)


def complete_starters(export, chapters, checks):
    """Each starter of CHAPTERS in the export, completed exactly as its TODOs ask (every starter
    block replaced by its solution's lines, tools/starters.py --complete; the given code is the
    starter's own), written over the student's exercise/ files. True when every one was."""
    with tempfile.TemporaryDirectory(prefix="shadelab-completed-") as done:
        run = subprocess.run([sys.executable, str(ROOT / "tools/starters.py"), "--complete", done],
                             capture_output=True, text=True, timeout=120)
        checks.expect(run.returncode == 0, "tools/starters.py --complete: " +
                      (run.stdout + run.stderr).strip()[-300:])
        count = 0
        for chapter_name in chapters:
            for file in exercise_files(chapter_name):
                starter = export / "chapters" / chapter_name / "exercise" / file
                completed = Path(done) / chapter_name / file
                if not completed.is_file() or not starter.is_file():
                    return False
                # The export's starter is the repository's, so the completion fits it.
                checks.expect(starter.read_text() == (CHAPTERS / chapter_name / "exercise" /
                                                      file).read_text(),
                              f"{chapter_name}/exercise/{file}: the export's starter is the "
                              "repository's")
                shutil.copy(completed, starter)
                count += 1
        return count > 0


def test_course_complete(grader, work):
    """Every exercise of the course, from the first chapter to the last, done the way a student
    does it: exported with every exercise released (nothing solved), each starter completed as its
    TODOs ask, then built and graded in the export with the student README's command. Every
    chapter is graded, and every view, formula and check passes."""
    checks = Checks()
    export, run = exported_course(grader, "course-complete", "--no-book")
    outputs = run.stdout + run.stderr
    checks.expect(run.returncode == 0, f"the export is written (exit {run.returncode})")
    if run.returncode != 0:
        return checks.done(outputs)
    course = json.loads((export / "course.json").read_text())
    with_exercise = sorted(c.name for c in CHAPTERS.iterdir() if (c / "exercise").is_dir())
    checks.expect(course["released"] == with_exercise and course["solved"] == [],
                  f"every exercise released ({len(course['released'])} of "
                  f"{len(with_exercise)}), none solved")
    checks.expect(complete_starters(export, course["released"], checks),
                  "every starter is completed")
    done = subprocess.run([str(export / "shadelab"), "grade", "--format", "json"],
                          capture_output=True, text=True, timeout=3000, cwd=export)
    outputs += done.stderr
    try:
        report = json.loads(done.stdout)
    except json.JSONDecodeError:
        checks.expect(False, f"the self-check writes a report (exit {done.returncode})")
        return checks.done(outputs + done.stdout)
    graded = [c["chapter"] for c in report["chapters"]]
    checks.expect(graded == with_exercise, f"every chapter graded: {', '.join(graded)}")
    for result in report["chapters"]:
        failing = [r.get("view", r.get("name", "?")) for r in result["results"]
                   if not r["passed"]]
        checks.expect(result["cases"] > 0 and result["passed"] == result["cases"],
                      f"{result['chapter']}: {result['passed']}/{result['cases']} "
                      + (f"(failing: {', '.join(map(str, failing))})" if failing else "pass"))
    checks.expect(done.returncode == 0 and report["all_passed"],
                  f"full marks (exit {done.returncode})")
    if checks.failures == []:
        shutil.rmtree(export, ignore_errors=True)
    return checks.done(outputs)


def course_ctest(export, *args, name):
    """`./shadelab test ARGS` in the course copy EXPORT (it builds there first): (exit code,
    {test name: (status, output)} from CTest's JUnit file, the run's output). Status is CTest's:
    run (passed), fail, disabled, notrun (skipped)."""
    junit = export / "build" / f"ctest-{name}.xml"
    junit.unlink(missing_ok=True)
    run = subprocess.run([str(export / "shadelab"), "test", *args, "--output-junit", str(junit)],
                         capture_output=True, text=True, timeout=3000, cwd=export)
    results = {}
    if junit.is_file():
        for case in ElementTree.parse(junit).getroot().iter("testcase"):
            results[case.get("name")] = (case.get("status"), case.findtext("system-out") or "")
    return run.returncode, results, run.stdout + run.stderr


def test_course_tests(grader, work):
    """A course copy's own tests (`./shadelab test` there), in the states a student sees. With
    the starters in place every test passes but those of the exercises not done (04, 05) and not
    released (06-12), which wait for them: disabled, with one skipped "exercise NN not done yet"
    (or "not released yet") each. An exercise file edited but wrong fails its tests. With the
    released starters completed as their TODOs ask, 04's and 05's tests run and pass, and only
    "not released yet" is left. No test of the copy reads solution text, so bench/smoke passes
    in both states, and the tests of the starter as handed out (pack_starter) are not there."""
    checks = Checks()
    export, run = exported_course(grader, "course-tests", "--release", "04-05", "--no-book")
    outputs = run.stdout + run.stderr
    checks.expect(run.returncode == 0, f"the export is written (exit {run.returncode})")
    if run.returncode != 0:
        return checks.done(outputs)
    course = json.loads((export / "course.json").read_text())
    released = course["released"]
    later = [c for c in course["stripped"] if c not in released]
    waiting = {f"exercise {c[:2]} not done yet" for c in released} | \
              {f"exercise {c[:2]} not released yet" for c in later}

    def summary(results, status):
        return sorted(n for n, (s, _) in results.items() if s == status)

    # 1. The starters as exported.
    code, results, output = course_ctest(export, name="starters")
    outputs += output
    checks.expect(code == 0 and results, f"with the starters, ./shadelab test passes (exit "
                                         f"{code}, {len(results)} tests)")
    failed = summary(results, "fail")
    checks.expect(not failed, f"no test fails with the starters: {failed[:8]}")
    skipped = set(summary(results, "notrun"))
    checks.expect(skipped == waiting, "the skipped tests are the exercises waiting, one each: "
                                      f"{sorted(skipped)}")
    disabled = summary(results, "disabled")
    checks.expect(len(disabled) > 0, f"{len(disabled)} tests of those chapters wait (disabled)")
    held = [n for n in disabled if re.search(r"(^|/)(0[1-3])_", n)]
    checks.expect(not held, f"the solved chapters' tests are not held back: {held[:5]}")
    passed = summary(results, "run")
    for name in ("golden/03_inverse_transpose/default", "bench/smoke"):
        checks.expect(name in passed, f"{name} runs and passes with the starters")
    checks.expect(not any("pack_starter" in n for n in results),
                  "no test of the starter as handed out (layout/09_light_structs/pack_starter)")
    note = results.get("exercise 04 not done yet", ("", ""))[1]
    checks.expect("chapters/04_ambient/exercise/ambient.glsl" in note and "05_lambert" in note,
                  f"04's result names its file and the chapters waiting for it: {note.strip()!r}")

    # 2. An exercise edited but wrong: its tests run again, and fail.
    started = export / "chapters/04_ambient/exercise/ambient.glsl"
    handed_out = started.read_text()
    started.write_text(handed_out + "// started, not finished\n")
    code, results, output = course_ctest(export, "-L", "04_ambient", name="started")
    checks.expect(code != 0 and summary(results, "fail"),
                  f"04 edited but still wrong: its tests fail ({len(summary(results, 'fail'))} "
                  f"failed, exit {code})")
    checks.expect("exercise 04 not done yet" not in results, "04 is no longer 'not done yet'")
    started.write_text(handed_out)

    # 3. The released starters completed as their TODOs ask.
    checks.expect(complete_starters(export, released, checks),
                  "the released starters are completed")
    code, results, output = course_ctest(export, name="completed")
    outputs += output
    failed = summary(results, "fail")
    checks.expect(code == 0 and results and not failed,
                  f"with 04 and 05 done, ./shadelab test passes (exit {code}, failed: "
                  f"{failed[:8]})")
    skipped = set(summary(results, "notrun"))
    checks.expect(skipped == waiting - {f"exercise {c[:2]} not done yet" for c in released},
                  f"only the unreleased exercises wait: {sorted(skipped)}")
    passed = summary(results, "run")
    ran = [n for n in passed if "/04_ambient/" in n or "/05_lambert/" in n]
    checks.expect(len(ran) >= 8, f"04's and 05's tests ran and passed ({len(ran)})")
    checks.expect("bench/smoke" in passed, "bench/smoke passes with the student's brdf.glsl")
    if checks.failures == []:
        shutil.rmtree(export, ignore_errors=True)
    return checks.done(outputs)


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    grader, command = sys.argv[1], sys.argv[2]
    test = globals().get("test_" + command)
    if test is None:
        print(__doc__)
        return 2
    with tempfile.TemporaryDirectory(prefix="shadelab-grader-") as work:
        return test(grader, Path(work))


if __name__ == "__main__":
    sys.exit(main())
