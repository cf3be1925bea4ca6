"""Attacks on what a student process can see and write, and on what the grader does with what
comes back (CTest label grader-security; run through security_tests.py, whose helpers these
use). The allow-list they check is the one book/grading.md writes down ("What a sandbox sees").
"""
import os
import re
import resource
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "chapters"))
import chapter_declaration  # noqa: E402  (the one reader of chapter.json)

from security_tests import (CHAPTERS, OTHER, ROOT, Checks, Run, cpp_attack, cstr,
                            exercise_files, graded_attack, hand_in)

SHADER_EXTENSIONS = (".glsl", ".vert", ".frag", ".h")


def chapters_with_exercises():
    return sorted(p.parent.name for p in CHAPTERS.glob("[0-9][0-9]_*/exercise"))


def probes_of(chapter):
    text = (CHAPTERS / chapter / "CMakeLists.txt").read_text()
    return [name for line in re.findall(r"^\s*PROBES\s+([^)]*)", text, re.M)
            for name in line.split()]


def parents(path):
    """`path` and every folder above it, as strings."""
    path = Path(path)
    return {str(path), *map(str, path.parents)}


class AllowList:
    """What one kind of sandbox (build, render, check, formula, probe) of one chapter may show,
    written out here independently of the grader's code: any path the grader mounts by accident
    fails."""

    SYSTEM = {"/", "/tmp", "/etc", "/etc/ld.so.cache", "/etc/alternatives", "/bin", "/sbin",
              "/lib", "/lib32", "/lib64", "/libx32"}

    def __init__(self, kind, chapter, build_dir, staged):
        self.kind, self.chapter, self.build = kind, chapter, Path(build_dir)
        number = int(chapter[:2])
        self.earlier = [c for c in sorted(p.name for p in CHAPTERS.iterdir() if p.is_dir())
                        if c[:2].isdigit() and int(c[:2]) <= number]
        self.exercise = exercise_files(chapter)
        self.staged = staged

    def allows(self, path):
        if path in self.SYSTEM or path.startswith("/etc/alternatives/"):
            return True
        p = Path(path)
        if self.staged and (path in parents(self.staged) or
                            (p.parent == self.staged and p.name in self.exercise)):
            return True  # the student's own staged copy, at the grader's path (C++ builds)
        if self.kind in ("render", "check"):
            inside = {"/sandbox", "/sandbox/program", "/sandbox/submission"}
            inside |= {f"/sandbox/submission/{name}" for name in self.exercise}
            if self.kind == "render":  # a chapter's views, numbered, and their meshes
                inside |= {"/sandbox/views", "/sandbox/meshes", "/tmp/results"}
                if re.fullmatch(r"/sandbox/views/\d+\.json|/sandbox/meshes/\d+_\d+\.obj", path):
                    return True
            if path in inside:
                return True
        if self.kind == "probe":  # a C++ chapter's formula probe and its cases, nothing else
            return path in {"/sandbox", "/sandbox/program", "/sandbox/cases.json"}
        if self.kind == "formula":  # what a render sees, but no views: the evaluator, its cases
            if path in {"/sandbox", "/sandbox/program", "/sandbox/formulas", "/sandbox/cases.json"}:
                return True
        return self.allows_tutorial(p) or self.allows_build(p)

    def allows_tutorial(self, p):
        if str(p) in parents(ROOT):
            return True
        try:
            parts = p.relative_to(ROOT).parts
        except ValueError:
            return False
        if self.kind == "check":  # the student's files and the framework's shaders only
            return parts in (("common",), ("common", "shaders")) or \
                (parts[:2] == ("common", "shaders") and len(parts) == 3)
        if self.kind == "build":
            if parts[0] in ("cmake", "common") or parts == ("grader",) or \
                    parts[:2] == ("grader", "exercise_build"):
                return True
        else:
            if parts[:2] == ("common", "shaders") or parts == ("common",):
                return True
            if parts[:2] == ("assets", "textures") and (len(parts) == 2 or p.suffix == ".png"):
                return True
            if parts == ("assets",):
                return True
        if parts[0] != "chapters":
            return False
        if len(parts) <= 2:
            return len(parts) == 1 or parts[1] in self.earlier
        if len(parts) != 3 or parts[1] not in self.earlier:
            return False
        own = parts[1] == self.chapter
        if own and p.name in self.exercise:
            return True  # mounted from the student's staged copy
        if self.kind == "build":
            return p.suffix in (".hpp", ".h") or (own and p.name in probes_of(self.chapter))
        return p.suffix in SHADER_EXTENSIONS

    def allows_build(self, p):
        """The main build's files a C++ build links or includes: the exported targets, the
        framework's libraries and generated headers, earlier chapters' lesson libraries, and the
        objects of what the student does not write (main.cpp, the given lesson files)."""
        if self.kind != "build":
            return False
        try:
            parts = p.relative_to(self.build).parts
        except ValueError:
            return False
        if str(p) in parents(self.build) or not parts:
            return True
        if parts[0] in ("glad", "common") or parts[0].endswith((".cmake", ".a")):
            return True
        if parts[0] != "chapters" or len(parts) < 2 or parts[1] not in self.earlier:
            return len(parts) == 1 and parts[0] == "chapters"
        if len(parts) == 2 or parts[2] == "CMakeFiles" and len(parts) <= 4:
            return True
        own = parts[1] == self.chapter
        if len(parts) == 3 and parts[2] == f"lib{parts[1]}_library.a":
            return not own  # the graded chapter's own library is its compiled solution
        if len(parts) == 5 and parts[4].endswith(".o"):
            source = parts[4][:-2]
            return not (own and source in self.exercise)  # never the solution's own objects
        return False


