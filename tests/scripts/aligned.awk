# aligned.awk - exits 1 (naming the line) unless, in each table of a
# `format column` output, every names, units and data line ends its
# columns at the same positions.  Tables are separated by blank lines;
# the "#" and "units:" leads and other comments ("# verify: ...") are not
# columns.  Usage: awk -f aligned.awk FILE
function ends(line,    pos, out, tok) {
	out = ""
	pos = 0
	while (match(line, /[^ ]+/)) {
		tok = substr(line, RSTART, RLENGTH)
		pos += RSTART + RLENGTH - 1
		if (tok != "#" && tok != "units:")
			out = out " " pos
		line = substr(line, RSTART + RLENGTH)
	}
	return out
}
/^$/ { want = ""; next }
/^# [a-z]+: / && !/^# units: / { next }
/\t/ { print "a tab in line " NR ": " $0; bad = 1; next }
{
	e = ends($0)
	if (want == "") {
		want = e
		lines++
	} else if (e != want) {
		print "line " NR " is not aligned with its header: " $0
		bad = 1
	}
}
END {
	if (!lines) { print "no table"; bad = 1 }
	exit bad
}
