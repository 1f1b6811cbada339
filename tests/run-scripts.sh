#!/bin/sh
# Script tests: each tests/scripts/cases/*.mob is run by mobsh in a scratch
# directory, and its "#>" directives are checked:
#   #> status N         exit status (default 0)
#   #> stdout TEXT      TEXT occurs in standard output
#   #> stderr TEXT      TEXT occurs in standard error
#   #> nostdout TEXT    TEXT does not occur in standard output
#   #> rows N           data rows (lines not blank and not starting with #)
#   #> golden FILE      standard output equals cases/FILE exactly
#   #> exists FILE      FILE was written;   #> absent FILE   it was not
#   #> args ARGS        extra mobsh arguments (before the script)
#   #> stdin            feed the script on standard input instead
#   #> after CMD        then run the shell command CMD in the same directory
#                       ($MOBSH is the mobsh under test)
#   #> same F1 F2       files F1 and F2 are identical
#   #> heavy            the case reads hundreds of MB or runs for minutes
#                       under valgrind (mostly unsteady numerics) and has
#                       no memory path of its own: skipped (and not
#                       counted) when MOBSH_SKIP_HEAVY is set (the sanitizer,
#                       valgrind and distcheck passes of scripts/check);
#                       make check runs it
# MOBSH_AFTER is the mobsh the after-commands run (default: $MOBSH).
# MOBSH_SHARD=K/N runs the K-th of N interleaved shares of the cases
# (case i, counted from 0 in name order, when i % N = K - 1), the man
# page check in the first: N runners at once share the cases on N cores.
# With MOBSH_QUEUE=DIR as well, the N runners instead take the cases in
# turn, each the next one no runner has claimed (mkdir DIR/NAME), so no
# runner idles while another still has a queue of slow cases.
# MOBSH_SKIP_CASES=FILE skips (and does not count) the cases FILE names,
# one a line, '#' comments (scripts/check's valgrind pass: the cases
# whose lines other cases already run under memcheck).
# With MOBSH_CASE_TIMES=FILE, each case appends "SECONDS NAME" to FILE
# (scripts/check prints the slowest, to keep the suite in its budget).
# The after-commands also see $MOBSH_FAKES, the absolute path of
# tests/scripts/fakes (stand-ins for gnuplot that misbehave).
# Prints "scripts: P passed, F failed".
set -u
MOBSH=${MOBSH:-$(pwd)/mobsh}
MOBSH_AFTER=${MOBSH_AFTER:-$MOBSH}
srcdir=${srcdir:-.}
cases="$srcdir/tests/scripts/cases"
MOBSH_FAKES=$(cd "$srcdir/tests/scripts/fakes" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
shard=${MOBSH_SHARD:-1/1}
shard_k=${shard%/*}
shard_n=${shard#*/}
index=-1
# the names of MOBSH_SKIP_CASES on one line, each between spaces
skip_cases=" $(sed 's/#.*//' "${MOBSH_SKIP_CASES:-/dev/null}" | tr -s ' \t\n' '   ') "

fail() {
	echo "FAIL $name: $*"
	ok=0
}

# The case's settings, read by the shell itself from the directives that
# one sed wrote to $dirs (a case otherwise cost a dozen processes).
read_settings() {
	want=0 args= stdin= heavy= rows=
	while IFS= read -r line; do
		v=${line#* }
		[ "$v" = "$line" ] && v=
		case ${line%% *} in
		status) want=$v ;;
		args) args=$v ;;
		stdin) stdin=1 ;;
		heavy) heavy=1 ;;
		rows) rows=$v ;;
		esac
	done <"$dirs"
	want=${want:-0}
}

# The after-commands, in order.
run_after() {
	while IFS= read -r line; do
		case $line in
		"after "*) cmd=${line#after };;
		*) continue ;;
		esac
		(cd "$dir" && MOBSH="$MOBSH_AFTER" MOBSH_FAKES="$MOBSH_FAKES" eval "$cmd") </dev/null >/dev/null 2>&1 ||
			fail "after-command failed: $cmd"
	done <"$dirs"
}