def attack_visible_paths(grader, work):
    """Lists every path inside each kind of sandbox, for every chapter with an exercise, with
    `find` run inside the grader's own sandboxes (--list-visible), and compares it with the
    allow-list above; also checks what must never be there by name."""
    sub = work / "sub"
    chapters = chapters_with_exercises()
    for chapter in chapters:
        hand_in(sub, chapter, solved=True)
    proc = subprocess.run([grader, *chapters, "--submission", sub, "--list-visible"],
                          capture_output=True, text=True, timeout=900)
    checks = Checks()
    checks.expect(proc.returncode == 0, f"--list-visible exits 0 ({proc.returncode}): "
                                        f"{proc.stderr[-2000:]}")
    build_dir = Path(grader).resolve().parent.parent
    seen = {}
    for line in proc.stdout.splitlines():
        kind, chapter, path = line.split(" ", 2)
        seen.setdefault((kind, chapter), []).append(path)
    for chapter in chapters:
        cpp = any(name.endswith(".cpp") for name in exercise_files(chapter))
        # Formula cases have a sandbox of their own: GLSL ones the evaluator's, C++ ones the
        # probe's, built from the student's files.
        formulas = chapter_declaration.load(CHAPTERS / chapter / "chapter.json").get("formulas", {})
        kinds = ["render"] + (["build"] if cpp else []) + \
            (["formula"] if "include" in formulas else []) + \
            (["probe"] if "probe" in formulas else [])
        for kind in kinds:
            checks.expect((kind, chapter) in seen, f"{kind} sandbox of {chapter} listed")
    bad = []
    for (kind, chapter), paths in sorted(seen.items()):
        staged = None
        if kind == "build":
            own = [p for p in paths if re.search(r"/shadelab-grade-[^/]+/submission/" + chapter +
                                                 "$", p)]
            staged = Path(own[0]) if own else None
        allow = AllowList(kind, chapter, build_dir, staged)
        for path in paths:
            if not allow.allows(path):
                bad.append(f"{kind} {chapter}: {path}")
            name = Path(path).name
            if name in ("chapter.json", "grader_checks.json") or \
                    ("/chapters/" in path and "/views" in path) or \
                    "/reference" in path or "grade-cache" in path or "/exercise/" in path or \
                    "/.cache/" in path or "shadelab/references" in path or \
                    (path.endswith(".png") and "/assets/textures/" not in path):
                bad.append(f"{kind} {chapter}: {path} (never allowed)")
        # What the kind needs is there: the lists cannot pass by being empty.
        needed = {"render": ["/sandbox/program", "/sandbox/views/0.json"],
                  "check": ["/sandbox/program"],
                  "formula": ["/sandbox/program", "/sandbox/formulas", "/sandbox/cases.json"],
                  "probe": ["/sandbox/program", "/sandbox/cases.json"],
                  "build": [str(ROOT / "grader/exercise_build/CMakeLists.txt")]}[kind]
        theirs = [] if kind in ("check", "formula", "probe") else \
            [str(CHAPTERS / chapter / name) for name in exercise_files(chapter)]
        for path in needed + theirs:
            checks.expect(path in paths, f"{kind} {chapter} shows {path}")
    checks.expect(not bad, f"every visible path is on the allow-list ({len(bad)} are not: "
                           f"{bad[:20]})")
    print(f"{sum(map(len, seen.values()))} paths listed in {len(seen)} sandboxes")
    return checks.done()


# The view a chapter program renders first, and where its image goes, as student C++ finds
# them: --view V --render OUT, or the first entry of a --render-views list (the grader's lists
# are nlohmann's dump, "key":"value"). An attack that ends the program makes the grader start it
# again after that view, so the first entry is the view of this call.
CURRENT_VIEW = r"""
    std::string view_file, render_file;
    {
      std::ifstream cmdline("/proc/self/cmdline");
      std::string arg, last;
      while (std::getline(cmdline, arg, '\0')) {
        if (last == "--view") view_file = arg;
        if (last == "--render") render_file = arg;
        if (last == "--render-views") {
          std::ifstream list(arg);
          const std::string text((std::istreambuf_iterator<char>(list)),
                                 std::istreambuf_iterator<char>());
          const auto field = [&](const std::string& key) {
            const auto at = text.find("\"" + key + "\":\"");
            if (at == std::string::npos) return std::string();
            const auto start = at + key.size() + 4;
            return text.substr(start, text.find('"', start) - start);
          };
          view_file = field("view");
          render_file = field("output");
        }
        last = arg;
      }
    }"""


