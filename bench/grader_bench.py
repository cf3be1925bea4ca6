#!/usr/bin/env python3
"""The grader's own bench, for a class: how long grading takes, before and after the references'
cache, on this machine and inside a Gradescope-sized container. `./shadelab bench grader` runs it.

    python3 bench/grader_bench.py --grader build/bin/shadelab_grade [--rounds 3]
        [--cases shader,cpp,whole,batch8] [--container-rounds 2] [--container-cases shader,whole]
        [--out build/bench] [--book]

A case may be written CASE:N to run it in at most N of the rounds (a whole submission in the
container takes minutes a run).

Cases, each graded from a correct submission (the chapters' own files) with --no-hints:
  whole    every chapter with an exercise
  shader   one shader chapter (05_lambert)
  cpp      one C++ chapter (01_flat_normals)
  batch8   a batch of 8 students at -j 2, each handing in 01 and 05 (--batch-chapters)
Modes, interleaved per round (A B, then B A, ...): `before` is the grader with
--no-reference-cache (every run renders every reference, as before the cache), `after` the same
grader with a cache baked once beforehand (--bake-references, its time a row of its own).

Each run is a child process in a memory cgroup of its own where cgroup v1 is writable (as root),
which gives its peak memory, children included (memory.max_usage_in_bytes); otherwise the peak is
the largest single process's (ru_maxrss). The container rows run under half a CPU (cpu.cfs_quota_us
50000 of 100000) and 768 MiB (memory.limit_in_bytes), Gradescope's documented defaults; without a
writable cgroup they fall back to one CPU (taskset -c 0) and `ulimit -v` (RLIMIT_AS), which the
rows' note says. CPU time is the children's user + system time (RUSAGE_CHILDREN).

Writes DIR/grader.csv in book/benchmarks/bench.csv's columns (suite `grader`, one row per case,
mode and limit; times in ms; p10_ms and p90_ms hold the fastest and slowest run, since a handful
of runs has no percentiles) plus a last column peak_mib; --book also writes it to
book/benchmarks/grader.csv. Prints a table with the medians, the spread and after / before.
"""
import argparse
import csv
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import grader_timing  # beside this file: python3 puts bench/ on the path

ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = ROOT / "chapters"
COLUMNS = ["suite", "variant", "chapter", "segments", "lights", "width", "height", "frames",
           "median_ms", "p10_ms", "p90_ms", "cpu_median_ms", "load_average", "lights_per_pixel",
           "list_ms", "max_8bit", "p99_8bit", "rmse_8bit", "note", "gl_renderer", "cpu",
           "peak_mib"]
# Gradescope's documented default autograder container: half a vCPU and 768 MB.
CONTAINER_QUOTA_US, CONTAINER_PERIOD_US = 50000, 100000
CONTAINER_BYTES = 768 * 1024 * 1024
STUDENTS = 8


def exercise_chapters():
    return sorted(p.name for p in CHAPTERS.iterdir() if (p / "exercise").is_dir())


# A correct submission of `chapters`: the chapters' own files, laid out as NN_name/FILE.
hand_in = grader_timing.solutions


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return f"{line.split(':', 1)[1].strip()} ({os.cpu_count()} CPUs)"
    except OSError:
        pass
    return f"{platform.processor() or 'unknown'} ({os.cpu_count()} CPUs)"


class Cgroups:
    """cgroup v1 folders for one run: memory (for the peak, and the container's limit) under
    this process's own memory cgroup, cpu (the container's quota) at the cpu hierarchy's root.
    None of either where it cannot be made."""

    def __init__(self):
        self.memory_base = self.cpu_base = None
        try:
            for line in Path("/proc/self/cgroup").read_text().splitlines():
                _, controllers, path = line.split(":", 2)
                if "memory" in controllers.split(","):
                    base = Path("/sys/fs/cgroup/memory") / path.lstrip("/")
                    if self.writable(base):
                        self.memory_base = base
            if self.writable(Path("/sys/fs/cgroup/cpu")):
                self.cpu_base = Path("/sys/fs/cgroup/cpu")
        except OSError:
            pass

    @staticmethod
    def writable(base):
        probe = base / f"shadelab-bench-probe-{os.getpid()}"
        try:
            probe.mkdir()
            probe.rmdir()
            return True
        except OSError:
            return False

    def make(self, name, container):
        """(memory folder or None, cpu folder or None) for a run; the container's limits set."""
        memory = cpu = None
        if self.memory_base:
            memory = self.memory_base / name
            memory.mkdir()
            if container:
                (memory / "memory.limit_in_bytes").write_text(str(CONTAINER_BYTES))
        if container and self.cpu_base:
            cpu = self.cpu_base / name
            cpu.mkdir()
            (cpu / "cpu.cfs_period_us").write_text(str(CONTAINER_PERIOD_US))
            (cpu / "cpu.cfs_quota_us").write_text(str(CONTAINER_QUOTA_US))
        return memory, cpu

    @staticmethod
    def remove(folder):
        # A run's last descendants may take a moment to leave after it exits.
        for _ in range(50):
            try:
                folder.rmdir()
                return
            except OSError:
                time.sleep(0.1)


