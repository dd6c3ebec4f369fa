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

# ---- comfort from a signal through measured FRFs: the plate's FRFs (1.2 x 0.8 x 8 mm steel,
# 2 %, its 12 analytic modes to 400 Hz summed in awk) at nodes 9, 17, 11 on lines DF apart
plate_at() { # PTS LO DF NF
	awk -v pts="$1" -v lo="$2" -v df="$3" -v nf="$4" 'BEGIN { pi = atan2(0, -1); lx = 1.2; ly = 0.8; h = 0.008; E = 210e9; nu = 0.3; rho = 7850; z = 0.02
		D = E * h^3 / (12 * (1 - nu * nu)); M = rho * h * lx * ly / 4; np = split(pts, p, " ")
		nj = 0
		for (mm = 1; mm <= 20; mm++) for (nn = 1; nn <= 20; nn++) {
			w = pi * pi * (mm * mm / lx^2 + nn * nn / ly^2) * sqrt(D / (rho * h))
			if (w / (2 * pi) <= 400) { nj++; wj[nj] = w
				for (a = 1; a <= np; a++) { i = (p[a] - 1) % 7; j = int((p[a] - 1) / 7)
					ph[nj, a] = sin(mm * pi * i / 6) * sin(nn * pi * j / 4) } } }
		printf "    -1\n   164\n         1SI                            2\n  1.0000000000000000D+00  1.0000000000000000D+00  1.0000000000000000D+00\n  2.7315000000000000D+02\n    -1\n"
		id = 0
		for (a = 1; a <= np; a++) for (b = a; b <= np; b++) { id++
			printf "    -1\n    58\nplate H%d,%d\nNONE\nNONE\nNONE\nNONE\n", p[a], p[b]
			printf "%5d%10d%5d%10d %-10s%10d%4d %-10s%10d%4d\n", 4, id, 1, 0, "NONE", p[a], 3, "NONE", p[b], 3
			printf "%10d%10d%10d%13.5E%13.5E%13.5E\n", 6, nf, 1, lo, df, 0
			printf "%10d%5d%5d%5d %-20s %-20s\n", 18, 0, 0, 0, "Frequency", "Hz"
			printf "%10d%5d%5d%5d %-20s %-20s\n", 8, 1, 0, 0, "Displacement", "m"
			printf "%10d%5d%5d%5d %-20s %-20s\n", 13, 0, 1, 0, "Force", "N"
			printf "%10d%5d%5d%5d %-20s %-20s\n", 0, 0, 0, 0, "NONE", "NONE"
			for (k = 0; k < nf; k++) { f = lo + df * k; w = 2 * pi * f; re = 0; im = 0
				for (j = 1; j <= nj; j++) { ar = wj[j]^2 - w * w; ai = 2 * z * wj[j] * w; d = M * (ar * ar + ai * ai)
					re += ph[j, a] * ph[j, b] * ar / d; im -= ph[j, a] * ph[j, b] * ai / d }
				printf "%25.17E%25.17E%s", re, im, (k % 2 || k == nf - 1) ? "\n" : "" }
			print "    -1" } }'
}
plate() { # DF NF: at nodes 9, 17, 11 from 0.5 Hz
	plate_at "9 17 11" 0.5 "$1" "$2"
}
P='lx 1.2 ly 0.8 thickness 0.008 E 210e9 nu 0.3 rho 7850 zeta 0.02 nx 7 ny 5 fmax 400'
ab='input node 9; output node 17; dva add a node 11 mass 0.8 freq 60 zeta 0.08'
sig='signal synth shape band lo 2 hi 150 rms 1 duration 60 rate 512 seed 1; set format csv; set digits 9; comfort'
"$DVA" --no-tui -c "model plate $P; $ab; $sig" >modal.out 2>&1
nmv() { awk -F, '/^"N_MV,z \(partial/ { print $(NF - 4), $(NF - 2) }' "$1"; }
read mb md <<EOT
$(nmv modal.out)
EOT
for sp in "0.5 800" "2 200"; do
	set -- $sp
	plate "$1" "$2" >p.unv
	"$DVA" --no-tui -c "load frf p.unv; $ab; $sig" >frf.out 2>&1
	read fb fd <<EOT
