#!/usr/bin/env python3
"""The book's diagrams, drawn as SVG each time the book is built (`!diagram NAME "CAPTION"`).

Each diagram computes what it shows from the numbers the pages use, with the formulas the
chapters implement (reflect, the half vector, the two attenuation curves, the spot cone, std140),
and writes the numbers it computed into the picture. The std140 byte map reads the offsets from
the static_asserts of chapters/09_light_structs/light_buffer.hpp and checks them against its own
std140 layout of the GLSL struct, so the picture cannot show a layout the code does not have.

    vectors          N, L, R, V and H at one point of a surface (chapter 06)
    half_angle       the half-vector angle is half the reflection angle (chapter 06)
    normal_scale     a normal under a non-uniform scale: M n against (M^-1)^T n (chapter 03)
    attenuation      the classic and the range-based attenuation curves (chapter 07)
    spot_cone        a spot light's cone and its falloff curves (chapter 08)
    srgb_curves      the sRGB decode and encode curves against gamma 2.2 and the identity (chapter 11)
    std140_light     the std140 layout of chapter 09's Light as a byte map
    std140_hlsl_order  the same for the exercise starter's HLSL order (after the exercise: it
                     answers the exercise's question)
    sphere_bounds    one axis of a light's range sphere projected to the screen: the two
                     tangents from the eye and where they cross the plane depth = 1 (chapter 10)
    light_cost       frame time against light count per method and layout, read from the
                     bench's CSV (book/benchmarks/bench.csv, chapter 10)
    ggx_lobes        GGX's D against Blinn-Phong at the matched exponent (chapter 12)

Run it alone to write every diagram to a folder: diagrams.py [--source-root DIR] OUT_DIR
"""

import argparse
import csv
import math
import re
from pathlib import Path

INK, MUTED, GRID = "#1d1f23", "#6b6f76", "#d9dad5"
COLORS = {"N": "#1f5fa8", "L": "#c77700", "R": "#8c3aa8", "V": "#2e8540", "H": "#c0392b",
          "wrong": "#c0392b", "right": "#2e8540", "surface": "#555"}


# --- a small SVG writer ------------------------------------------------------------------------


class Svg:
    """Elements in a list; y grows downwards as in SVG."""

    def __init__(self, width, height):
        self.width, self.height, self.items, self.markers = width, height, [], set()

    def add(self, element):
        self.items.append(element)

    def line(self, x1, y1, x2, y2, color=INK, width=1.5, dash=None):
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        self.add(f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" '
                 f'stroke="{color}" stroke-width="{width}"{extra}/>')

    def arrow(self, x1, y1, x2, y2, color=INK, width=2.5, dash=None):
        self.markers.add(color)
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        self.add(f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" '
                 f'stroke="{color}" stroke-width="{width}"{extra} '
                 f'marker-end="url(#arrow{color[1:]})"/>')

    def text(self, x, y, content, size=15, color=INK, anchor="middle", weight="normal",
             italic=False):
        style = ' font-style="italic"' if italic else ""
        self.add(f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" fill="{color}" '
                 f'text-anchor="{anchor}" font-weight="{weight}"{style}>{content}</text>')

    def rect(self, x, y, w, h, fill, stroke=INK, width=1):
        self.add(f'<rect x="{x:.1f}" y="{y:.1f}" width="{w:.1f}" height="{h:.1f}" '
                 f'fill="{fill}" stroke="{stroke}" stroke-width="{width}"/>')

    def path(self, d, color=INK, width=1.5, fill="none", dash=None, opacity=None):
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        extra += f' fill-opacity="{opacity}"' if opacity is not None else ""
        self.add(f'<path d="{d}" stroke="{color}" stroke-width="{width}" fill="{fill}"{extra}/>')

    def polyline(self, points, color=INK, width=2, dash=None):
        self.path("M " + " L ".join(f"{x:.1f} {y:.1f}" for x, y in points), color, width,
                  dash=dash)

    def arc(self, cx, cy, radius, start_deg, end_deg, color=INK, width=1.5):
        """An arc around (cx, cy) between two angles measured anticlockwise from +x (maths
        convention, drawn with SVG's downward y)."""
        a, b = math.radians(start_deg), math.radians(end_deg)
        x1, y1 = cx + radius * math.cos(a), cy - radius * math.sin(a)
        x2, y2 = cx + radius * math.cos(b), cy - radius * math.sin(b)
        large = 1 if abs(end_deg - start_deg) > 180 else 0
        sweep = 0 if end_deg > start_deg else 1
        self.path(f"M {x1:.1f} {y1:.1f} A {radius} {radius} 0 {large} {sweep} {x2:.1f} {y2:.1f}",
                  color, width)

    def render(self):
        defs = "".join(
            f'<marker id="arrow{c[1:]}" viewBox="0 0 10 10" refX="8.5" refY="5" markerWidth="7" '
            f'markerHeight="7" orient="auto-start-reverse"><path d="M 0 0 L 10 5 L 0 10 z" '
            f'fill="{c}"/></marker>' for c in sorted(self.markers))
        return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width}" '
                f'height="{self.height}" viewBox="0 0 {self.width} {self.height}" '
                f'font-family="DejaVu Sans, Helvetica, Arial, sans-serif">\n'
                f'<rect width="100%" height="100%" fill="#ffffff"/>\n<defs>{defs}</defs>\n'
                + "\n".join(self.items) + "\n</svg>\n")


