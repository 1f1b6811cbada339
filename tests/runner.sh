#!/bin/sh
# The script runner's machinery that scripts/check relies on, on three
# stand-in cases run by a stand-in mobsh (true): MOBSH_SKIP_CASES leaves
# out (and does not count) what its file names; two runners sharing a
# MOBSH_QUEUE run each case exactly once; and every name in
# tests/scripts/valgrind-skip is a case (a renamed case would run under
# memcheck again, a stale name would hide that the list needs writing).
set -u
srcdir=${srcdir:-.}
runner="$srcdir/tests/run-scripts.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
fail() {
	echo "FAIL runner: $*"
	failed=$((failed + 1))
}

# a source tree of three cases that pass with any mobsh exiting 0
mkdir -p "$work/src/tests/scripts/cases" "$work/src/tests/scripts/fakes"
for c in a b c; do
	echo '#> status 0' >"$work/src/tests/scripts/cases/$c.mob"
done
printf '# comment\nb\n' >"$work/skip"
mkdir "$work/q0" "$work/q1"
# "scripts: P passed, F failed" of one runner, its environment given
passed_of() {
	env "$@" MOBSH=true srcdir="$work/src" sh "$runner" 2>&1 |
		sed -n 's/^scripts: \([0-9]*\) passed, 0 failed$/\1/p'
}

# share 2 of 2 (no man page check), all three cases by the queue
got=$(passed_of MOBSH_SHARD=2/2 MOBSH_SKIP_CASES="$work/skip" MOBSH_QUEUE="$work/q0")
[ "$got" = 2 ] || fail "MOBSH_SKIP_CASES naming b: '$got' passed, expected 2"

passed_of MOBSH_SHARD=2/2 MOBSH_QUEUE="$work/q1" >"$work/one" &
passed_of MOBSH_SHARD=2/2 MOBSH_QUEUE="$work/q1" >"$work/two"
wait
got=$(($(cat "$work/one") + $(cat "$work/two")))
[ "$got" = 3 ] || fail "two runners on one queue ran $got cases, expected 3"

stale=
for name in $(sed 's/#.*//' "$srcdir/tests/scripts/valgrind-skip"); do
	[ -f "$srcdir/tests/scripts/cases/$name.mob" ] || stale="$stale $name"
done
[ -z "$stale" ] || fail "tests/scripts/valgrind-skip names no case:$stale"
echo "runner: $((3 - failed)) passed, $failed failed"
[ $failed -eq 0 ]
