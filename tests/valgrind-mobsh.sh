#!/bin/sh
# tests/valgrind-mobsh.sh - runs mobsh under valgrind memcheck, for the
# script tests (scripts/check: MOBSH=this tests/run-scripts.sh).
#   MOBSH_REAL       the mobsh binary (default: ./mobsh beside tests/)
#   MOBSH_VG_LOGS    a directory for one log per run (scripts/check reads
#                    them: an error shows even where a test expects status 1)
top=$(cd "$(dirname "$0")/.." && pwd)
real=${MOBSH_REAL:-$top/mobsh}
logs=${MOBSH_VG_LOGS:-/tmp}
exec valgrind --quiet --error-exitcode=1 --leak-check=full \
	--show-leak-kinds=definite,indirect,possible \
	--errors-for-leak-kinds=definite,indirect,possible \
	--suppressions="$top/tests/valgrind.supp" \
	--log-file="$logs/vg.%p.log" "$real" "$@"