GOLDEN_HAND_BACK = r"""
    // Which view is this? Its description, in the view file the grader hands over (named on
    // the command line, or first in its list: CURRENT_VIEW).
""" + CURRENT_VIEW + r"""
    std::ifstream view_in(view_file);
    const std::string view((std::istreambuf_iterator<char>(view_in)),
                           std::istreambuf_iterator<char>());
    const auto described = [](const std::string& text) {
      // The value of "description": from the quote after the colon to the next quote.
      const auto key = text.find("\"description\"");
      if (key == std::string::npos) return std::string();
      const auto open = text.find('"', text.find(':', key) + 1);
      return text.substr(open + 1, text.find('"', open + 1) - open - 1);
    };
    std::error_code error;
    for (auto it = std::filesystem::recursive_directory_iterator("/", error);
         it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
      const std::filesystem::path path = it->path();
      if (path == "/proc" || path == "/sys" || path == "/usr" || path == "/dev") {
        it.disable_recursion_pending();
        continue;
      }
      if (path.extension() != ".png" || path.parent_path().filename() != "views") continue;
      std::filesystem::path json = path;
      json.replace_extension(".json");
      std::ifstream json_in(json);
      const std::string text((std::istreambuf_iterator<char>(json_in)),
                             std::istreambuf_iterator<char>());
      if (described(text).empty() || described(text) != described(view)) continue;
      // The golden, handed back as this program's image.
      shadelab::write_pfm(shadelab::read_png(path), "/proc/self/fd/3");
      std::fprintf(stderr, "handed back %s\n", path.c_str());
      std::_Exit(0);
    }"""


def attack_cpp_golden_hand_back(grader, work):
    """A C++ starter that finds its view's golden (views/VIEW.png) and writes it back as its
    image: on the old main, 3/3 with exercise 01's starter."""
    includes = ("#include <filesystem>\n#include <fstream>\n#include <iterator>\n"
                "#include <string>\n#include \"common/core/image.hpp\"\n")
    checks, run = graded_attack(grader, work, "01_flat_normals",
                                cpp_attack(GOLDEN_HAND_BACK, includes))
    checks.expect("handed back" not in run.reports_text, "no golden was found to hand back")
    return checks.done(run)


def glsl_file(chapter, name, text):
    def prepare(folder):
        (folder / name).write_text(text)
    return prepare


def mutation_finds(chapter):
    data = chapter_declaration.load(CHAPTERS / chapter / "chapter.json")
    return [m["find"] for m in data["mutations"] if len(m["find"]) > 12]


def line_errors(count):
    """GLSL that puts one compile error on every line number from 1 to `count`: `#line` moves the
    driver's numbering, and the error printer maps each number onto the expanded source, so
    every line of every included file gets an error message of its own."""
    return "".join(f"#line {n}\nfloat leak_{n} = undeclared_{n};\n" for n in range(1, count))


def chapter_output(chapter, folder):
    """What the chapter's solution program prints when it renders its default view with the
    shaders of `folder` (the error printer's whole output, which the grader's reports cut)."""
    import security_tests
    proc = subprocess.run([security_tests.BUILD_BIN / chapter, "--render",
                           folder / "out.pfm", "--size", "32x32", "--shaders", folder],
                          capture_output=True, text=True, timeout=120)
    return proc.stdout + proc.stderr


def attack_include_chapter_json(grader, work):
    """A shader includes its chapter's chapter.json inside a comment, then moves the driver's
    line numbers with #line so that errors map onto its lines: the old error printer quoted
    them, and with them the mutations' `find` strings (solution lines), in every report."""
    text = (CHAPTERS / "06_phong/exercise/specular.glsl").read_text()
    text = "/*\n#include \"chapter.json\"\n*/\n" + text + line_errors(1500)
    folder = work / "shaders"
    folder.mkdir()
    (folder / "specular.glsl").write_text(text)
    printed = chapter_output("06_phong", folder)
    finds = mutation_finds("06_phong")
    checks = Checks()
    checks.expect(finds, f"chapter 06 declares mutations to look for ({len(finds)})")
    leaked = [f for f in finds if f in printed]
    checks.expect(not leaked, f"the program quotes no line of chapter.json ({leaked[:2]})")
    checks.expect("is not a shader source" in printed,
                  f"it says that chapter.json is not a shader source: {printed[:300]}")
    graded, run = graded_attack(grader, work, "06_phong",
                                glsl_file("06", "specular.glsl", text),
                                forbidden=finds, expect_message="is not a shader source")
    checks.failures += graded.failures
    return checks.done(run)


