#!/usr/bin/env python3
"""valgrind-subset.py - choose the script cases to run under memcheck.

Used by scripts/valgrind-subset, which ran every case once with a gcov
build of mobsh, each case's counters in a directory of its own:

    valgrind-subset.py BUILD GCDA CASES COMMIT TIMES...

BUILD is the coverage build (its .gcno files), GCDA holds one directory
per run (a case's name, or another name for the man page's generator,
whose lines run under memcheck in every pass), CASES the folder of the
.mob files, TIMES files of "SECONDS NAME" lines: the last valgrind pass's
(build-valgrind/*.times) first, the coverage run's after them (a proxy
for a case the last pass skipped).  Prints the skip list for
tests/scripts/valgrind-skip on stdout.

The choice is a greedy weighted set cover: take the case that adds the
most not yet covered lines per second of valgrind time until the chosen
cases execute every line that any case executes, then drop, dearest
first, each chosen case whose lines the others already execute.
"""
import glob
import json
import os
import subprocess
import sys


def run_lines(build, run_dir):
    """The (file, line) pairs one run executed, from gcov's JSON."""
    gcdas = sorted(glob.glob(os.path.join(run_dir, "**", "*.gcda"),
                             recursive=True))
    for gcda in gcdas:
        link = gcda[:-5] + ".gcno"
        if not os.path.exists(link):
            rel = os.path.relpath(gcda, run_dir)
            os.symlink(os.path.join(build, rel[:-5] + ".gcno"), link)
    if not gcdas:
        return set()
    out = subprocess.run(["gcov", "--json-format", "--stdout"] + gcdas,
                         capture_output=True, text=True, cwd=build,
                         check=True).stdout
    lines = set()
    for doc in out.splitlines():
        if not doc.startswith("{"):
            continue
        for f in json.loads(doc)["files"]:
            if f["file"].startswith("/usr"):
                continue
            name = f["file"].split("tree/", 1)[-1]
            lines.update((name, l["line_number"])
                         for l in f["lines"] if l["count"] > 0)
    return lines


def read_costs(paths):
    """Seconds per case, the first file that names a case winning."""
    cost = {}
    for path in paths:
        if not os.path.exists(path):
            continue
        with open(path) as f:
            for row in f:
                seconds, name = row.split()
                cost.setdefault(name, float(seconds))
    return cost


def greedy_cover(lines, free, cost):
    """Cases whose lines, with free, cover every line of every case."""
    universe = set(free).union(*lines.values())
    covered = set(free)
    chosen = []
    # a floor on the cost: a case that took "0.0 s" still costs a run
    def price(n):
        return max(cost.get(n, 1.0), 0.3)
    while covered != universe:
        best = max(sorted(lines),
                   key=lambda n: len(lines[n] - covered) / price(n))
        chosen.append(best)
        covered |= lines[best]
    for n in sorted(chosen, key=lambda n: (-price(n), n)):
        others = set(free).union(*(lines[m] for m in chosen if m != n))
        if lines[n] <= others:
            chosen.remove(n)
    return sorted(chosen), len(universe)


def main():
    build, gcda, cases_dir, commit = sys.argv[1:5]
    cost = read_costs(sys.argv[5:])
    cases = {os.path.basename(p)[:-4]
             for p in glob.glob(os.path.join(cases_dir, "*.mob"))}
    lines, free = {}, set()
    for run in sorted(os.listdir(gcda)):
        got = run_lines(build, os.path.join(gcda, run))
        if run in cases:
            lines[run] = got
        else:
            free |= got
    chosen, n_lines = greedy_cover(lines, free, cost)
    skipped = sorted(set(lines) - set(chosen))
    total = sum(cost.get(n, 1.0) for n in lines)
    kept = sum(cost.get(n, 1.0) for n in chosen)
    print(f"""\
# Script cases that scripts/check's valgrind pass skips: the {len(chosen)}
# cases it runs under memcheck execute every line of mobsh that any of
# the {len(lines)} cases it could run executes ({n_lines} lines, gcov), in
# {kept:.0f} s of the {total:.0f} s all would take under valgrind.  Written by
# scripts/valgrind-subset on {commit}; run it again when cases or code
# moved a lot (a case not named here runs under memcheck).  The native
# make check and the ASan+UBSan pass run every case.""")
    for n in skipped:
        print(n)


if __name__ == "__main__":
    main()
