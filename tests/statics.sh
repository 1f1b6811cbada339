#!/bin/sh
# No mutable state in statics (DESIGN.md section 5: none below the shell;
# in the shell, what a session holds lives in mob_session): every
# non-const static variable in src/ must be one of the unavoidable ones
# listed here, each with its reason.  A new one fails this test: put it
# in mob_session, or make it const, or add it here with a reason.
set -u
srcdir=${srcdir:-.}
allowed='
src/shell/commands.c built       the command table index: made once, the same every time
src/shell/sets.c names           the list of parameter names: written once, the same every time
src/shell/interactive.c the_session   readline callbacks take no argument
src/shell/interactive.c got_line      readline callback result
src/shell/interactive.c got_done      readline callback result
src/shell/interactive.c installed     readline callback installed
src/shell/interactive.c ending        signal handler flag
src/shell/interactive.c resized       signal handler flag
src/shell/interactive.c stopped       signal handler flag
src/shell/interactive.c wake_pipe     signal handler self-pipe
src/shell/interactive.c saved         the signal dispositions to restore
src/shell/interactive.c own_cancel    signal handler flag
src/scene/quantity.c built     the part columns of mobility and vacf: made once from the part table, the same every time
src/scene/quantity.c built_once  the call_once flag of built (rows run in OpenMP threads)
src/main.c interrupted   signal handler flag
src/main.c ending        signal handler flag
'
cd "$srcdir" || exit 1
# "static TYPE NAME[...] = ...;" or "... NAME;", not const, not a function
found=$(grep -nE '^[[:space:]]*static[[:space:]]+(volatile[[:space:]]+)?(struct[[:space:]]+)?[A-Za-z_][A-Za-z_0-9]*[[:space:]*]+[A-Za-z_][A-Za-z_0-9]*[[:space:]]*(\[[^]]*\])*[[:space:]]*(=|;)' \
	src/*.c src/*/*.c | grep -v 'static[[:space:]]\{1,\}const[[:space:]]')
failed=0
echo "$found" | while IFS= read -r hit; do
	[ -n "$hit" ] || continue
	file=${hit%%:*}
	name=$(echo "$hit" | sed -E 's/^[^:]*:[0-9]+:[[:space:]]*static[[:space:]]+(volatile[[:space:]]+)?(struct[[:space:]]+)?[A-Za-z_][A-Za-z_0-9]*[[:space:]*]+([A-Za-z_][A-Za-z_0-9]*).*/\3/')
	if ! echo "$allowed" | grep -q "^$file $name "; then
		echo "FAIL: a mutable static: $hit"
		exit 1
	fi
done || failed=1
[ "$failed" -eq 0 ] || exit 1
echo "statics: only the listed mutable statics in src/"