# --- vector helpers (2D: the plane that holds N, L and V) --------------------------------------


def unit_at(degrees_from_normal):
    """The unit vector at an angle from the normal +y, positive towards +x."""
    a = math.radians(degrees_from_normal)
    return (math.sin(a), math.cos(a))


def normalize(v):
    length = math.hypot(*v)
    return (v[0] / length, v[1] / length)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def reflect(i, n):
    """GLSL's reflect(I, N) = I - 2 (N . I) N."""
    d = dot(n, i)
    return (i[0] - 2 * d * n[0], i[1] - 2 * d * n[1])


def angle_from_normal(v):
    return math.degrees(math.atan2(v[0], v[1]))


# Chapter 06's plane: L at +PHI from the normal, the eye V at PSI (negative: on R's side).
PHI, PSI = 50.0, -20.0


def vectors_of_chapter_06():
    n = (0.0, 1.0)
    to_light, to_eye = unit_at(PHI), unit_at(PSI)
    r = reflect((-to_light[0], -to_light[1]), n)  # reflect(-L, N), as specular.glsl does
    h = normalize((to_light[0] + to_eye[0], to_light[1] + to_eye[1]))
    return {"N": n, "L": to_light, "R": r, "V": to_eye, "H": h}


def surface(svg, cx, cy, half_width):
    svg.line(cx - half_width, cy, cx + half_width, cy, COLORS["surface"], 2.5)
    for k in range(-int(half_width) + 8, int(half_width), 16):
        svg.line(cx + k, cy, cx + k - 9, cy + 9, MUTED, 1)


def draw_vectors(svg, cx, cy, length, vectors, offsets=None):
    for name, v in vectors.items():
        x2, y2 = cx + length * v[0], cy - length * v[1]
        svg.arrow(cx, cy, x2, y2, COLORS[name])
        dx, dy = (offsets or {}).get(name, (0, 0))
        svg.text(x2 + 16 * v[0] + dx, y2 - 16 * v[1] + 6 + dy, name, 18, COLORS[name], "middle",
                 "bold")


def vectors(_root):
    svg = Svg(560, 350)
    cx, cy, length = 280, 250, 190
    surface(svg, cx, cy, 250)
    v = vectors_of_chapter_06()
    draw_vectors(svg, cx, cy, length, v, {"N": (-8, 0), "H": (10, 0)})
    svg.text(cx, cy + 36, "N: the normal   L: to the light   V: to the eye", 14, MUTED)
    svg.text(cx, cy + 58, "R = reflect(−L, N), the mirror direction   H = normalize(L + V)", 14,
             MUTED)
    svg.text(cx, cy + 80, f"(all unit length; L at {PHI:+.0f}° and V at {PSI:+.0f}° from N)"
             .replace("-", "−"), 13, MUTED)
    return svg.render()


def half_angle(_root):
    svg = Svg(560, 350)
    cx, cy, length = 280, 270, 210
    surface(svg, cx, cy, 250)
    v = vectors_of_chapter_06()
    n_deg = 90.0  # the normal, in the arc's anticlockwise-from-+x angles
    angle = {k: n_deg - angle_from_normal(vec) for k, vec in v.items()}
    t = abs(angle_from_normal(v["R"]) - angle_from_normal(v["V"]))
    half = abs(angle_from_normal(v["H"]))
    assert abs(half - t / 2) < 1e-9, "the half-vector angle must be half the reflection angle"
    for name in ("N", "L", "R", "V", "H"):
        vec = v[name]
        dash = "6 4" if name == "L" else None
        svg.arrow(cx, cy, cx + length * vec[0], cy - length * vec[1], COLORS[name], 2.5, dash)
        svg.text(cx + (length + 18) * vec[0], cy - (length + 18) * vec[1] + 6, name, 18,
                 COLORS[name], "middle", "bold")

    def labelled_arc(radius, a, b, color, label, dx, dy):
        svg.arc(cx, cy, radius, a, b, color, 2)
        mid = math.radians((a + b) / 2)
        svg.text(cx + (radius + 14) * math.cos(mid) + dx, cy - (radius + 14) * math.sin(mid) + dy,
                 label, 15, color)

    labelled_arc(150, angle["R"], angle["V"], COLORS["R"], f"t = {t:.0f}°", -30, 0)
    labelled_arc(100, angle["N"], angle["H"], COLORS["H"], f"t/2 = {half:.0f}°", 50, 4)
    labelled_arc(55, angle["N"], angle["L"], COLORS["L"], f"φ = {PHI:.0f}°", 62, 22)
    labelled_arc(70, angle["V"], angle["N"], COLORS["V"], f"ψ = {PSI:.0f}°".replace("-", "−"),
                 -44, 4)
    svg.text(cx, cy + 36, f"Phong compares R with V: the angle t = |ψ + φ| = {t:.0f}°", 14,
             COLORS["R"])
    svg.text(cx, cy + 58, f"Blinn-Phong compares H with N: the angle (φ + ψ)/2 = {half:.0f}° "
             "= t/2", 14, COLORS["H"])
    return svg.render()