$(nmv frf.out)
EOT
	eb=$(sed -n 's/.*estimated error of the wb-weighted rms \([^ ]*\) % bare, \([^ ]*\) % with.*/\1/p' frf.out)
	ed=$(sed -n 's/.*estimated error of the wb-weighted rms \([^ ]*\) % bare, \([^ ]*\) % with.*/\2/p' frf.out)
	t "comfort through the plate's FRFs on $1 Hz lines: N_MV,z $fb bare, $fd with the absorber against the modal model's $mb, $md; the differences within the interpolation estimate ($eb %, $ed %)" \
		'awk -v a="$fb" -v b="$mb" -v c="$fd" -v d="$md" -v x="$eb" -v y="$ed" "BEGIN { u = a / b - 1; v = c / d - 1; if (u < 0) u = -u; if (v < 0) v = -v
			exit !(a > 0 && b > 0 && c > 0 && d > 0 && x > 0 && y > 0 && u <= x / 100 && v <= y / 100) }" && grep -q "left out" frf.out'
done
# optimize objective comfort and the sweeps' comfort column on the FRFs (0.5 Hz lines): the optimum's
# comfort within 0.5 % of the modal model's optimum's (their estimates integrate over different grids)
plate 0.5 800 >p.unv
oc='signal synth shape band lo 2 hi 150 rms 1 duration 60 rate 512 seed 1; optimize a objective comfort seed 2; set format csv; set digits 9; comfort; sweep mu 0.02 for a retune none'
"$DVA" --no-tui -c "load frf p.unv; $ab; $oc" >ocf.out 2>&1
"$DVA" --no-tui -c "model plate $P; $ab; dva set a mode 1; $oc" >ocm.out 2>&1
read xb xf <<EOT
$(nmv ocf.out)
EOT
read yb ym <<EOT
$(nmv ocm.out)
EOT
t "optimize a objective comfort on the FRFs: N_MV,z $xf against $ym at the modal model's optimum (bare $xb, $yb); the sweep's comfort column on the FRFs" \
	'awk -v a="$xf" -v b="$ym" "BEGIN { d = a / b - 1; exit !(a > 0 && b > 0 && d * d < 2.5e-5) }" && grep -q "objective comfort on measured FRFs: the estimate integrates over the FRFs. lines" ocf.out && grep -q "^mu,.*,comfort" ocf.out && grep -q "^0.02,11," ocf.out'
# a transmissibility of 1 (output at the input) known on 4 .. 60 Hz only: the a_w the FRFs carry
# against the signal's own a_w says how much of the weighted input was left out, as stated
awk 'BEGIN { print "freq_hz,H1_1_re,H1_1_im"; for (i = 0; i <= 560; i++) { f = 4 + i * 0.1; printf "%.10g,%.10g,%.10g\n", f, 1e-6 / (1 + f / 10), -1e-7 } }' >one.csv
"$DVA" --no-tui -c "load frf one.csv; input node 1; output node 1; signal synth shape band lo 2 hi 150 rms 1 duration 60 rate 512 seed 1; set format csv; set digits 9; comfort method iso2631 weighting wb; signal save s.csv; load signal s.csv at output; comfort method iso2631 weighting wb" >one.out 2>&1
aw=$(sed -n 's/^"a_w z (Wb EN), m\/s^2",\([^,]*\),.*/\1/p' one.out | tr '\n' ' ')
left=$(sed -n 's/.*taken as 0: \([^ ]*\) % of the wb-weighted input energy.*/\1/p' one.out)
t "transmissibility 1 on 4 .. 60 Hz: 1 - (a_w carried / a_w of the signal)^2 = the stated $left % left out within 1 point (a_w $aw); warned past 5 %" \
	'echo "$aw" | awk -v l="$left" "{ r = 1 - (\$1 / \$2)^2; d = r - l / 100; if (d < 0) d = -d; exit !(NF == 2 && l != \"\" && d < 0.01) }" && grep -q "^warning: .* left out of the comfort prediction" one.out'