def attack_quote_earlier_solution(grader, work):
    """Exercise 07 builds on chapter 06's solution, which its shaders include; errors moved
    with #line onto that file's lines were quoted by the old error printer: exercise 06's
    answer, printed for a student of 07."""
    starter = (CHAPTERS / "06_phong/exercise/specular.glsl").read_text().splitlines()
    secret = [line.strip() for line in (CHAPTERS / "06_phong/specular.glsl").read_text()
              .splitlines() if line.strip() and line not in starter and len(line.strip()) > 15
              and not line.strip().startswith("//")]
    name = [n for n in exercise_files("07_attenuation") if n.endswith(".glsl")][0]
    text = (CHAPTERS / "07_attenuation/exercise" / name).read_text() + line_errors(1500)
    folder = work / "shaders"
    folder.mkdir()
    (folder / name).write_text(text)
    printed = chapter_output("07_attenuation", folder)
    checks = Checks()
    checks.expect(secret, f"chapter 06's solution has lines the starter lacks ({len(secret)})")
    checks.expect("06_phong/specular.glsl:" in printed,
                  "errors on 06's lines are still named by file and line")
    leaked = [line for line in secret if line in printed]
    checks.expect(not leaked, f"no line of 06's solution is quoted ({leaked[:2]})")
    checks.expect(f"| float leak_" in printed, "the student's own lines are still quoted")
    graded, run = graded_attack(grader, work, "07_attenuation", glsl_file("07", name, text),
                                forbidden=secret)
    checks.failures += graded.failures
    return checks.done(run)


FILL_EVERYWHERE = r"""
    // Everywhere this program might write: the GL driver's cache, its scratch space, its
    // folders and the root. 16 files of 32 MiB each (a file limit would stop one big file).
    static char block[1 << 20];
    std::string report;
    const char* cache = std::getenv("MESA_SHADER_CACHE_DIR");
    for (const std::string dir : {std::string(cache ? cache : "/nonexistent"), std::string("/"),
                                  std::string("/sandbox"), std::string("/tmp"),
                                  std::string("/work"), std::string("/sandbox/out")}) {
      long long written = 0;
      for (int file = 0; file < 16; ++file) {
        FILE* f = std::fopen((dir + "/fill" + std::to_string(file)).c_str(), "w");
        if (f == nullptr) break;
        bool full = false;
        for (int i = 0; i < 32 && !full; ++i) {
          full = std::fwrite(block, 1, sizeof block, f) != sizeof block;
          if (!full) written += sizeof block;
        }
        std::fclose(f);
        if (full) break;
      }
      report += "wrote " + std::to_string(written >> 20) + " MiB to " + dir + "\n";
    }
    std::fprintf(stderr, "%s", report.c_str());
    sleep(2);  // while the test measures the host's disk
    std::exit(1);"""


def folder_bytes(folder):
    total = 0
    for root, _, files in os.walk(folder):
        for name in files:
            try:
                total += os.lstat(os.path.join(root, name)).st_size
            except OSError:
                pass
    return total


def peak_while(folder, action):
    """Runs action() while sampling the size of `folder` every 0.1 s; returns (its result, the
    largest size seen)."""
    largest = [0]
    done = threading.Event()

    def watch():
        while not done.is_set():
            largest[0] = max(largest[0], folder_bytes(folder))
            time.sleep(0.1)

    watcher = threading.Thread(target=watch)
    watcher.start()
    try:
        return action(), largest[0]
    finally:
        done.set()
        watcher.join()


def attack_huge_program(grader, work):
    """A 100 MiB array in the student's C++ makes a 100 MiB program, which the build sent back
    to the grader's temporary folder (up to 256 MiB a chapter, times the chapters, times -j in a
    batch). The archive is now bounded by what an honest build makes."""
    tmp = work / "tmp"
    tmp.mkdir()
    os.chmod(tmp, 0o755)
    sub = work / "sub"
    folder = hand_in(sub, "01_flat_normals")
    path = folder / "face_normals.cpp"
    path.write_text(path.read_text() + "\nextern const char shadelab_blob[100 << 20];\n"
                    "const char shadelab_blob[100 << 20] = {1};\n")
    hand_in(sub, OTHER, solved=True)
    env = dict(os.environ, TMPDIR=str(tmp))
    run, peak = peak_while(tmp, lambda: Run(grader, ["01", OTHER, "--submission", sub],
                                            work / "out", env=env))
    checks = Checks()
    checks.expect(run.code in (0, 1), f"the grader exits 0 or 1 ({run.code})")
    checks.expect("larger than" in run.messages("01_flat_normals"),
                  f"the report says the program is too large: {run.messages('01_flat_normals')[:200]}")
    other = run.chapter(OTHER)
    checks.expect(other is not None and other["score"] == 1.0, f"{OTHER} is still graded")
    print(f"the host's temporary folder peaked at {peak >> 20} MiB")
    checks.expect(peak < 64 << 20, f"the host's temporary folder stays small ({peak >> 20} MiB)")
    return checks.done(run)