# Whether this runner takes case $name: the index's share, or with
# MOBSH_QUEUE the first runner to claim it.
takes_case() {
	if [ -n "${MOBSH_QUEUE:-}" ]; then
		mkdir "$MOBSH_QUEUE/$name" 2>/dev/null
	else
		[ $((index % shard_n)) -eq $((shard_k - 1)) ]
	fi
}

# Every check on the outputs and files, in the order of the directives
# of each kind: same, stdout, stderr, nostdout, golden, exists, absent.
check_outputs() {
	while IFS= read -r line; do
		v=${line#* }
		[ "$v" = "$line" ] && v=
		case ${line%% *} in
		same) f1=${v%% *} f2=${v#* }
		      cmp -s "$dir/$f1" "$dir/$f2" || fail "$f1 and $f2 differ" ;;
		stdout) grep -qF -- "$v" "$dir/out" || fail "stdout lacks: $v" ;;
		stderr) grep -qF -- "$v" "$dir/err" || fail "stderr lacks: $v" ;;
		nostdout) grep -qF -- "$v" "$dir/out" && fail "stdout has: $v" ;;
		golden) for g in $v; do
		        	cmp -s "$cases/$g" "$dir/out" || fail "stdout differs from $g"
		        done ;;
		exists) for f in $v; do
		        	[ -f "$dir/$f" ] || fail "$f was not written"
		        done ;;
		absent) for f in $v; do
		        	[ ! -e "$dir/$f" ] || fail "$f was written"
		        done ;;
		esac
	done <"$dirs"
}

for mob in "$cases"/*.mob; do
	index=$((index + 1))
	name=${mob##*/}
	name=${name%.mob}
	takes_case || continue
	case $skip_cases in
	*" $name "*) echo "skip $name (${MOBSH_SKIP_CASES##*/})"; continue ;;
	esac
	dir="$work/$name"
	dirs="$work/$name.directives"
	sed -n 's/^#> //p' "$mob" >"$dirs"
	read_settings
	if [ -n "${MOBSH_SKIP_HEAVY:-}" ] && [ -n "$heavy" ]; then
		echo "skip $name (heavy)"
		continue
	fi
	[ -n "${MOBSH_CASE_TIMES:-}" ] && case_start=$(date +%s.%N)
	mkdir -p "$dir"
	cp "$mob" "$dir/"
	ok=1
	if [ -n "$stdin" ]; then
		(cd "$dir" && eval "\"$MOBSH\" $args" <"$name.mob" >out 2>err)
	else
		(cd "$dir" && eval "\"$MOBSH\" $args \"$name.mob\"" </dev/null >out 2>err)
	fi
	got=$?
	[ "$got" = "$want" ] || fail "exit status $got, expected $want"
	run_after
	check_outputs
	if [ -n "$rows" ]; then
		n=$(grep -cv -e '^#' -e '^$' "$dir/out")
		[ "$n" = "$rows" ] || fail "$n data rows, expected $rows"
	fi
	if [ -n "${MOBSH_CASE_TIMES:-}" ]; then
		echo "$(date +%s.%N) $case_start $name" |
			awk '{ printf "%.1f %s\n", $1 - $2, $3 }' >>"$MOBSH_CASE_TIMES"
	fi
	if [ $ok = 1 ]; then
		passed=$((passed + 1))
	else
		failed=$((failed + 1))
		echo "--- stderr of $name:"; head -n 20 "$dir/err"
	fi
done
# The man page's command list is generated from the command table.
if [ "$shard_k" = 1 ]; then
	MOBSH="$MOBSH" sh "$srcdir/scripts/gen-man" "$work/mobsh.1"
	if cmp -s "$work/mobsh.1" "$srcdir/man/mobsh.1"; then
		passed=$((passed + 1))
	else
		echo "FAIL man page: man/mobsh.1 is not in step with the command table (run scripts/gen-man)"
		failed=$((failed + 1))
	fi
fi
echo "scripts: $passed passed, $failed failed"
[ $failed -eq 0 ]