# ---- coherence carried into the noise analysis: the SDOF primary's receptance (5 .. 15 Hz every
# 0.01 Hz) as UFF 58 with a coherence g2 = 0.98 - 0.3 exp(-((f - 9.3) / 0.3)^2) whose ID line says
# "averaging-10"; the absorber 5 kg, 9.5 Hz, zeta 0.1 at the same point (input = output there, so
# dH_c / H_c = dH / H R / (H + R) exactly to first order). Expected (awk): eps = sqrt(1 - g2) /
# (sqrt(g2) sqrt(20)), the coupled eps times |R / (H + R)|, its largest value and where.
sdof() { # the primary's receptance and the closed-form gain at line k: f re im gain
	awk 'BEGIN { pi = atan2(0, -1); m = 100; k = m * (2 * pi * 10)^2; c = 2 * 0.02 * sqrt(k * m)
		m2 = 5; k2 = m2 * (2 * pi * 9.5)^2; c2 = 2 * 0.1 * sqrt(k2 * m2)
		for (i = 0; i <= 1000; i++) { f = 5 + i * 0.01; w = 2 * pi * f; a = k - w * w * m; b = w * c; d = a * a + b * b
			hr = a / d; hi = -b / d; e = k2 * k2 + w * w * c2 * c2; rr = k2 / e - 1 / (w * w * m2); ri = -w * c2 / e
			sr = hr + rr; si = hi + ri; printf "%.17g %.17g %.17g %.17g\n", f, hr, hi, sqrt((rr * rr + ri * ri) / (sr * sr + si * si)) } }'
}
sdof >sdof.txt
awk 'function g2(f) { return 0.98 - 0.3 * exp(-((f - 9.3) / 0.3)^2) }
	{ f[NR] = $1; re[NR] = $2; im[NR] = $3; n = NR }
	END { printf "    -1\n    58\nH1,1\nNONE\nNONE\nNONE\nNONE\n"
		printf "%5d%10d%5d%10d %-10s%10d%4d %-10s%10d%4d\n", 4, 1, 1, 0, "NONE", 1, 3, "NONE", 1, 3
		printf "%10d%10d%10d%13.5E%13.5E%13.5E\n", 6, n, 1, 5, 0.01, 0
		printf "%10d%5d%5d%5d %-20s %-20s\n", 18, 0, 0, 0, "Frequency", "Hz"
		printf "%10d%5d%5d%5d %-20s %-20s\n", 8, 1, 0, 0, "Displacement", "m"
		printf "%10d%5d%5d%5d %-20s %-20s\n", 13, 0, 1, 0, "Force", "N"
		printf "%10d%5d%5d%5d %-20s %-20s\n", 0, 0, 0, 0, "NONE", "NONE"
		for (k = 1; k <= n; k++) printf "%25.17E%25.17E%s", re[k], im[k], (k % 2 == 0 || k == n) ? "\n" : ""
		printf "    -1\n    -1\n    58\nCoherence 1,1\nNONE\nNONE\nshaker run, averaging-10\nNONE\n"
		printf "%5d%10d%5d%10d %-10s%10d%4d %-10s%10d%4d\n", 6, 2, 1, 0, "NONE", 1, 3, "NONE", 1, 3
		printf "%10d%10d%10d%13.5E%13.5E%13.5E\n", 4, n, 1, 5, 0.01, 0
		for (r = 8; r <= 11; r++) printf "%10d%5d%5d%5d %-20s %-20s\n", r == 8 ? 18 : 0, 0, 0, 0, "NONE", "NONE"
		for (k = 1; k <= n; k++) printf "%20.12E%s", g2(f[k]), (k % 4 == 0 || k == n) ? "\n" : ""
		print "    -1" }' sdof.txt >coh.unv
want=$(awk '{ g2 = 0.98 - 0.3 * exp(-(($1 - 9.3) / 0.3)^2); e = sqrt(1 - g2) / (sqrt(g2) * sqrt(20)); c = e * $4
	if (e > emax) emax = e; if (c > cmax) { cmax = c; fm = $1 } } END { printf "%.3g %.3g %.6g", 100 * emax, 100 * cmax, fm }' sdof.txt)
"$DVA" --no-tui -c "load frf coh.unv; input node 1; output node 1; dva add a node 1 mass 5 freq 9.5 zeta 0.1; solve" >coh.out 2>&1
got=$(sed -n 's/^note: random error from the coherence (10 averages): the driving-point FRFs. up to \([^ ]*\) %; the coupled |H| (first order, through |R \/ (H_PP + R)|) up to \([^ ]*\) % near \([^ ]*\) Hz.*/\1 \2 \3/p' coh.out)
t "coherence with 'averaging-10' in its ID line: the random error of H (largest $(echo $got | cut -d' ' -f1) %) and of the coupled |H| through the gain ($(echo $got | cut -d' ' -f2) % near $(echo $got | cut -d' ' -f3) Hz) as Bendat & Piersol and the closed form give ($want)" \
	'[ -n "$got" ] && [ "$got" = "$want" ] && grep -q "carried as the random error of H_1,1 over 10 averages (as the file" coh.out'