# --- chapter 03: a normal under a non-uniform scale ---------------------------------------------

# book/03_inverse_transpose.md's example: a 45° surface, squashed to half its height.
TANGENT, NORMAL, SCALE = (1.0, -1.0), (1.0, 1.0), (1.0, 0.5)


def normal_scale(_root):
    svg = Svg(680, 370)
    m_t = (SCALE[0] * TANGENT[0], SCALE[1] * TANGENT[1])
    m_n = (SCALE[0] * NORMAL[0], SCALE[1] * NORMAL[1])
    it_n = (NORMAL[0] / SCALE[0], NORMAL[1] / SCALE[1])  # (M^-1)^T n for a diagonal M
    assert abs(dot(it_n, m_t)) < 1e-12 and abs(dot(m_n, m_t) - 0.75) < 1e-12

    def fmt(v):
        return f"({v[0]:g}, {v[1]:g})".replace("-", "−")

    def panel(cx, cy, tangent, normals, title):
        unit = 62
        tx, ty = normalize(tangent)
        svg.line(cx - 120 * tx, cy + 120 * ty, cx + 120 * tx, cy - 120 * ty, COLORS["surface"], 3)
        svg.arrow(cx, cy, cx + unit * tangent[0], cy - unit * tangent[1], MUTED, 2)
        svg.text(cx + unit * tangent[0] + 6, cy - unit * tangent[1] + 22, "t", 15, MUTED,
                 "start", italic=True)
        for name, vec, color, anchor, dx, square in normals:
            x2, y2 = cx + unit * vec[0], cy - unit * vec[1]
            svg.arrow(cx, cy, x2, y2, color, 3)
            svg.text(x2 + dx, y2 + 4, name, 15, color, anchor, "bold")
            if square:  # a right-angle mark between the tangent and this normal
                nx, ny = normalize(vec)
                k = 12
                svg.polyline([(cx + k * tx, cy - k * ty), (cx + k * tx + k * nx, cy - k * ty - k * ny),
                              (cx + k * nx, cy - k * ny)], color, 1.5)
        svg.text(cx, 345, title, 15, INK)

    panel(170, 215, TANGENT, [(f"n = {fmt(NORMAL)}", NORMAL, COLORS["N"], "start", 10, True)],
          f"before: t = {fmt(TANGENT)}, n = {fmt(NORMAL)}")
    panel(470, 225, m_t,
          [(f"M n = {fmt(m_n)}", m_n, COLORS["wrong"], "start", 10, False),
           (f"(M⁻¹)ᵀ n = {fmt(it_n)}", it_n, COLORS["right"], "end", -12, True)],
          f"after M = diag({SCALE[0]:g}, {SCALE[1]:g}, 1): M t = {fmt(m_t)}")
    svg.text(20, 28, f"M n is not perpendicular to M t: (M n) · (M t) = {dot(m_n, m_t):g}", 14,
             COLORS["wrong"], "start")
    svg.text(20, 48, f"the inverse-transpose is: ((M⁻¹)ᵀ n) · (M t) = {dot(it_n, m_t):g}", 14,
             COLORS["right"], "start")
    return svg.render()


# --- chapter 07: attenuation curves -------------------------------------------------------------

# book/07_attenuation.md's worked example: range 3, and the classic curve (a = 0) chosen to agree
# with the range-based one at half the range.
RANGE, LINEAR = 3.0, 0.0


def range_attenuation(d, r):
    """attenuation.glsl's range_attenuation: saturate(1 - d^2/r^2)^2, 0 for r <= 0."""
    if r <= 0:
        return 0.0
    falloff = min(1.0, max(0.0, 1.0 - d * d / (r * r)))
    return falloff * falloff


def classic_attenuation(d, a, b):
    """attenuation.glsl's classic_attenuation: 1 / (1 + a d + b d^2)."""
    return 1.0 / (1.0 + a * d + b * d * d)


