#!/bin/sh
# The damped residual against CalculiX: a C3D8I cantilever (mkbeam.sh) with
# Rayleigh damping C = beta K, solved by ccx's modal steady-state dynamics
# over 60 modes (*MODAL DAMPING, RAYLEIGH), unit force at the tip (node 255),
# response at mid-span (node 230). dva keeps the first 3 modes (33.5, 67.0,
# 209.9 Hz) with zeta_j = beta w_j / 2 and adds the static residual of the
# rest (ccx static steps, load residual ... frd). The truncated modes' part
# that ccx computes, H_ccx - H_3modes, is compared with R / (1 + i w beta)
# (residual damping beta) and with R (undamped): 5 .. 200 Hz, away (5 %) from
# the retained modes, where the .frd's 6 digits resolve it. The damped form
# carries the imaginary part the undamped one lacks; both keep the static
# residual's (w / w_j)^2 error of the truncated modes' dynamics. Needs ccx.
. "${DVA_SRCDIR:-.}/tests/cli/tap.sh"
dat=$(cd "${DVA_SRCDIR:-.}" && pwd)/tests/data/ccx
if ! command -v ccx >/dev/null 2>&1; then
	echo "1..0 # SKIP ccx (calculix-ccx) is not installed"
	exit 0
fi
B=9.5e-5
sh "$dat/mkbeam.sh" >beam.inp && sed '/^\*STEP/,$d' beam.inp >base.inp
{ cat base.inp; for p in 255 230; do printf '*STEP\n*STATIC\n*CLOAD, OP=NEW\n%s, 3, 1.\n*NODE FILE\nU\n*END STEP\n' $p; done; } >static.inp
# Rayleigh's second line: two unused fields, then alpha (mass) and beta
{ cat base.inp; printf '*STEP\n*FREQUENCY, STORAGE=YES\n60\n*END STEP\n*STEP\n*STEADY STATE DYNAMICS\n5., 200., 20, 1.\n*MODAL DAMPING, RAYLEIGH\n,,0.,%s\n*CLOAD\n255, 3, 1.\n*NODE FILE\nU\n*END STEP\n' $B; } >ssd.inp
for d in beam static ssd; do ccx -i $d >$d.log 2>&1 || { sed 's/^/# /' $d.log | tail; }; done
# ccx's w at node 230 per frequency: DISP (real) and DISPI (imaginary) blocks
awk '/^  100CL/ { f = $3 } /^ -4  DISP / { t = "r" } /^ -4  DISPI/ { t = "i" }
	/^ -1/ && substr($0, 4, 10) + 0 == 230 && t != "" { v = substr($0, 38, 12) + 0; if (t == "r") re[f] = v; else im[f] = v }
	END { for (f in re) printf "%s %.6e %.6e\n", f, re[f], im[f] }' ssd.frd | sort -g >ccx.txt
t "ccx: beam modes, two static steps, a modal steady-state run ($(wc -l <ccx.txt) frequencies)" '[ "$(wc -l <ccx.txt)" -gt 40 ]'
# the 3 retained modes and their Rayleigh damping
awk -v B=$B '/E I G E N V A L U E   O U T P U T/ { t = 1; next } /P A R T I C/ { t = 0 }
	t && NF == 5 && $1 ~ /^[0-9]+$/ && $1 <= 3 { printf "modes damping %.12g %d\n", B * 3.141592653589793 * $4, $1; printf "%.9g\n", $4 > "fm.txt" }' beam.dat >damp.dva
# one export per frequency; the first data row of each is the value at f
exp_rows() { # NAME: every export's first data row, in order
	{ echo "set format csv; set digits 12; load model beam.frd beam.dat; modes keep 1..3"
		cat damp.dva; echo "$2; input node 255; output node 230"
		awk '{ printf "freq %.10g %.10g points 2\nexport frf /proc/self/fd/1\n", $1, $1 * (1 + 1e-9) }' ccx.txt; } >"$1.dva"
	"$DVA" --no-tui -q "$1.dva" 2>"$1.err" | awk -F, 'prev == "h" && $1 ~ /^[0-9]/ { print $1, $2, $3 } { prev = ($1 == "freq_hz") ? "h" : "" }' >"$1.txt"
}
exp_rows modes3 "echo"
exp_rows damped "load residual static.frd nodes 255,230; residual damping beta $B"
exp_rows undamped "load residual static.frd nodes 255,230"
t "dva: one value per ccx frequency (3 modes, damped and undamped residual)" \
	'nf=$(wc -l <ccx.txt); [ "$(wc -l <modes3.txt)" = $nf ] && [ "$(wc -l <damped.txt)" = $nf ] && [ "$(wc -l <undamped.txt)" = $nf ]'
paste ccx.txt modes3.txt damped.txt undamped.txt | awk -v B=$B 'BEGIN { pi = 3.141592653589793; while ((getline l < "fm.txt") > 0) fm[++nm] = l + 0 }
	{ f = $1; if (f > 200) next; for (k = 1; k <= nm; k++) if (f > 0.95 * fm[k] && f < 1.05 * fm[k]) next
		tr = $2 - $5; ti = $3 - $6; dr = $8 - $5; di = $9 - $6; ur = $11 - $5; ui = $12 - $6
		t = sqrt(tr * tr + ti * ti); ed = sqrt((tr - dr)^2 + (ti - di)^2) / t; eu = sqrt((tr - ur)^2 + (ti - ui)^2) / t
		ei = (ti - di) / ti; if (ei < 0) ei = -ei
		n++; if (ed > med) { med = ed; fed = f } if (eu > meu) meu = eu; if (ed >= eu) worse++; if (ui != 0) uim++
		sd += ed; su += eu
		if (f < 20 && ei > mi20) mi20 = ei; if (ei > mi) mi = ei }
	END { printf "%d %.4g %.4g %.4g %.4g %d %d %.4g %.4g %.4g\n", n, med, meu, mi20, mi, worse, uim, fed, sd / n, su / n }' >cmp.txt
read np med meu mi20 mi worse uim fed mean_d mean_u <cmp.txt
t "the truncated modes' part of ccx's response, $np frequencies: damped residual within $med (at $fed Hz), undamped within $meu" \
	'awk -v n=$np -v a=$med -v b=$meu "BEGIN { exit !(n > 30 && a < 0.05 && b > 0.1) }"'
t "the damped residual is closer at every frequency ($worse exceptions), by $mean_d against $mean_u on average" \
	'[ "$worse" = 0 ] && awk -v a=$mean_d -v b=$mean_u "BEGIN { exit !(3 * a < b) }"'
t "its imaginary part = ccx's: within $mi20 below 20 Hz, $mi to 200 Hz (the undamped residual has none: $uim values)" \
	'awk -v a=$mi20 -v b=$mi "BEGIN { exit !(a < 0.01 && b < 0.12) }" && [ "$uim" = 0 ]'
done_testing
