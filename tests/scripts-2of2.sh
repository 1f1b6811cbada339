#!/bin/sh
# Share 2 of 2 of the script cases (tests/run-scripts.sh, MOBSH_SHARD): the
# two shares run at once under make -j2 check.
MOBSH_SHARD=2/2 exec sh "${srcdir:-.}/tests/run-scripts.sh"