"$DVA" --no-tui -c "load frf coh.unv averages 40; input node 1; output node 1; dva add a node 1 mass 5 freq 9.5 zeta 0.1; solve" >coh40.out 2>&1
t "averages 40 overrides the file's 10: the random error halves (sqrt(10/40))" \
	'grep -q "coherence (40 averages)" coh40.out && awk -v a="$(echo $got | cut -d" " -f2)" -v b="$(sed -n "s/.*the coupled |H| (first order, through |R \/ (H_PP + R)|) up to \([^ ]*\) %.*/\1/p" coh40.out)" "BEGIN { exit !(b > 0 && (b / (a / 2) - 1)^2 < 1e-4) }"'
# the band is what noise of that size does: complex Gaussian noise of eps per part on each line of
# H (awk, seeded), through dva; the relative error of the coupled |H| over the predicted eps g has
# an rms near 1 over the 1001 lines (chi: within 10 %)
awk 'BEGIN { srand(11); pi = atan2(0, -1); print "freq_hz,H1_1_re,H1_1_im" }
	function gauss() { return sqrt(-2 * log(1 - rand())) * cos(2 * pi * rand()) }
	{ g2 = 0.98 - 0.3 * exp(-(($1 - 9.3) / 0.3)^2); e = sqrt(1 - g2) / (sqrt(g2) * sqrt(20)); u = e * gauss(); v = e * gauss()
	  printf "%.17g,%.17g,%.17g\n", $1, $2 + u * $2 - v * $3, $3 + u * $3 + v * $2 }' sdof.txt >noisy.csv
"$DVA" --no-tui -c "load frf noisy.csv; input node 1; output node 1; dva add a node 1 mass 5 freq 9.5 zeta 0.1; set digits 17; export frf n.csv" >n.out 2>&1
chi=$(awk -F, 'NR > 1 { print $7 }' n.csv | paste -d' ' sdof.txt - | awk 'BEGIN { pi = atan2(0, -1) } { f = $1
	m = 100; k = m * (2 * pi * 10)^2; c = 2 * 0.02 * sqrt(k * m); m2 = 5; k2 = m2 * (2 * pi * 9.5)^2; c2 = 2 * 0.1 * sqrt(k2 * m2); w = 2 * pi * f
	ar = k - w * w * m + k2; ai = w * (c + c2); br = k2 - w * w * m2; bi = w * c2
	dr = ar * br - ai * bi - (k2 * k2 - w * w * c2 * c2); di = ar * bi + ai * br - 2 * k2 * w * c2
	nr = (br * dr + bi * di) / (dr * dr + di * di); ni = (bi * dr - br * di) / (dr * dr + di * di); hc = sqrt(nr * nr + ni * ni)
	g2 = 0.98 - 0.3 * exp(-((f - 9.3) / 0.3)^2); e = sqrt(1 - g2) / (sqrt(g2) * sqrt(20))
	z = ($5 - hc) / hc / (e * $4); s += z * z; n++ } END { printf "%.3f", sqrt(s / n) }')
t "noise of the coherence's size on H: the coupled |H|'s error over the band eps |R / (H + R)| has rms $chi over 1001 lines (1 expected)" \
	'awk -v x="$chi" "BEGIN { exit !(x > 0.9 && x < 1.1) }"'

