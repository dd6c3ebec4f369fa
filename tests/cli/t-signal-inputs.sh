#!/bin/sh
# A signal at inputs (one measured channel per input node): comfort carries
# channel b through the coupled transmissibility with input b moving and the
# others held, and sums. Checked against the load-case path, a second method:
# four equal channels give the in-phase single-channel result, scaled
# channels the load case's scales, channels delayed by whole samples the load
# case's delays (every 5 s block of export comfort, to its 10 digits); two
# independent channels add in power; mismatches are refused by name. TAP.
. "${DVA_SRCDIR:-.}/tests/cli/tap.sh"
top=$(cd "${DVA_SRCDIR:-.}" && pwd)
car="$top/share/models/paper-car.dvm"
rec="$top/share/signals/airspring-350kmh.csv"
# the first 60 s of the bundled air-spring record (12 blocks)
awk 'NR > 3 && NR <= 3 + 61440 { print $1 }' "$rec" >z.txt
chan() { # FILE AWK-EXPRESSIONS-OF-x[i]-FOR-4-CHANNELS
	awk -v out="$1" "BEGIN { print \"# rate 1024 Hz\" > out; print \"in1-z [mm/s^2],in2-z [mm/s^2],in3-z [mm/s^2],in4-z [mm/s^2]\" > out }
		{ x[NR] = \$1 } END { for (i = 1; i <= NR; i++) print $2 > out }" z.txt
}
chan same.csv 'x[i] "," x[i] "," x[i] "," x[i]'
chan scaled.csv 'x[i] "," 0.5 * x[i] "," 0.25 * x[i] "," 2 * x[i]'
chan delayed.csv 'x[i] "," (i > 26 ? x[i - 26] : 0) "," (i > 184 ? x[i - 184] : 0) "," (i > 211 ? x[i - 211] : 0)'
{ echo "# rate 1024 Hz"; echo "a [mm/s^2]"; cat z.txt; } >one.csv
m="load model $car; output node 270; response transmissibility; dva add f1 node 275 mu 0.02 mode 8 freq 33 zeta 0.1"
in='input node 57,449,91,483 motion'
blocks() { # CASE-INPUT SIGNAL AT OUT
	"$DVA" --no-tui -q -c "$m; $1; load signal $2 at $3; export comfort $4" >/dev/null 2>err.txt
}
agree() { # A.csv B.csv: the largest relative difference of the bare and dva columns
	paste -d, "$1" "$2" | awk -F, 'BEGIN { m = 0; n = 0 } NR > 1 { for (k = 5; k <= 6; k++) { d = ($k - $(k + 8)) / $k; if (d < 0) d = -d; if (d > m) m = d; n++ } } END { printf "%.3g %d\n", m, n }'
}
blocks "$in" one.csv input ref.csv
blocks "$in" same.csv inputs same-out.csv
r=$(agree ref.csv same-out.csv)
t "four equal channels = the in-phase input ($r: largest relative difference, values)" \
	'echo "$r" | awk "{ exit !(\$1 <= 1e-9 && \$2 == 24) }"'
blocks "$in scale 1,0.5,0.25,2" one.csv input refs.csv
blocks "$in" scaled.csv inputs scaled-out.csv
r=$(agree refs.csv scaled-out.csv)
t "channels scaled 1, 0.5, 0.25, 2 = the load case's scales ($r)" \
	'echo "$r" | awk "{ exit !(\$1 <= 1e-9 && \$2 == 24) }"'
blocks "$in delay 0,0.025390625,0.1796875,0.2060546875" one.csv input refd.csv
blocks "$in" delayed.csv inputs delayed-out.csv
r=$(agree refd.csv delayed-out.csv)
t "channels delayed by 0, 26, 184, 211 samples = the load case's delays ($r)" \
	'echo "$r" | awk "{ exit !(\$1 <= 1e-9 && \$2 == 24) }"'
t "the delays matter (in phase and delayed differ)" \
	'agree ref.csv refd.csv | awk "{ exit !(\$1 > 1e-2) }"'
# two independent channels: the responses add in power (ms of both = sum of
# each alone), not in amplitude (which gives nearly twice); the cross term of
# 60 s of a response a few Hz wide scatters by about 1/sqrt(B T) ~ 0.1, so
# the bound is 15 % (here -9 %) against +77 % for amplitudes added
"$DVA" --no-tui -q -c "signal synth duration 60 rate 1024 shape band lo 1 hi 60 rms 0.3 seed 11; signal save w.csv" >/dev/null 2>&1
awk -F, 'NR == FNR { if ($1 ~ /^[-0-9.e+]+$/) w[++k] = $NF; next } FNR > 0 { y[++j] = $1 } END {
	print "# rate 1024 Hz" > "two.csv"; print "in1-z [mm/s^2],in2-z" > "two.csv"
	print "# rate 1024 Hz" > "first.csv"; print "in1-z [mm/s^2],in2-z" > "first.csv"
	print "# rate 1024 Hz" > "second.csv"; print "in1-z [mm/s^2],in2-z" > "second.csv"
	for (i = 1; i <= j; i++) { print y[i] "," w[i] > "two.csv"; print y[i] ",0" > "first.csv"; print "0," w[i] > "second.csv" } }' w.csv z.txt
two='input node 57,91 motion'
blocks "$two" two.csv inputs b2.csv
blocks "$two" first.csv inputs b1.csv
blocks "$two" second.csv inputs bw.csv
r=$(paste -d, b2.csv b1.csv bw.csv | awk -F, 'NR > 1 { s += $6 * $6; a += $14 * $14 + $22 * $22; c += ($14 + $22) * ($14 + $22) } END { printf "%.4g %.4g %.4g\n", s, a, c }')
t "independent channels add in power: sum of block ms, both / each alone / amplitudes added: $r" \
	'echo "$r" | awk "{ exit !(\$1 > 0 && (\$1 - \$2) / \$2 < 0.15 && (\$2 - \$1) / \$2 < 0.15 && \$3 > 1.3 * \$1) }"'
# refusals, named; the session keeps its signal
out=$("$DVA" --no-tui -q -c "$m; input node 57,449,91 motion; load signal same.csv at inputs; comfort" 2>&1)
t "three inputs, four channels: refused" 'echo "$out" | grep -q "4 floor channels along z for 3 input nodes"'
out=$("$DVA" --no-tui -q -c "$m; input node 57,449,91,483; load signal same.csv at inputs; comfort" 2>&1)
t "force inputs: refused (the channels are motions)" 'echo "$out" | grep -q "motion"'
out=$("$DVA" --no-tui -q -c "$m; $in delay 0,0.1,0.2,0.3; load signal same.csv at inputs; comfort" 2>&1)
t "with a load case: refused (the delays would count twice)" 'echo "$out" | grep -q "count twice"'
out=$("$DVA" --no-tui -q -c "$m; $in; load signal same.csv at inputs; band 30 40; optimize objective comfort" 2>&1)
t "objective comfort refuses a signal at inputs, saying why" 'echo "$out" | grep -q "one channel per input"'
out=$("$DVA" --no-tui -q -c "$m; $in; load signal same.csv at inputs; signal" 2>&1)
t "signal says at inputs" 'echo "$out" | grep -q "at inputs"'
done_testing
