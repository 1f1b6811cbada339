# finite_err.awk: exits 1 (printing the row) when a table row has a field
# that is inf or nan, or an err column that is not > 0; each table's
# header "# name ..." says which column is err.  Exits 1 on no rows.
# (Fields are forced to numbers with +0: mawk reads a subnormal as text.)
function bad() { print "bad row: " $0; failed = 1 }
/^# units:/ { next }
/^# / { ec = 0; for (i = 2; i <= NF; i++) if ($i == "err") ec = i - 1; next }
/^#/ || NF == 0 { next }
{
	for (i = 1; i <= NF; i++)
		if ($i ~ /inf|nan/)
			bad()
	if (ec && !($ec + 0 > 0))
		bad()
	rows++
}
END { exit failed || rows == 0 }