# ---- sweep n, total-mu and robust on measured FRFs, against the modal model they came from: the
# plate's FRFs at nodes 18 (the centre, mode 1's antinode, where mode 2 has its nodal line), 9, 17
# on 0.05 Hz lines 20 .. 100 Hz; the modal model on the same grid. M_1 = rho h lx ly / 4 = 15.072 kg.
plate_at "18 9 17" 20 0.05 1601 >c.unv
M='freq 20 100 step 0.05'
"$DVA" --no-tui -c "load frf c.unv; input node 9; output node 18; set format csv; sweep n 1,2,3 node 18 total-mu 0.05" >sf.out 2>&1
"$DVA" --no-tui -c "model plate $P; $M; input node 9; output node 18; set format csv; sweep n 1,2,3 mode 1 node 18 total-mu 0.05" >sm.out 2>&1
me=$(sed -n 's/^note: the peak of H_18,18 at .* effective mass \([^ ]*\) kg.*an estimate$/\1/p' sf.out)
worst=$(grep '^[123],18,' sf.out | cut -d, -f1,4 >a.txt; grep '^[123],18,' sm.out | cut -d, -f1,4 >b.txt
	paste -d, a.txt b.txt | awk -F, '$1 == $3 { d = $2 / $4 - 1; if (d < 0) d = -d; if (d > w) w = d; n++ } END { printf "%.3g", n == 3 ? w : 1 }')
t "sweep n 1,2,3 node 18 total-mu 0.05 on the FRFs: effective mass $me kg read from H_18,18 (M_1 15.072), the swept peaks within $worst of the modal model's sweep n mode 1" \
	'awk -v m="$me" -v w="$worst" "BEGIN { exit !(m > 0 && (m / 15.072 - 1)^2 < 4e-6 && w < 2e-3) }" && grep -q "total mass 0.7542 kg is mu 0.05 of that effective mass" sf.out'
a='input node 9; output node 18; dva add a node 18 mass 0.5 freq 42 zeta 0.1'
"$DVA" --no-tui -c "load frf c.unv; $a; set format csv; optimize a total-mu 0.05 seed 2; dva list" >of.out 2>&1
"$DVA" --no-tui -c "model plate $P; $M; $a; dva set a mode 1; set format csv; optimize a total-mu 0.05 seed 2; dva list" >om.out 2>&1
mf=$(awk -F, '$1 == "a" && NF > 10 { print $3 }' of.out); mm=$(awk -F, '$1 == "a" && NF > 10 { print $3 }' om.out)
t "optimize a total-mu 0.05 on the FRFs: mass $mf kg = 0.05 x the effective mass read ($me), within 0.2 % of the modal model's $mm (0.05 M_1)" \
	'awk -v a="$mf" -v b="$mm" -v m="$me" "BEGIN { exit !(a > 0 && b > 0 && (a / (0.05 * m) - 1)^2 < 1e-6 && (a / b - 1)^2 < 4e-6 && (b / 0.7536 - 1)^2 < 1e-12) }"'
r='robust dva-f 3% dva-zeta 20%; set format csv; set digits 15; robust check'
"$DVA" --no-tui -c "load frf c.unv; $a; $r" >rf.out 2>&1
"$DVA" --no-tui -c "model plate $P; $M; $a; $r" >rm.out 2>&1
grep '^nominal,\|^worst_corner,\|^sample_mean,' rf.out >rf.txt
grep '^nominal,\|^worst_corner,\|^sample_mean,' rm.out >rm.txt
t "robust check (absorber tolerances) on the FRFs = on the modal model: nominal, worst corner and its name, sampled mean ($(cut -d, -f2 rf.txt | tr '\n' ' '))" \
	'[ "$(wc -l <rf.txt)" = 3 ] && [ "$(cut -d, -f1,4- rf.txt)" = "$(cut -d, -f1,4- rm.txt)" ] && cut -d, -f2 rf.txt >v1.txt && cut -d, -f2 rm.txt >v2.txt && paste -d" " v1.txt v2.txt | awk "{ d = \$1 / \$2 - 1; if (d * d > 1e-20 || !(\$1 > 0)) bad = 1 } END { exit bad }"'
"$DVA" --no-tui -c "load frf c.unv; $a; robust structure 2%; robust check" >rs.out 2>&1
t "robust structure on the FRFs: refused, naming the command and why (no modes to scale)" \
	'grep -q "robust check needs modes for a changed structure" rs.out'
"$DVA" --no-tui -c "load frf c.unv; input node 9; output node 18; sweep n 1,2 total-mu 0.05" >n1.out 2>&1
"$DVA" --no-tui -c "load frf c.unv; input node 9; output node 18; sweep n 1,2 mode 1 node 18" >n2.out 2>&1
t "sweep n on the FRFs without node ID, or with mode J: refused, saying why" \
	'grep -q "sweep n on measured FRFs needs node ID" n1.out && grep -q "sweep n needs modes for a mode number" n2.out'
done_testing