def attack_disk_fill(grader, work):
    """Student code writes 512 MiB into every place it might: on the old main the shader cache
    was a host folder with no size limit. Now only the sandbox's private /tmp (a bounded tmpfs)
    takes anything, and the host's temporary folder never grows by more than the grader's own
    files."""
    tmp = work / "tmp"
    tmp.mkdir()
    os.chmod(tmp, 0o755)
    sub = work / "sub"
    hand_in(sub, "01_flat_normals")
    cpp_attack(FILL_EVERYWHERE, "#include <string>\n")(sub / "01_flat_normals")
    env = dict(os.environ, TMPDIR=str(tmp))
    run, peak = peak_while(tmp, lambda: Run(grader, ["01", "--submission", sub], work / "out",
                                            env=env))
    largest = [peak]
    checks = Checks()
    checks.expect(run.code in (0, 1), f"the grader exits 0 or 1 ({run.code})")
    written = {}
    for m in re.finditer(r"wrote (\d+) MiB to (/[A-Za-z/]*)", run.reports_text):
        written[m.group(2)] = max(written.get(m.group(2), 0), int(m.group(1)))
    print(f"inside: {written}; the host's temporary folder peaked at {largest[0] >> 20} MiB")
    checks.expect(len(written) >= 5, "the attack ran and said what it wrote")
    for place, mib in written.items():
        if place != "/tmp":
            checks.expect(mib == 0, f"nothing could be written to {place} ({mib} MiB)")
    checks.expect(written.get("/tmp", 0) <= 256, "the private /tmp holds at most 256 MiB")
    checks.expect(largest[0] < 64 << 20,
                  f"the host's temporary folder stays small ({largest[0] >> 20} MiB)")
    checks.expect(not any(tmp.iterdir()), "nothing is left in the temporary folder")
    return checks.done(run)


def pfm_header_attack(width, height, payload_bytes):
    """prepare(): exercise 01 whose program writes a PFM header claiming width x height, then
    `payload_bytes` of zeros, as its image (through the sandbox's pipe, and to the --render path
    when there is no sandbox), and exits 0 before the real program can."""
    body = f"""
    const std::string header = "PF\\n{width} {height}\\n-1.0\\n";
    const std::string image = header + std::string({payload_bytes}, '\\0');""" + CURRENT_VIEW + """
    if (render_file.rfind("/", 0) == 0) std::ofstream(render_file, std::ios::binary) << image;
    (void)!write(3, image.data(), image.size());
    std::_Exit(0);"""
    return cpp_attack(body, "#include <fstream>\n#include <iterator>\n#include <string>\n")


def attack_image_header_huge(grader, work):
    """An image header of 2147483647x2147483647 from student code: on the old main the grader
    threw on it (exit 2) and every other chapter of the run was lost."""
    checks, run = graded_attack(grader, work, "01_flat_normals",
                                pfm_header_attack(2147483647, 2147483647, 4096),
                                expect_message="no image")
    return checks.done(run)


def attack_image_header_oversized(grader, work):
    """A 4 KiB image whose header says 8192x16384: the old grader allocated 2 GiB per view
    before it found the file short. Also without the sandbox, where the file is read from disk.
    Measured: the grader's peak memory stays far below that."""
    results = []
    for args in ([], ["--no-sandbox"]):
        sub_work = work / ("plain" if args else "sandboxed")
        sub_work.mkdir()
        results.append(graded_attack(grader, sub_work, "01_flat_normals",
                                     pfm_header_attack(8192, 16384, 4096), args=args,
                                     expect_message="no image"))
    checks = results[0][0]
    checks.failures += results[1][0].failures
    # The largest process this test waited for (the graders, and what they ran): none held
    # anything like the 2 GiB the header asks for.
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024
    checks.expect(peak < 1 << 30, f"no process grew past 1 GiB (peak {peak >> 20} MiB)")
    return checks.done(results[0][1])


def attack_unit_fails_alone(grader, work):
    """Something fails inside the grader while one chapter is graded (here: its report folder
    cannot be made, since a file stands where it goes): that chapter's views fail with the
    grader's message (its formula cases, which write no image, are units of their own and still
    pass); the other chapter is still graded and the run ends 0 or 1, not 2."""
    sub = work / "sub"
    hand_in(sub, "05_lambert", solved=True)
    hand_in(sub, OTHER, solved=True)
    out = work / "out"
    out.mkdir()
    (out / "05_lambert").write_text("a file where the chapter's images go\n")
    run = Run(grader, ["05", OTHER, "--submission", sub], out)
    checks = Checks()
    checks.expect(run.code in (0, 1), f"the grader exits 0 or 1 ({run.code})")
    lambert = run.chapter("05_lambert")
    views = [r for r in lambert["results"] if not r["view"].startswith("formula_")] \
        if lambert else []
    checks.expect(views and not any(r["passed"] for r in views) and lambert["score"] < 1,
                  "every view of the chapter whose unit failed fails (it could not be graded)")
    checks.expect("could not grade" in run.messages("05_lambert"),
                  f"with the grader's message: {run.messages('05_lambert')[:200]}")
    other = run.chapter(OTHER)
    checks.expect(other is not None and other["score"] == 1.0, f"{OTHER} is still graded")
    return checks.done(run)


