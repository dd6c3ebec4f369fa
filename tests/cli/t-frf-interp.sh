#!/bin/sh
# Measured FRFs between their lines: load frf ... interpolate DF. An SDOF
# primary's receptance on lines 0.1 Hz apart (four lines to its half-power
# band) interpolated onto 0.005 Hz: one mode's 1/H is a quadratic in f, so
# the coupled response with an absorber equals the closed form (awk) to
# rounding, where a straight line through H would cut the peak; every result
# on those lines says so; a step outside the measured band is refused. TAP.
. "${DVA_SRCDIR:-.}/tests/cli/tap.sh"
# SDOF primary: m 100 kg, 10 Hz, zeta 2 %, receptance from 5.05 to 14.95 Hz every 0.1 Hz
# (the peak, at 9.996 Hz, between two lines)
awk 'BEGIN { pi = atan2(0, -1); m = 100; k = m * (2 * pi * 10)^2; c = 2 * 0.02 * sqrt(k * m)
	print "freq_hz,H1_1_re,H1_1_im"
	for (i = 0; i < 100; i++) { f = 5.05 + i * 0.1; w = 2 * pi * f; a = k - w * w * m; b = w * c; d = a * a + b * b
		printf "%.17g,%.17g,%.17g\n", f, a / d, -b / d } }' >coarse.csv
# primary + absorber (5 kg, 9.5 Hz, zeta 0.1) in closed form on the 0.005 Hz lines
awk 'BEGIN { pi = atan2(0, -1); m = 100; k = m * (2 * pi * 10)^2; c = 2 * 0.02 * sqrt(k * m)
	m2 = 5; k2 = m2 * (2 * pi * 9.5)^2; c2 = 2 * 0.1 * sqrt(k2 * m2)
	for (i = 0; i <= 1980; i++) { f = 5.05 + i * 0.005; w = 2 * pi * f
		ar = k - w * w * m + k2; ai = w * (c + c2); br = k2 - w * w * m2; bi = w * c2
		dr = ar * br - ai * bi - (k2 * k2 - w * w * c2 * c2); di = ar * bi + ai * br - 2 * k2 * w * c2
		nr = (br * dr + bi * di) / (dr * dr + di * di); ni = (bi * dr - br * di) / (dr * dr + di * di)
		printf "%.12g %.17g %.17g\n", f, nr, ni } }' >closed.txt
abs='input node 1; output node 1; dva add a node 1 mass 5 freq 9.5 zeta 0.1'
"$DVA" --no-tui -c "load frf coarse.csv interpolate 0.005; $abs; set digits 17; export frf i.csv; solve; peaks" >out 2>&1
worst=$(awk -F, 'NR > 1 { print $1, $5, $6 }' i.csv | paste - closed.txt | awk '{ dr = $2 - $5; di = $3 - $6
	e = sqrt(dr * dr + di * di) / sqrt($5 * $5 + $6 * $6); if (e > w) w = e; if (($1 - $4)^2 > 1e-20) w = 1 }
	END { print (NR == 1981 ? w : 1) }')
t "SDOF at 0.1 Hz lines interpolated onto 0.005 Hz, with an absorber: the closed form to $worst over 1981 lines (the CSV's 10 digits)" \
	'awk -v w="$worst" "BEGIN { exit !(w < 2e-9) }"'
t "load frf says the lines are interpolated, from how many, the band and the estimated error" \
	'grep -q "known inside 5.05 .. 14.95 Hz only, on lines 0.005 Hz apart interpolated from the 100 measured (a cubic in H or 1/H): estimated error up to" out'
t "solve, peaks and export frf each say they ran on interpolated lines" \
	'[ "$(grep -c "^note: on 1981 lines interpolated between the 100 measured ones (5.05 .. 14.95 Hz" out)" = 3 ] && grep -q "peaks on the interpolated lines" out'
# the bare peak between the lines 9.95 and 10.05 Hz: the interpolant finds the closed form's
# largest value on the 0.005 Hz lines, where a straight line through H stays at the lines'
"$DVA" --no-tui -c "load frf coarse.csv interpolate 0.005; input node 1; output node 1; set format csv; set digits 12; solve" >bare.out 2>&1
got=$(sed -n 's/^peak,\([^,]*\),.*/\1/p' bare.out)
want=$(awk 'BEGIN { pi = atan2(0, -1); m = 100; k = m * (2 * pi * 10)^2; c = 2 * 0.02 * sqrt(k * m)
	for (i = 0; i <= 1980; i++) { f = 5.05 + i * 0.005; w = 2 * pi * f; a = k - w * w * m; b = w * c; v = 1 / sqrt(a * a + b * b); if (v > x) x = v }
	printf "%.12g", x }')
lines=$(awk -F, 'NR > 1 { v = sqrt($2 * $2 + $3 * $3); if (v > x) x = v } END { printf "%.6g", x }' coarse.csv)
t "the bare peak on the interpolated lines: $got (closed form on the same lines $want; the measured lines' largest $lines)" \
	'awk -v a="$got" -v b="$want" -v l="$lines" "BEGIN { exit !(a != \"\" && (a / b - 1)^2 < 1e-18 && l < 0.99 * b) }"'
"$DVA" --no-tui -c "load frf coarse.csv interpolate 0" >out 2>&1
t "interpolate 0: refused naming the word" 'grep -q "interpolate" out && grep -qi "error\|must\|above" out'
done_testing
