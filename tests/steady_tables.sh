#!/bin/sh
# steady_tables.c is generated: regenerate it with tools/steady_tables.py
# and fail on any difference from the committed file (someone edited it by
# hand, or changed the script without regenerating).  Skipped (status 77)
# when python3 or mpmath is missing (Debian: python3-mpmath).
set -u
srcdir=${srcdir:-.}
PYTHON=${PYTHON:-python3}
if ! "$PYTHON" -c 'import mpmath' 2>/dev/null; then
	echo "steady_tables: SKIP: needs $PYTHON with mpmath (Debian: python3-mpmath)"
	exit 77
fi
out=$(mktemp)
trap 'rm -f "$out" "$out.tmp"' EXIT
if ! "$PYTHON" "$srcdir/tools/steady_tables.py" "$out" 2>/dev/null; then
	echo "steady_tables: FAIL: tools/steady_tables.py failed:"
	"$PYTHON" "$srcdir/tools/steady_tables.py" - >/dev/null
	exit 1
fi
if ! cmp -s "$srcdir/src/theory/steady_tables.c" "$out"; then
	diff -u "$srcdir/src/theory/steady_tables.c" "$out" | head -40
	echo "steady_tables: FAIL: src/theory/steady_tables.c differs from what"
	echo "  tools/steady_tables.py writes; regenerate it with"
	echo "  python3 tools/steady_tables.py src/theory/steady_tables.c"
	exit 1
fi
echo "steady_tables: PASS: src/theory/steady_tables.c is what the script writes"