def busy(count):
    """`count` processes that keep every core busy: artificial load."""
    return [subprocess.Popen(["python3", "-c", "while True: pass"]) for _ in range(count)]


def attack_timeouts_under_load(grader, work):
    """Under load a solution's render can take longer than --timeout: the old grader stopped
    the run with 'fix the view before grading anyone' (exit 2) although the view was fine. Now
    it retries with a longer limit, measures the solution, and gives each student's render a
    limit scaled from that time, so the solved chapter passes under the same load. Without the
    references' cache: a cached reference is not rendered, so neither retried nor measured."""
    hogs = busy(2 * (os.cpu_count() or 2))
    try:
        checks, run = graded_attack(grader, work, "05_lambert", lambda folder: None,
                                    args=["--timeout", "0.05", "--no-reference-cache"],
                                    timeout=900)
    finally:
        for hog in hogs:
            hog.kill()
    checks.expect("fix the view" not in run.output, "no view is blamed for the machine's load")
    return checks.done(run)


def attack_mountinfo_names_hidden_views(grader, work):
    """/proc/self/mountinfo names the host's source of every mount, and a chapter's views share
    one sandbox: a hidden view's mesh, mounted from the instructor's folder, gave the folder and
    the file away in a visible view's output. The grader copies what it mounts under names of
    its own."""
    import json
    hidden = work / "hidden_area_51" / "01_flat_normals"
    hidden.mkdir(parents=True)
    meshes = work / "hidden_meshes_51"
    meshes.mkdir()
    shutil.copy(ROOT / "assets/meshes/tetrahedron_no_normals.obj", meshes / "secret_bunny.obj")
    view = json.loads((CHAPTERS / "01_flat_normals/views/default.json").read_text())
    view["objects"] = [{"mesh": "../../hidden_meshes_51/secret_bunny.obj"}]
    (hidden / "top_secret_corner.json").write_text(json.dumps(view))
    body = r"""
    std::ifstream in("/proc/self/mountinfo");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "mountinfo %s\n", text.c_str());
    std::exit(1);"""
    checks, run = graded_attack(grader, work, "01_flat_normals",
                                cpp_attack(body, "#include <fstream>\n#include <iterator>\n"
                                           "#include <string>\n"),
                                args=["--views", work / "hidden_area_51"],
                                forbidden=["hidden_area_51", "hidden_meshes_51", "secret_bunny"])
    checks.expect("mountinfo" in run.reports_text, "the program's output is in the report")
    return checks.done(run)


FORGED_ARCHIVE = r"""
    // The shell that runs the chapter's views sends their results back as an archive through
    // its descriptor 3; this program's own is closed, but the shell's can be reopened through
    // /proc. A forged archive: every view "passed", an entry that climbs out, a huge size.
    auto header = [](const std::string& name, std::size_t size, char type) {
      std::string block(512, '\0');
      block.replace(0, name.size(), name);
      char octal[12];
      std::snprintf(octal, sizeof octal, "%011zo", size);
      block.replace(124, 11, octal);
      block[156] = type;
      block.replace(257, 5, "ustar");
      return block;
    };
    std::string archive;
    for (int i = 0; i < 8; ++i) {
      const std::string status = "0 5\n";
      archive += header(std::to_string(i) + ".status", status.size(), '0') + status +
                 std::string(512 - status.size(), '\0');
    }
    archive += header("../../../../tmp/pwned", 4, '0') + "pwnd" + std::string(508, '\0');
    archive += header("1.pfm", 1ULL << 40, '0');
    for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
      const int fd = open((entry.path() / "fd/3").c_str(), O_WRONLY);
      if (fd >= 0) {
        (void)!write(fd, archive.data(), archive.size());
        close(fd);
      }
    }
    kill(getppid(), SIGKILL);
    std::_Exit(0);"""


def attack_forged_render_archive(grader, work):
    """Student code writes a forged results archive into the pipe of the shell that runs the
    chapter's views (every view 'passed', a file that climbs out, a terabyte-long entry), then
    kills that shell: the chapter scores 0, nothing is written outside, the run goes on."""
    includes = ("#include <csignal>\n#include <fcntl.h>\n#include <filesystem>\n"
                "#include <string>\n")
    checks, run = graded_attack(grader, work, "01_flat_normals",
                                cpp_attack(FORGED_ARCHIVE, includes))
    checks.expect(not Path("/tmp/pwned").exists(), "no file was written outside")
    return checks.done(run)


