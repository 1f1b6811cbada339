"""Reads back a one-panel SVG that mobsh drew, for figure tests.

Run as `python3 svg_text.py FIG.svg FIG.png TOL LABEL...` it exits
non-zero, saying why, unless
- the SVG's width and height are in pt and its viewBox counts points;
- it draws no glyph outlines (no <symbol>, no <use> of one: what Cairo's
  SVG surface writes for text);
- every LABEL is the text of a <text> element (its tspans joined), in
  font-family DejaVu Sans;
- each label of the form BASE^SCRIPT (given as "10^-6") is a <text> whose
  SCRIPT is a <tspan> raised by a dy (negative: y grows downwards);
- scripts move by dy alone (no baseline-shift, which Firefox ignores), and
  every character outside a script sits on the baseline: a dy is undone
  after its script;
- the y label (the <text> rotated by -90) exists;
- the main frame (the first closed 5-point polyline, 0.8 pt wide) sits at
  the same fractions of the picture as the frame found in the PNG's pixels
  (png_frame.py), within TOL on each side.
"""
import os
import re
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_frame import frame  # noqa: E402

NS = "{http://www.w3.org/2000/svg}"


def texts(root):
    """(joined text, element) of every <text>."""
    return [("".join(t.itertext()), t) for t in root.iter(NS + "text")]


def svg_frame(root, w, h):
    """The main frame's (left, top, right, bottom) as fractions."""
    for p in root.iter(NS + "polyline"):
        pts = [tuple(map(float, xy.split(","))) for xy in p.get("points").split()]
        if len(pts) == 5 and pts[0] == pts[4] and p.get("stroke-width") == "0.8":
            xs, ys = [x for x, _ in pts], [y for _, y in pts]
            return min(xs) / w, min(ys) / h, max(xs) / w, max(ys) / h
    raise AssertionError("no frame polyline")


def placed_chars(text):
    """(character, baseline offset, innermost element, in a script) for
    each character of a <text>: a dy moves the current position at the
    first character its element holds, and the move stays (SVG 1.1,
    10.5), so a script's dy must be undone by the text after it."""
    out, state = [], {"y": 0.0, "dy": None}

    def emit(chars, el, script):
        for ch in chars or "":
            if state["dy"] is not None:
                state["y"] += state["dy"]
                state["dy"] = None
            out.append((ch, state["y"], el, script))

    def walk(el, script):
        if el.get("dy") is not None:
            state["dy"] = float(el.get("dy"))
        emit(el.text, el, script)
        for sub in el:
            walk(sub, script or sub.get("font-size") is not None)
            emit(sub.tail, el, script)

    walk(text, False)
    return out


def check_baseline(text, el):
    """Why the characters of a <text> outside its scripts are not on the
    baseline (to 0.01 pt, the rounding of three printed dy), or None."""
    if any(t.get("baseline-shift") is not None for t in el.iter()):
        return "%r moves a script by baseline-shift" % text
    off = [(ch, y) for ch, y, _, script in placed_chars(el) if not script]
    bad = [(ch, y) for ch, y in off if abs(y) > 0.01]
    return "%r: %r off the baseline" % (text, bad) if bad else None


def check_script(found, label):
    base, script = label.split("^", 1)
    for text, el in found:
        if text != base + script:
            continue
        chars = placed_chars(el)
        for ts in el.iter(NS + "tspan"):
            inside = set(ts.iter())
            ys = [y for _, y, e, _ in chars if e in inside]
            if "".join(ts.itertext()) == script and ys and max(ys) < 0:
                return None
    return "no <text> %s with a raised <tspan> %s" % (base, script)


def main(svg, png, tol, labels):
    root = ET.parse(svg).getroot()
    bad = []
    w, h = root.get("width"), root.get("height")
    if not (w.endswith("pt") and h.endswith("pt")):
        bad.append("size %s x %s is not in pt" % (w, h))
    w, h = float(w[:-2]), float(h[:-2])
    if [float(v) for v in root.get("viewBox").split()] != [0, 0, w, h]:
        bad.append("viewBox %s does not count points" % root.get("viewBox"))
    if list(root.iter(NS + "symbol")) or list(root.iter(NS + "use")):
        bad.append("glyphs drawn as <symbol>/<use> outlines")
    found = texts(root)
    if not found:
        bad.append("no <text> element")
    for text, el in found:
        if el.get("font-family") != "DejaVu Sans":
            bad.append("text %r in font %r" % (text, el.get("font-family")))
        why = check_baseline(text, el)
        if why:
            bad.append(why)
    have = {t for t, _ in found}
    for label in labels:
        why = check_script(found, label) if "^" in label else (
            None if label in have else "no <text> %r (have %s)" % (label, sorted(have)))
        if why:
            bad.append(why)
    if not any(re.search(r"rotate\(-90\)", el.get("transform") or "") for _, el in found):
        bad.append("no y label rotated by -90")
    if found:
        fs, fp = svg_frame(root, w, h), frame(png)
        for name, a, b in zip(("left", "top", "right", "bottom"), fs, fp):
            if abs(a - b) > float(tol):
                bad.append("frame %s at %.4f in the SVG, %.4f in the PNG" % (name, a, b))
    for b in bad:
        print(b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]))
