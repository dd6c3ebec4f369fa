#!/bin/sh
# The design commands on a damped residual (residual damping beta B): the
# plans add R / (1 + i w B) as solve does (checked against CalculiX in
# tests/io/t-ccx-resdamp.sh), so a sweep of one point without retuning gives
# solve's band mean to rounding, on the CalculiX plate's 15 modes with its
# static residual; the damping moves that mean; optimize runs on it. TAP.
. "${DVA_SRCDIR:-.}/tests/cli/tap.sh"
D=$(cd "${DVA_SRCDIR:-.}" && pwd)/tests/data/ccx
m="set format csv; set digits 17; load model $D/plate.frd $D/plate.dat units mm-t-s; load residual $D/static.frd nodes 107,213 units mm-t-s"
d='input node 107; output node 213; freq 20 400 points 600; band 50 300; dva add a node 213 mu 0.05 tune denhartog mode 1'
means() { # BETA: solve's band mean, the sweep's
	"$DVA" --no-tui -q -c "$m; residual damping beta $1; $d; solve; sweep mu 0.05 retune none" 2>&1 |
		awk -F, '$1 == "mean" { a = $3 } $1 ~ /^0.05/ { b = $5 } END { print a, b }'
}
read sd pd <<EOR
$(means 2e-4)
EOR
read su pu <<EOR
$(means 0)
EOR
t "damped residual: the sweep's band mean $pd = solve's $sd" \
	'awk -v a="$sd" -v b="$pd" "BEGIN { d = a - b; if (d < 0) d = -d; exit !(a > 0 && d <= 1e-13 * a) }"'
t "and the damping moves it (undamped: solve $su, sweep $pu)" \
	'awk -v a="$sd" -v b="$su" -v c="$pu" "BEGIN { d = a - b; if (d < 0) d = -d; e = b - c; if (e < 0) e = -e; exit !(d > 1e-5 * a && e <= 1e-13 * b) }"'
out=$("$DVA" --no-tui -q -c "$m; residual damping beta 2e-4; $d; optimize seed 1; solve" 2>&1)
t "optimize runs on the damped residual and lowers the band peak" \
	'echo "$out" | awk -F, "\$1 == \"peak\" { exit !(\$3 < \$2) }"'
done_testing