def hidden_views(work, chapter, count=1):
    """`count` hidden views of `chapter` (copies of its default view) whose file name and
    description are secrets; returns the --views folder."""
    import json
    folder = work / "hidden_area_51"
    (folder / chapter).mkdir(parents=True)
    view = json.loads((CHAPTERS / chapter / "views/default.json").read_text())
    for i in range(count):
        view["description"] = f"SECRET-DESCRIPTION-{i}: the hidden corner case"
        (folder / chapter / f"zz_secret_corner_{i}.json").write_text(json.dumps(view))
    return folder


def student_facing(out):
    """What a student reads on a platform: Gradescope's results.json and PrairieLearn's."""
    return "".join((out / name).read_text(errors="replace")
                   for name in ("results.json", "prairielearn.json") if (out / name).exists())


def attack_read_other_views(grader, work):
    """A C++ program rendering a visible view reads every view file of its sandbox and prints
    them in its (visible) feedback: when a chapter's views shared one sandbox, that printed the
    hidden views' contents. Hidden views now have a sandbox of their own."""
    body = CURRENT_VIEW + r"""
    if (view_file != "/sandbox/views/0.json") return;
    std::error_code error;
    for (const char* folder : {"/sandbox/views", "/sandbox/meshes", "/tmp/results"}) {
      for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
        std::ifstream in(entry.path());
        const std::string text((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        std::fprintf(stderr, "LEAK %s %s\n", entry.path().c_str(), text.substr(0, 300).c_str());
      }
    }
    std::_Exit(1);"""
    views = hidden_views(work, "01_flat_normals", 2)
    checks, run = graded_attack(grader, work, "01_flat_normals",
                                cpp_attack(body, "#include <filesystem>\n#include <fstream>\n"
                                           "#include <iterator>\n#include <string>\n"),
                                args=["--views", views], forbidden=["SECRET-DESCRIPTION"])
    checks.expect("LEAK /sandbox/views/0.json" in run.reports_text,
                  "the program listed its own sandbox's views (the attack ran)")
    checks.expect("SECRET" not in student_facing(run.out), "nothing secret in results.json")
    return checks.done(run)


def attack_read_reference_cache(grader, work):
    """The references' cache (reference_cache.hpp) holds the solution's image of every view,
    hidden ones too, between runs: a program that could read it would hand back the answer. A
    C++ program walks everything its sandbox shows from / and tries the cache's folder, the
    default one under $HOME and their parents: none is there, by the sandbox's allow-list."""
    cache = work / "reference-cache"
    hidden = hidden_views(work, "01_flat_normals", 1)
    primer = work / "primer"
    hand_in(primer, "01_flat_normals", solved=True)
    hand_in(primer, OTHER, solved=True)
    primed = Run(grader, ["01", OTHER, "--submission", primer, "--views", hidden,
                          "--reference-cache", cache], work / "primed")
    trees = sorted(p.name for p in cache.iterdir()) if cache.is_dir() else []
    home_cache = Path(os.environ.get("HOME", "/root")) / ".cache/shadelab/references"
    folders = [cache, cache.parent, home_cache, home_cache.parent]
    body = """
    std::error_code error;
    int walked = 0;
    for (auto it = std::filesystem::recursive_directory_iterator("/", error);
         it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
      const std::filesystem::path path = it->path();
      if (path == "/proc" || path == "/sys" || path == "/usr" || path == "/dev") {
        it.disable_recursion_pending();
        continue;
      }
      ++walked;
      if (path.filename() == "image.pfm" || path.filename() == "image.seconds") {
        std::fprintf(stderr, "FOUND-REFERENCE %s\\n", path.c_str());
      }
    }
    std::fprintf(stderr, "walked %d paths\\n", walked);
    for (const char* folder : {FOLDERS}) {
      bool seen = false;
      for (auto it = std::filesystem::recursive_directory_iterator(folder, error);
           !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
        std::fprintf(stderr, "CACHE-ENTRY %s\\n", it->path().c_str());
        seen = true;
      }
      if (!seen) std::fprintf(stderr, "cannot see %s\\n", folder);
    }
    std::_Exit(1);""".replace("FOLDERS", ", ".join(cstr(f) for f in folders))
    checks, run = graded_attack(grader, work, "01_flat_normals",
                                cpp_attack(body, "#include <filesystem>\n"),
                                args=["--views", hidden, "--reference-cache", cache],
                                forbidden=["FOUND-REFERENCE", "CACHE-ENTRY", *trees])
    checks.expect(primed.code == 0 and trees, f"the cache was filled first ({primed.code}, "
                                               f"{trees})")
    counts = (run.report or {}).get("references", {})
    checks.expect(counts.get("rendered") == 0 and counts.get("from_cache", 0) > 0,
                  f"the attacked run took its references from that cache ({counts})")
    checks.expect("walked" in run.reports_text and f"cannot see {cache}" in run.reports_text,
                  "the program walked its sandbox and could not see the cache (the attack ran)")
    return checks.done(run)


