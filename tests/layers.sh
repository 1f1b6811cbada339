#!/bin/sh
# The layers of DESIGN.md section 1, enforced by the include paths: a file
# that includes one header of each layer is compiled (preprocessed and
# parsed only) with each layer's CPPFLAGS from Makefile.am, and must
# compile exactly where the design allows that layer to use the other:
# theory and render see only themselves, scene sees theory, render and
# itself, the shell everything below.  Run by make check, which passes
# the flags (MOB_CC, MOB_CFLAGS, MOB_<LAYER>_CPPFLAGS).
set -u
: "${MOB_CC:?run me from make check}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0

header() {
	case $1 in
	theory) echo params.h ;;
	render) echo figure.h ;;
	scene) echo series.h ;;
	shell) echo session.h ;;
	esac
}

flags() {
	case $1 in
	theory) echo "$MOB_THEORY_CPPFLAGS" ;;
	render) echo "$MOB_RENDER_CPPFLAGS" ;;
	scene) echo "$MOB_SCENE_CPPFLAGS" ;;
	shell) echo "$MOB_SHELL_CPPFLAGS" ;;
	esac
}

# allowed USER USED: may layer USER include layer USED?
allowed() {
	case "$1 $2" in
	"theory theory" | "render render") return 0 ;;
	"scene theory" | "scene render" | "scene scene") return 0 ;;
	shell\ *) return 0 ;;
	esac
	return 1
}

for user in theory render scene shell; do
	for used in theory render scene shell; do
		printf '#include "%s"\n' "$(header "$used")" > "$work/probe.c"
		# $(flags) unquoted: a list of -I options
		if $MOB_CC $(flags "$user") $MOB_CFLAGS -fsyntax-only \
			"$work/probe.c" 2> "$work/err"; then
			got=compiles
		else
			got=fails
		fi
		if allowed "$user" "$used"; then want=compiles; else want=fails; fi
		if [ "$got" != "$want" ]; then
			echo "FAIL: $used's $(header "$used") with $user's flags $got (should: $want)"
			sed 's/^/    /' "$work/err" | head -5
			failed=$((failed + 1))
		fi
	done
done
[ "$failed" -eq 0 ] || exit 1
echo "layers: each layer sees exactly the layers it may use"