def timed(argv, cgroups, name, container):
    """(wall s, CPU s, peak MiB, load at the start, how the limit was applied) of one run."""
    memory, cpu = cgroups.make(name, container)
    fallback = container and not (memory and cpu)
    if fallback:
        argv = ["taskset", "-c", "0", "sh", "-c",
                f"ulimit -v {CONTAINER_BYTES // 1024} && exec \"$@\"", "sh", *argv]

    def enter():
        for folder in (memory, cpu):
            if folder:
                (folder / "tasks").write_text(str(os.getpid()))

    load = os.getloadavg()[0]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    run = subprocess.run(argv, capture_output=True, text=True, preexec_fn=enter)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu_s = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if memory:
        peak = int((memory / "memory.max_usage_in_bytes").read_text()) / 2**20
        how = "cgroup, page cache included"
    else:
        peak = after.ru_maxrss / 1024  # KiB: the largest single process so far
        how = "ru_maxrss"
    for folder in (memory, cpu):
        if folder:
            cgroups.remove(folder)
    if run.returncode != 0:
        raise SystemExit(f"{' '.join(map(str, argv))} exited {run.returncode}:\n"
                         f"{run.stdout[-3000:]}{run.stderr[-3000:]}")
    return wall, cpu_s, peak, load, ("taskset + ulimit -v" if fallback else how)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--grader", required=True)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--container-rounds", type=int, default=2)
    parser.add_argument("--cases", default="shader,cpp,whole,batch8",
                        help="CASE or CASE:N (at most N rounds), comma-separated")
    parser.add_argument("--container-cases", default="shader,whole")
    parser.add_argument("--batch-chapters", default="01_flat_normals 05_lambert")
    parser.add_argument("--out", default=str(ROOT / "build/bench"))
    parser.add_argument("--book", action="store_true",
                        help="also write book/benchmarks/grader.csv")
    args = parser.parse_args()
    grader = str(Path(args.grader).resolve())
    work = Path(tempfile.mkdtemp(prefix="shadelab-grader-bench-"))
    try:
        whole = hand_in(work / "whole", exercise_chapters())
        klass = work / "class"
        for number in range(STUDENTS):
            hand_in(klass / f"student{number}", args.batch_chapters.split())
        cache = work / "reference-cache"
        modes = {"before": ["--no-reference-cache"], "after": ["--reference-cache", str(cache)]}
        cases = {
            "whole": ("", lambda out: ["--submission", whole, "--out", out]),
            "shader": ("05_lambert", lambda out: ["05", "--submission", whole, "--out", out]),
            "cpp": ("01_flat_normals", lambda out: ["01", "--submission", whole, "--out", out]),
            # A fresh --out each run: a batch skips the students graded already.
            "batch8": ("", lambda out: [*args.batch_chapters.split(), "--batch", klass, "-j",
                                        "2", "--out", out]),
        }
        cgroups = Cgroups()
        results = {}
        counter = [0]

        def run_one(case, mode, container):
            counter[0] += 1
            out = work / f"out-{counter[0]}"
            argv = [grader, *map(str, cases[case][1](out)), "--no-hints", *modes[mode]]
            key = (case, mode, container)
            measured = timed(argv, cgroups, f"shadelab-bench-{os.getpid()}-{counter[0]}",
                             container)
            results.setdefault(key, []).append(measured)
            # After every run: a bench stopped early keeps what it measured.
            write(results, cases, args, quiet=True)
            print(f"  {case:7} {mode:6} {'container' if container else 'machine':9} "
                  f"{measured[0]:7.2f} s  cpu {measured[1]:7.2f} s  peak {measured[2]:6.0f} MiB"
                  f"  load {measured[3]:.2f}", flush=True)
            shutil.rmtree(out, ignore_errors=True)

        # The cache baked once, as a Gradescope image's setup does: its time is a row too.
        bake = timed([grader, "--bake-references", "--reference-cache", str(cache)], cgroups,
                     f"shadelab-bench-{os.getpid()}-bake", False)
        results[("bake", "after", False)] = [bake]
        print(f"  bake {bake[0]:.2f} s", flush=True)
        # CASE or CASE:N, N the most rounds that case runs (a whole submission in the container
        # costs minutes a run).
        def chosen(text, rounds):
            return [(c.split(":")[0], min(rounds, int(c.split(":")[1])) if ":" in c else rounds)
                    for c in text.split(",") if c]

        plan = [(chosen(args.cases, args.rounds), False),
                (chosen(args.container_cases, args.container_rounds), True)]
        # Round by round, the machine's cases then the container's, so that a bench stopped
        # early has some of each.
        for number in range(max(args.rounds, args.container_rounds)):
            order = ("before", "after") if number % 2 == 0 else ("after", "before")
            for picked, container in plan:
                for case, rounds in picked:
                    if number < rounds:
                        for mode in order:
                            run_one(case, mode, container)
        write(results, cases, args)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def write(results, cases, args, quiet=False):
    machine = cpu_model()
    rows = []
    say = (lambda *_: None) if quiet else print
    say(f"\n{'case':8} {'mode':6} {'limit':9} {'runs':>4} {'median s':>9} {'min..max s':>15} "
          f"{'cpu s':>7} {'peak MiB':>8} {'load':>5} {'after/before':>12}")
    for (case, mode, container), runs in results.items():
        walls = [r[0] for r in runs]
        median = statistics.median(walls)
        other = results.get((case, "before", container))
        ratio = (f"{median / statistics.median([r[0] for r in other]):.2f}"
                 if mode == "after" and other else "")
        limit = "container" if container else "machine"
        how = sorted({r[4] for r in runs})
        if case == "bake":
            what = "the reference cache baked for every chapter (--bake-references)"
        else:
            what = {"whole": "a whole correct submission, every chapter",
                    "shader": "one shader chapter", "cpp": "one C++ chapter",
                    "batch8": f"a batch of {STUDENTS} students ({args.batch_chapters}) at -j 2"}[
                        case]
            what += (", --no-reference-cache" if mode == "before"
                     else ", the reference cache baked") + ", --no-hints"
        limit_note = (f"half a CPU and 768 MiB ({', '.join(how)})" if container
                      else f"no limit, peak by {', '.join(how)}")
        note = (f"{what}; {limit_note}; {len(runs)} runs interleaved, p10/p90 = fastest/slowest; "
                f"load {min(r[3] for r in runs):.2f}..{max(r[3] for r in runs):.2f}")
        variant = f"{case} {mode}" + (" container" if container else "")
        rows.append({"suite": "grader", "variant": variant, "chapter": cases.get(case, ("",))[0],
                     "segments": 0, "lights": 0, "width": 256, "height": 256,
                     "frames": len(runs), "median_ms": round(median * 1000, 1),
                     "p10_ms": round(min(walls) * 1000, 1), "p90_ms": round(max(walls) * 1000, 1),
                     "cpu_median_ms": round(statistics.median(r[1] for r in runs) * 1000, 1),
                     "load_average": round(statistics.median(r[3] for r in runs), 2),
                     "lights_per_pixel": -1, "list_ms": -1, "max_8bit": -1, "p99_8bit": -1,
                     "rmse_8bit": -1, "note": note, "gl_renderer": "",
                     "cpu": machine, "peak_mib": round(max(r[2] for r in runs))})
        say(f"{case:8} {mode:6} {limit:9} {len(runs):4} {median:9.2f} "
              f"{min(walls):7.2f}..{max(walls):<7.2f} "
              f"{statistics.median(r[1] for r in runs):7.2f} {max(r[2] for r in runs):8.0f} "
              f"{statistics.median(r[3] for r in runs):5.2f} {ratio:>12}")
    targets = [Path(args.out) / "grader.csv"]
    if args.book:
        targets.append(ROOT / "book/benchmarks/grader.csv")
    for path in targets:
        path.parent.mkdir(parents=True, exist_ok=True)
        with open(path, "w", newline="", encoding="utf-8") as file:
            writer = csv.DictWriter(file, COLUMNS, lineterminator="\n")
            writer.writeheader()
            writer.writerows(rows)
        say(f"wrote {path}")


if __name__ == "__main__":
    sys.exit(main())