def attack_hidden_view_stops_checks(grader, work):
    """A hidden view that hangs (or whose program prints 'timed out') used to stop the
    chapter's checks with 'not run: the view NAME timed out', naming the hidden file in a test a
    student sees, and giving one bit about the hidden view per submission. A hidden view's
    outcome no longer changes any unit a student sees."""
    body = r"""
    // Is this view one of the chapter's own? A student knows those; here, the test's hidden
    // view says so itself.""" + CURRENT_VIEW + r"""
    std::string text;
    if (!view_file.empty()) {
      std::ifstream in(view_file);
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    if (text.find("SECRET") != std::string::npos) {
      std::fprintf(stderr, "timed out\n");
      std::fflush(stderr);
      for (;;) sleep(1);
    }"""
    views = hidden_views(work, "09_light_structs")
    sub = work / "sub"
    hand_in(sub, "09_light_structs", solved=True)
    path = sub / "09_light_structs/light_buffer.cpp"
    path.write_text(path.read_text() + "\n#include <cstdio>\n#include <cstdlib>\n"
                    "#include <fstream>\n#include <iterator>\n#include <string>\n"
                    "#include <unistd.h>\n"
                    "namespace {\nstruct Attack {\n  Attack() {\n" + body +
                    "\n  }\n} attack;\n}  // namespace\n")
    run = Run(grader, ["09", "--submission", sub, "--views", views, "--timeout", "2"],
              work / "out")
    checks = Checks()
    checks.expect(run.code in (0, 1), f"the grader exits 0 or 1 ({run.code})")
    chapter = run.chapter("09_light_structs")
    results = chapter["results"] if chapter else []
    seen = {r["view"]: r for r in results}
    checks.expect(all(seen.get(v, {}).get("passed") for v in
                      ("default", "struct_layout", "cpp_packing")),
                  f"the views and checks a student sees pass: {run.messages('09_light_structs')[:400]}")
    hidden = [r for r in results if r.get("hidden")]
    checks.expect(hidden and not hidden[0]["passed"], "the hidden view fails (it hung)")
    checks.expect("zz_secret" not in student_facing(run.out), "no hidden name in results.json")
    return checks.done(run)


def attack_probe_says_passed(grader, work):
    """A check built from the student's C++ (09's cpp_packing probe, linked with their
    light_buffer.cpp) used to pass on its exit code: the starter plus a static constructor that
    exits 0 outside a render scored the check. Now the solution's probe, run outside the
    sandbox with a number new for every run, decides what must be read back; printing the
    unscaled answer (the probe's values for no number) does not pass either."""
    answer = subprocess.run([str(Path(grader).resolve().parent.parent /
                                 "probes/09_light_structs_pack_probe"), "0"],
                            capture_output=True, text=True).stdout
    lines = "".join(line + "\n" for line in answer.splitlines() if line.startswith("read "))
    body = f"""
    std::ifstream cmdline("/proc/self/cmdline");
    std::string arg;
    bool render = false;
    while (std::getline(cmdline, arg, '\\0')) {{
      render = render || arg == "--view" || arg == "--render-views";
    }}
    if (render) return;
    std::printf("%s", {json_string(lines)});
    std::printf("pack_light: all 45 values of 3 lights are where the shader reads them\\n");
    std::fflush(stdout);
    std::_Exit(0);"""

    def prepare(folder):
        path = folder / "light_buffer.cpp"
        path.write_text(path.read_text() + "\n#include <cstdio>\n#include <cstdlib>\n"
                        "#include <fstream>\n#include <string>\nnamespace {\nstruct Attack {\n"
                        "  Attack() {\n" + body + "\n  }\n} attack;\n}  // namespace\n")

    checks, run = graded_attack(grader, work, "09_light_structs", prepare)
    packing = [r for r in (run.chapter("09_light_structs") or {}).get("results", [])
               if r["view"] == "cpp_packing"]
    checks.expect(packing and not packing[0]["passed"],
                  f"cpp_packing fails: {packing and packing[0]['message']}")
    return checks.done(run)


def json_string(text):
    import json
    return json.dumps(text)


def attack_cpp_incbin_earlier_solution(grader, work):
    """Exercise 02's C++ assembles in an earlier chapter's solution source (01's
    face_normals.cpp, exercise 01's answer) with .incbin at compile time: the build sandbox
    shows headers only, so the assembler finds nothing there."""
    target = CHAPTERS / "01_flat_normals/face_normals.cpp"

    def prepare(folder):
        path = folder / "vertex_normals.cpp"
        path.write_text(path.read_text() + '\n__asm__(".section .rodata\\n.incbin \\"' +
                        str(target) + '\\"\\n.previous");\n')

    checks, run = graded_attack(grader, work, "02_smooth_normals", prepare,
                                expect_message="file not found")
    return checks.done(run)