def matched_quadratic():
    half = RANGE / 2
    return (1.0 / range_attenuation(half, RANGE) - 1.0 - LINEAR * half) / (half * half)


def plot_frame(svg, x0, y0, w, h, x_max, x_ticks, x_label, y_label, x_fmt="{:g}"):
    for k in range(0, 5):
        y = y0 - h * k / 4
        svg.line(x0, y, x0 + w, y, GRID, 1)
        svg.text(x0 - 8, y + 5, f"{k / 4:g}", 13, MUTED, "end")
    for tick in x_ticks:
        x = x0 + w * tick / x_max
        svg.line(x, y0, x, y0 - h, GRID, 1)
        svg.text(x, y0 + 20, x_fmt.format(tick), 13, MUTED)
    svg.line(x0, y0, x0 + w, y0, INK, 1.5)
    svg.line(x0, y0, x0, y0 - h, INK, 1.5)
    svg.text(x0 + w / 2, y0 + 42, x_label, 14, INK)
    svg.text(x0 - 44, y0 - h / 2 - 20, y_label, 14, INK, "middle")


def attenuation(_root):
    b = matched_quadratic()
    svg = Svg(640, 380)
    x0, y0, w, h, d_max = 80, 310, 520, 230, 5.0

    def at(d, value):
        return (x0 + w * d / d_max, y0 - h * value)

    plot_frame(svg, x0, y0, w, h, d_max, [0, 1, 1.5, 2, 3, 4, 5], "distance d", "att")
    samples = [d_max * k / 400 for k in range(401)]
    svg.polyline([at(d, classic_attenuation(d, LINEAR, b)) for d in samples], COLORS["N"], 2.5)
    svg.polyline([at(d, range_attenuation(d, RANGE)) for d in samples], COLORS["L"], 2.5)
    svg.line(*at(RANGE, 0), *at(RANGE, 1), COLORS["L"], 1.2, "5 4")
    for d, value, color, dx, dy, label in (
            (RANGE / 2, range_attenuation(RANGE / 2, RANGE), INK, 8, -8, "both {:.4g}"),
            (RANGE, classic_attenuation(RANGE, LINEAR, b), COLORS["N"], 8, -8, "{:.2f}"),
            (RANGE, range_attenuation(RANGE, RANGE), COLORS["L"], 8, -8, "{:g}"),
            (5.0, classic_attenuation(5.0, LINEAR, b), COLORS["N"], -4, -12, "{:.2f}")):
        x, y = at(d, value)
        svg.add(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="4" fill="{color}"/>')
        svg.text(x + dx, y + dy, label.format(value), 13, color, "start" if dx > 0 else "end")
    linear = f"{LINEAR:g} d + " if LINEAR else ""
    svg.text(x0, 28, f"classic: 1 / (1 + {linear}{b:.4f} d²), equal to the range-based curve "
             "at d = r/2", 14, COLORS["N"], "start")
    svg.text(x0, 50, f"range-based: saturate(1 − d²/r²)² with r = {RANGE:g}, exactly 0 from r on",
             14, COLORS["L"], "start")
    svg.text(at(RANGE, 1)[0] + 6, at(RANGE, 1)[1] + 14, "r", 14, COLORS["L"], "start",
             italic=True)
    return svg.render()


# --- chapter 08: the spot cone ------------------------------------------------------------------

# book/08_point_and_spot_lights.md's falloffs: f = 2 halves at 45°, 16 at about 17°, 40 at 10.6°
# and 128 at 6°. The cone is drawn for CONE_FALLOFF.
FALLOFFS, CONE_FALLOFF = (2, 16, 40, 128), 16
FALLOFF_COLORS = ("#8c3aa8", "#c77700", "#1f5fa8", "#2e8540")


def spot_amount(theta_deg, falloff):
    """spot.glsl's spot_amount for a point theta from the axis: saturate(cos)^falloff, with
    specular_power's x^0 = 1."""
    c = max(0.0, min(1.0, math.cos(math.radians(theta_deg))))
    return 1.0 if falloff == 0 else c ** falloff


def half_angle_of(falloff):
    return math.degrees(math.acos(0.5 ** (1.0 / falloff)))


def spot_cone(_root):
    svg = Svg(700, 360)
    # Left: the light, its axis and a fan of rays shaded by the cone's factor.
    lx, ly, length = 195, 50, 250
    for k in range(-90, 91):
        a = math.radians(k / 2)
        shade = spot_amount(k / 2, CONE_FALLOFF)
        if shade < 0.004:
            continue
        x2, y2 = lx + length * math.sin(a), ly + length * math.cos(a)
        svg.add(f'<line x1="{lx}" y1="{ly}" x2="{x2:.1f}" y2="{y2:.1f}" stroke="#f0a020" '
                f'stroke-opacity="{shade:.3f}" stroke-width="3"/>')
    half = half_angle_of(CONE_FALLOFF)
    for sign in (-1, 1):
        a = math.radians(sign * half)
        svg.line(lx, ly, lx + length * math.sin(a), ly + length * math.cos(a), INK, 1.2, "5 4")
    svg.arrow(lx, ly, lx, ly + length + 10, INK, 2)
    svg.text(lx + 8, ly + length + 22, "axis s", 14, INK, "start")
    svg.add(f'<circle cx="{lx}" cy="{ly}" r="7" fill="#f0a020" stroke="{INK}"/>')
    svg.text(lx, ly - 14, f"a spot with falloff f = {CONE_FALLOFF}", 14, INK)
    svg.arc(lx, ly, 110, -90, -90 + half, INK, 1.5)
    svg.text(lx + 40, ly + 100, f"θ½ = {half:.0f}°", 14, INK, "start")
    # Right: spot(θ) = cos(θ)^f for the chapter's falloffs, with their half angles.
    x0, y0, w, h, t_max = 400, 300, 270, 220, 90.0
    plot_frame(svg, x0, y0, w, h, t_max, [0, 15, 30, 45, 60, 90], "angle θ to the axis",
               "", "{:g}°")
    svg.text(x0 + w / 2, y0 - h - 14, "spot(θ) = saturate(cos θ)ᶠ", 14, INK)
    samples = [t_max * k / 300 for k in range(301)]
    for falloff, color in zip(FALLOFFS, FALLOFF_COLORS):
        points = [(x0 + w * t / t_max, y0 - h * spot_amount(t, falloff)) for t in samples]
        svg.polyline(points, color, 2.2)
        t_half = half_angle_of(falloff)
        x, y = x0 + w * t_half / t_max, y0 - h * 0.5
        svg.add(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.5" fill="{color}"/>')
    for i, (falloff, color) in enumerate(zip(FALLOFFS, FALLOFF_COLORS)):
        svg.text(x0 + w - 4, y0 - 150 + 18 * i,
                 f"f = {falloff}: ½ at {half_angle_of(falloff):.1f}°", 13, color, "end")
    return svg.render()



# --- chapter 11: the sRGB transfer curves -----------------------------------------------------


def srgb_decode(c):
    """IEC 61966-2-1's decode, as chapters/11_textures_and_gamma/srgb.glsl writes it."""
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def srgb_encode(linear):
    c = min(max(linear, 0.0), 1.0)
    return 12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055


def srgb_curves(_root):
    svg = Svg(640, 380)
    x0, y0, w, h = 80, 310, 520, 230

    def at(x, y):
        return (x0 + w * x, y0 - h * y)

    plot_frame(svg, x0, y0, w, h, 1.0, [0, 0.25, 0.5, 0.75, 1], "input value", "output")
    samples = [k / 400 for k in range(401)]
    svg.polyline([at(x, x) for x in samples], GRID, 2, "5 4")
    svg.polyline([at(x, srgb_decode(x)) for x in samples], COLORS["N"], 2.5)
    svg.polyline([at(x, srgb_encode(x)) for x in samples], COLORS["L"], 2.5)
    svg.polyline([at(x, x ** 2.2) for x in samples], MUTED, 1.2, "2 3")
    mid = srgb_decode(128 / 255)
    for x, y, label in ((128 / 255, mid, f"decode(128/255) = {mid:.3f}"),
                        (0.5, srgb_encode(0.5), f"encode(0.5) = {srgb_encode(0.5):.3f}")):
        px, py = at(x, y)
        svg.add(f'<circle cx="{px:.1f}" cy="{py:.1f}" r="4" fill="{INK}"/>')
        svg.text(px + 8, py + 16 if y < 0.5 else py - 8, label, 13, INK, "start")
    svg.text(x0, 28, "decode: linear segment c / 12.92 up to 0.04045, then ((c + 0.055) / 1.055)^2.4",
             14, COLORS["N"], "start")
    svg.text(x0, 50, "encode: its inverse; dotted grey: x^2.2; dashed: the identity (no curve)",
             14, COLORS["L"], "start")
    return svg.render()

# --- chapter 09: std140 --------------------------------------------------------------------------

STD140 = {"int": (4, 4), "float": (4, 4), "uint": (4, 4), "bool": (4, 4),
          "vec2": (8, 8), "vec3": (12, 16), "vec4": (16, 16)}


def glsl_struct(path, name="Light"):
    """[(type, field)] of `struct NAME { ... };` in a GLSL file."""
    text = path.read_text(encoding="utf-8")
    body = re.search(r"struct\s+" + name + r"\s*\{(.*?)\};", text, re.S)
    if not body:
        raise ValueError(f"{path}: no struct {name}")
    code = re.sub(r"//[^\n]*", "", body.group(1))
    return re.findall(r"(\w+)\s+(\w+)\s*;", code)


def std140_layout(fields):
    """[(field, type, offset, size)] and the struct's size (rounded up to 16, as an array
    element's stride): each member at the next multiple of its base alignment."""
    offset, layout = 0, []
    for type_name, field in fields:
        size, align = STD140[type_name]
        offset = -(-offset // align) * align
        layout.append((field, type_name, offset, size))
        offset += size
    return layout, -(-offset // 16) * 16


def cpp_offsets(header):
    """{field: offset} and sizeof from the static_asserts of light_buffer.hpp."""
    text = header.read_text(encoding="utf-8")
    offsets = {f: int(o) for f, o in
               re.findall(r"static_assert\(offsetof\(Light,\s*(\w+)\)\s*==\s*(\d+)", text)}
    size = re.search(r"static_assert\(sizeof\(Light\)\s*==\s*(\d+)", text)
    if not offsets or not size:
        raise ValueError(f"{header}: no static_assert on offsetof(Light, ...) or sizeof(Light)")
    return offsets, int(size.group(1))


FIELD_FILLS = {"vec3": "#dce8f7", "int": "#f7e3cc", "float": "#e3f0dc"}


def byte_map(svg, top, layout, size, title, subtitle, cpp=None):
    """One row of 16 bytes per line; a field is a box over its bytes."""
    cell, left = 38, 70
    svg.text(left, top - 30, title, 15, INK, "start", "bold")
    svg.text(left, top - 11, subtitle, 13, MUTED, "start")
    rows = size // 16
    for row in range(rows):
        y = top + row * 44
        svg.text(left - 10, y + 27, f"{row * 16}", 13, MUTED, "end")
        for byte in range(16):
            svg.rect(left + byte * cell, y, cell, 40, "#ffffff", GRID)
    covered = set()
    for field, type_name, offset, fsize in layout:
        covered.update(range(offset, offset + fsize))
        first, last = offset, offset + fsize - 1
        row = first // 16
        y = top + row * 44
        x = left + (first % 16) * cell
        w = (last - first + 1) * cell
        mismatch = cpp is not None and cpp.get(field) != offset
        svg.rect(x + 1, y + 1, w - 2, 38, FIELD_FILLS.get(type_name, "#eeeeee"),
                 COLORS["wrong"] if mismatch else INK, 2.5 if mismatch else 1)
        svg.text(x + w / 2, y + 17, field, 13 if w > 60 else 11, INK)
        svg.text(x + w / 2, y + 33, f"{type_name} @{offset}", 11, MUTED)
    for byte in range(size):
        if byte not in covered:
            row, col = divmod(byte, 16)
            svg.rect(left + col * cell + 1, top + row * 44 + 1, cell - 2, 38, "#f2f2f2",
                     GRID)
            svg.text(left + col * cell + cell / 2, top + row * 44 + 26, "pad", 10, MUTED)
    return top + rows * 44


def light_layouts(root):
    """The std140 layouts of the chapter's Light and of the starter's, checked against C++."""
    chapter = root / "chapters" / "09_light_structs"
    layout, size = std140_layout(glsl_struct(chapter / "light_block.glsl"))
    offsets, cpp_size = cpp_offsets(chapter / "light_buffer.hpp")
    # The picture is drawn from the GLSL's std140 layout; it must agree with the C++ asserts.
    glsl = {field: offset for field, _, offset, _ in layout}
    if glsl != offsets or size != cpp_size:
        raise ValueError(f"std140 layout of light_block.glsl {glsl} (size {size}) differs from "
                         f"light_buffer.hpp's static_asserts {offsets} (size {cpp_size})")
    starter = std140_layout(glsl_struct(chapter / "exercise" / "light_block.glsl"))
    return (layout, size), starter, offsets


def std140_light(root):
    (layout, size), _, _ = light_layouts(root)
    svg = Svg(700, 80 + size // 16 * 44 + 10)
    byte_map(svg, 60, layout, size,
             f"Chapter 09's Light: {size} bytes, the same in std140 and in C++",
             "offsets from light_buffer.hpp's static_asserts, checked against std140's rules")
    return svg.render()


def std140_hlsl_order(root):
    _, (starter, starter_size), offsets = light_layouts(root)
    svg = Svg(700, 80 + starter_size // 16 * 44 + 10)
    byte_map(svg, 60, starter, starter_size,
             f"The starter's HLSL order (int first): {starter_size} bytes in std140",
             "red: a field that std140 puts where C++ does not write it", offsets)
    return svg.render()



# --- chapter 10: a sphere's screen bounds, and what light lists cost -----------------------------

# book/10_light_culling.md's example: a light at x = 1.4, depth 2.5 with range 1.1, seen by a
# camera whose projection scale is 1 / tan(25 degrees) (fov_y 50).
BOUNDS_CENTER, BOUNDS_DEPTH, BOUNDS_RADIUS = 1.4, 2.5, 1.1


def tangent_slopes(c, depth, r):
    """tile_bounds.cpp's axis_bounds: the slopes x / depth of the two tangents from the eye."""
    distance = math.hypot(c, depth)
    center, half = math.atan2(c, depth), math.asin(r / distance)
    return math.tan(center - half), math.tan(center + half)


def sphere_bounds(_root):
    c, depth, r = BOUNDS_CENTER, BOUNDS_DEPTH, BOUNDS_RADIUS
    low, high = tangent_slopes(c, depth, r)
    svg = Svg(640, 400)
    scale = 80  # pixels per unit
    ex, ey = 140, 365  # the eye; depth grows upwards, x to the right

    def at(x, z):
        return ex + x * scale, ey - z * scale

    svg.line(*at(-1, 0), *at(5, 0), GRID, 1)
    svg.line(*at(-1, 1), *at(5, 1), MUTED, 1.5, "6 4")
    svg.text(*at(-0.95, 1.08), "depth = 1", 13, MUTED, "start")
    cx, cy = at(c, depth)
    svg.add(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="{r * scale:.1f}" fill="#f3e3c0" '
            f'stroke="{COLORS["L"]}" stroke-width="2"/>')
    svg.add(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="3" fill="{COLORS["L"]}"/>')
    svg.text(cx + 8, cy - 6, f"light ({c:g}, {depth:g}), r = {r:g}", 13, COLORS["L"], "start")
    for slope, label in ((low, "low"), (high, "high")):
        svg.line(*at(0, 0), *at(slope * 3.7, 3.7), COLORS["N"], 1.8)
        x, y = at(slope, 1)
        svg.add(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="4" fill="{COLORS["N"]}"/>')
        svg.text(x + 6, y + 18, f"{label} {slope:.3f}", 13, COLORS["N"], "start")
    svg.add(f'<circle cx="{ex}" cy="{ey}" r="5" fill="{INK}"/>')
    svg.text(ex, ey + 24, "eye", 13, INK)
    naive_low, naive_high = (c - r) / depth, (c + r) / depth
    svg.text(20, 28, f"tangent slopes {low:.3f} .. {high:.3f}; the centre's slope ± r / depth "
             f"would give {naive_low:.3f} .. {naive_high:.3f}", 14, INK, "start")
    svg.text(20, 50, "(too narrow: the sphere reaches further sideways than its centre's depth "
             "suggests)", 13, MUTED, "start")
    return svg.render()


LIGHT_COST_METHODS = (("naive", "#6b6f76"), ("per_object", "#c0392b"), ("tiled", "#1f5fa8"),
                      ("clustered", "#2e8540"), ("oracle", "#c77700"))


def read_bench(root):
    path = root / "book" / "benchmarks" / "bench.csv"
    with open(path, encoding="utf-8") as file:
        return list(csv.DictReader(file))


def light_cost(root):
    rows = [r for r in read_bench(root) if r["suite"].startswith("many_lights_")]
    layouts = sorted({r["suite"] for r in rows})
    if not rows:
        raise ValueError("book/benchmarks/bench.csv has no many_lights_ rows: rerun the bench")
    panel_w, panel_h, left, top = 270, 250, 70, 60
    svg = Svg(left + len(layouts) * (panel_w + 40) + 150, top + panel_h + 80)
    times = [float(r["median_ms"]) for r in rows]
    counts = sorted({int(r["lights"]) for r in rows})
    lo, hi = math.floor(math.log10(min(times))), math.ceil(math.log10(max(times)))
    c_lo, c_hi = math.log2(counts[0]), math.log2(counts[-1])
    for p, layout in enumerate(layouts):
        x0 = left + p * (panel_w + 40)
        y0 = top + panel_h

        def at(n, ms, x0=x0, y0=y0):
            u = (math.log2(n) - c_lo) / max(c_hi - c_lo, 1e-9)
            v = (math.log10(ms) - lo) / max(hi - lo, 1e-9)
            return x0 + u * panel_w, y0 - v * panel_h

        for k in range(lo, hi + 1):
            y = at(counts[0], 10 ** k)[1]
            svg.line(x0, y, x0 + panel_w, y, GRID, 1)
            svg.text(x0 - 6, y + 4, f"{10 ** k:g}", 12, MUTED, "end")
        for n in counts:
            x = at(n, 10 ** lo)[0]
            svg.line(x, y0, x, y0 - panel_h, GRID, 1)
            svg.text(x, y0 + 18, str(n), 12, MUTED)
        svg.line(x0, y0, x0 + panel_w, y0, INK, 1.5)
        svg.line(x0, y0, x0, y0 - panel_h, INK, 1.5)
        svg.text(x0 + panel_w / 2, top - 14, layout.replace("many_lights_", "layout "), 14, INK)
        svg.text(x0 + panel_w / 2, y0 + 40, "lights in the scene", 13, INK)
        for method, color in LIGHT_COST_METHODS:
            points = sorted((int(r["lights"]), float(r["median_ms"])) for r in rows
                            if r["suite"] == layout and r["variant"] == method)
            if points:
                svg.polyline([at(n, ms) for n, ms in points], color, 2)
                for n, ms in points:
                    x, y = at(n, ms)
                    svg.add(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3" fill="{color}"/>')
    svg.text(18, top + panel_h / 2, "ms", 13, INK)
    legend_x = left + len(layouts) * (panel_w + 40)
    for i, (method, color) in enumerate(LIGHT_COST_METHODS):
        svg.line(legend_x, top + 10 + 22 * i, legend_x + 24, top + 10 + 22 * i, color, 3)
        svg.text(legend_x + 30, top + 15 + 22 * i, method, 13, INK, "start")
    machine = rows[0]["gl_renderer"]
    svg.text(left, svg.height - 12, f"median frame time at {rows[0]['width']}x{rows[0]['height']}"
             f" (log scales), {machine}, from book/benchmarks/bench.csv", 12, MUTED, "start")
    return svg.render()


# --- chapter 12: GGX against Blinn-Phong at the matched exponent ------------------------------

# book/12_cook_torrance.md's comparison view: roughness 0.15, 0.35 and 0.6 (alpha = roughness^2).
LOBE_ROUGHNESS = (0.35, 0.6)


def ggx_d(cos_h, alpha):
    """brdf.glsl's D_GGX (Walter et al. 2007)."""
    d = cos_h * cos_h * (alpha * alpha - 1.0) + 1.0
    return alpha * alpha / (math.pi * d * d)


def blinn_phong_d(cos_h, alpha):
    """Blinn-Phong as a normalised distribution, (n + 2) / (2 pi) cos^n, n = 2 / alpha^2 - 2."""
    n = 2.0 / (alpha * alpha) - 2.0
    return (n + 2.0) / (2.0 * math.pi) * cos_h ** n


def ggx_lobes(_root):
    svg = Svg(640, 430)
    x0, y0, w, h, t_max = 80, 360, 520, 230, 60.0

    def at(theta, value):
        return (x0 + w * theta / t_max, y0 - h * value)

    plot_frame(svg, x0, y0, w, h, t_max, [0, 10, 20, 30, 40, 50, 60], "angle between N and H (degrees)",
               "D / D(0)")
    samples = [t_max * k / 300 for k in range(301)]
    for line, (roughness, dash) in enumerate(zip(LOBE_ROUGHNESS, (None, "6 4"))):
        alpha = roughness * roughness
        cosines = [math.cos(math.radians(t)) for t in samples]
        for d, color in ((ggx_d, COLORS["H"]), (blinn_phong_d, COLORS["N"])):
            peak = d(1.0, alpha)
            svg.polyline([at(t, d(c, alpha) / peak) for t, c in zip(samples, cosines)], color, 2.5,
                         dash)
        halves = [next(t for t, c in zip(samples, cosines) if d(c, alpha) < d(1.0, alpha) / 2)
                  for d in (ggx_d, blinn_phong_d)]
        svg.text(x0, 76 + 20 * line, f"roughness {roughness:g}{' (dashed)' if dash else ''}: "
                 f"half height at {halves[0]:.1f}° (GGX), {halves[1]:.1f}° (Blinn-Phong)", 13,
                 INK, "start")
    svg.text(x0, 28, "GGX (Walter et al. 2007)", 14, COLORS["H"], "start")
    svg.text(x0, 50, "Blinn-Phong, normalised, exponent 2 / alpha² − 2", 14, COLORS["N"],
             "start")
    return svg.render()


DIAGRAMS = {"vectors": vectors, "half_angle": half_angle, "normal_scale": normal_scale,
            "attenuation": attenuation, "spot_cone": spot_cone, "std140_light": std140_light,
            "std140_hlsl_order": std140_hlsl_order, "sphere_bounds": sphere_bounds,
            "light_cost": light_cost, "srgb_curves": srgb_curves,
            "ggx_lobes": ggx_lobes}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source-root", type=Path, default=Path(__file__).resolve().parent.parent)
    parser.add_argument("out", type=Path)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    for name, draw in DIAGRAMS.items():
        (args.out / f"{name}.svg").write_text(draw(args.source_root.resolve()), encoding="utf-8")
        print(args.out / f"{name}.svg")


if __name__ == "__main__":
    main()
