"""Reads back what mobsh's gnuplot backend drew, for figure tests.

curves(GP) lists the curves of each `plot` command of a FILE.gp script
(panel 1 first, an inset after its panel) as dicts {index, colour, dash,
title}; colour is "#RRGGBB", dash gnuplot's dt number (1 solid, 2
dashed, 3 dotted, 4 dash-dot), title the text gnuplot shows (octal
escapes decoded) or None for notitle.  data(DAT) maps a curve's data
block (index N of the .dat) to its (x, y) lists.
"""
import codecs
import re

CURVE = re.compile(r'datafile index (\d+) using 1:2 with \w+ lc rgb "(#[0-9A-F]{6})"'
                   r' lw [\d.]+ dt (\d)(?: pt \d+ ps [\d.]+)?'
                   r'(?: title "((?:[^"\\]|\\.)*)"| notitle)')


def _text(quoted):
    return codecs.escape_decode(quoted.encode())[0].decode("utf-8")


def curves(gp):
    """The plot commands of gp, each a list of curves."""
    plots = []
    for cmd in re.findall(r'^plot (.*?)(?<!\\)$', open(gp).read().replace("\\\n", " "),
                          re.M):
        plots.append([{"index": int(m.group(1)), "colour": m.group(2),
                       "dash": int(m.group(3)),
                       "title": _text(m.group(4)) if m.group(4) is not None else None}
                      for m in CURVE.finditer(cmd)])
    return plots


def data(dat):
    """Data blocks of dat in order: index N -> (x, y)."""
    blocks, cur = [], None
    for line in open(dat):
        if line.startswith("#"):
            cur = ([], [])
            blocks.append(cur)
        elif line.strip() and cur is not None:
            x, y = line.split()[:2]
            cur[0].append(float(x))
            cur[1].append(float(y))
    return dict(enumerate(blocks))
