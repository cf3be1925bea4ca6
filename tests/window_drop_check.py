#!/usr/bin/env python3
"""A model dropped onto a chapter's window, for real: under Xvfb (run this inside xvfb-run with a
1280x1600 screen), the chapter opens its window, tests/xdnd_drop.c drops an OBJ file on it
through the XDND protocol, as a file manager would, and the program must say it loaded the model
as one object per material (two materials and the faces that use none: three), and the screen
after the load must differ from the screen of the window without the drop. Both screenshots are
kept as PNG files in --out, to look at.

    window_drop_check.py --exe build/bin/11_textures_and_gamma --dropper build/tests/xdnd_drop
                         --out build/test-output/window/drop
"""
import argparse
import os
import signal
import subprocess
import sys
import time
import zlib
import struct
from pathlib import Path

# Two squares side by side, one red and one blue, and a third square in front before any usemtl.
MODEL = """mtllib pair.mtl
v -2.1 -1 0
v -0.1 -1 0
v -0.1 1 0
v -2.1 1 0
v 0.1 -1 0
v 2.1 -1 0
v 2.1 1 0
v 0.1 1 0
v -0.5 -1.6 0.5
v 0.5 -1.6 0.5
v 0.5 -1.1 0.5
v -0.5 -1.1 0.5
f 9 10 11 12
usemtl Red
f 1 2 3 4
usemtl Blue
f 5 6 7 8
"""
# A tall window, so that the panel shows every object's material (Xvfb's screen is as tall).
SIZE = "1280x1600"
LIBRARY = "newmtl Red\nKd 0.9 0.1 0.1\n\nnewmtl Blue\nKd 0.1 0.2 0.9\n"


def read_ppm(path):
    data = path.read_bytes()
    parts = data.split(b"\n", 3)
    width, height = (int(v) for v in parts[1].split())
    return width, height, parts[3]


def write_png(path, width, height, rgb):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    rows = b"".join(b"\x00" + rgb[y * width * 3:(y + 1) * width * 3] for y in range(height))
    path.write_bytes(b"\x89PNG\r\n\x1a\n" +
                     chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                     chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def shot(dropper, out, name):
    ppm = out / (name + ".ppm")
    subprocess.run([dropper, "shot", str(ppm)], check=True, timeout=30)
    width, height, rgb = read_ppm(ppm)
    write_png(out / (name + ".png"), width, height, rgb)
    ppm.unlink()
    return width, height, rgb


def stop(program):
    """Ends a chapter's window as a user closing it would, then for certain."""
    program.send_signal(signal.SIGTERM)
    try:
        program.wait(timeout=10)
    except subprocess.TimeoutExpired:
        program.kill()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--exe", required=True)
    parser.add_argument("--dropper", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    args.exe = str(Path(args.exe).resolve())  # the programs run in --out
    args.dropper = str(Path(args.dropper).resolve())
    if not os.environ.get("DISPLAY"):
        print("no DISPLAY: run this inside xvfb-run")
        return 2
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    model = out / "my model"  # a space in the path: the URI percent-encodes it
    model.mkdir(exist_ok=True)
    (model / "pair.obj").write_text(MODEL)
    (model / "pair.mtl").write_text(LIBRARY)
    log = (out / "program.log").open("w")
    # Line-buffered: the program is stopped by a signal, which flushes nothing.
    program = subprocess.Popen(["stdbuf", "-oL", args.exe, "--size", SIZE, "--frames", "1000000"],
                               stdout=log, stderr=subprocess.STDOUT, cwd=out)
    failures = []
    try:
        # The dropper waits for the window to say it takes drops (XdndAware).
        dropped = subprocess.run([args.dropper, "drop", str(model / "pair.obj")],
                                 capture_output=True, text=True, timeout=90)
        print(dropped.stdout + dropped.stderr, end="")
        if dropped.returncode != 0:
            failures.append("the drop did not go through")
        text = ""
        for _ in range(100):
            text = (out / "program.log").read_text()
            if "loaded " in text or program.poll() is not None:
                break
            time.sleep(0.1)
        time.sleep(1.5)  # frames drawn with the model
        width, height, after = shot(args.dropper, out, "after_drop")
        print(text, end="")
        expected = f"loaded {model / 'pair.obj'} (3 objects)"
        if expected not in text:
            failures.append(f"the program did not print '{expected}'")
        # Still running: a lesson set up a second time once drew the new objects with the old
        # meshes (chapter 02's appended them) and crashed on the first frame after the drop.
        if program.poll() is not None:
            failures.append(f"the program ended after the drop (exit code {program.returncode})")
    finally:
        stop(program)
        log.close()
    # The same chapter without the drop, for the comparison.
    before_log = (out / "before.log").open("w")
    program = subprocess.Popen([args.exe, "--size", SIZE, "--frames", "1000000"],
                               stdout=before_log, stderr=subprocess.STDOUT, cwd=out)
    try:
        time.sleep(3.0)
        _, _, before = shot(args.dropper, out, "before_drop")
    finally:
        stop(program)
        before_log.close()
    changed = sum(1 for i in range(0, len(after), 3 * 7) if after[i:i + 3] != before[i:i + 3])
    print(f"{changed} of {len(after) // 21} sampled pixels differ after the drop "
          f"(screenshots: {out}/before_drop.png, after_drop.png)")
    if changed < len(after) // 21 // 20:
        failures.append("the window looks the same after the drop")
    for failure in failures:
        print("FAIL: " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
