#!/bin/sh
# limit ... under signal: the stroke under the loaded input signal, from its
# PSD. A primary on a moving base with an absorber: dva list's rms stroke and
# expected peak against the closed form of the two masses on the base
# (complex arithmetic here), integrated over the grid through the signal's
# own Welch PSD (signal psd, computed without the model), and Davenport's
# peak factor from the same spectral moments. Then optimize keeps a stroke
# limit under the signal, and without a signal it is refused.
. "$DVA_SRCDIR/tests/cli/tap.sh"
sig="signal synth shape band lo 2 hi 40 rms 1 duration 600 seed 3"
"$DVA" --no-tui -c "$sig; set format csv; signal psd to 90" >psd.out 2>&1
setup="model sdof freq 10 mass 100 zeta 5% support; input node 0 motion; output node 1;
response transmissibility; freq 0.5 80 step 0.05; dva add a node 1 mass 5 freq 9.5 zeta 0.1; $sig; set format csv"
"$DVA" --no-tui -c "$setup; dva list" >list.out 2>&1
got=$(awk -F, '$1 == "a" { print $18, $19 }' list.out)
ref=$(awk -F, 'NR == FNR { if ($1 + 0 == $1 && NR > 2) { n++; pf[n] = $1; ps[n] = $2 } next }
	function G(f,   k) { for (k = 1; k < n; k++) if (pf[k] <= f && f <= pf[k + 1]) return ps[k] + (f - pf[k]) / (pf[k + 1] - pf[k]) * (ps[k + 1] - ps[k]); return 0 }
	END {
		pi = 3.14159265358979323846; M = 100; k1 = M * (2 * pi * 10) ^ 2; c1 = 2 * 0.05 * sqrt(k1 * M)
		ma = 5; wa = 2 * pi * 9.5; ka = ma * wa * wa; ca = 2 * ma * wa * 0.1
		nf = 0; for (f = 0.5; f <= 80 + 1e-9; f += 0.05) fr[++nf] = f
		for (i = 1; i <= nf; i++) {
			f = fr[i]; w = 2 * pi * f
			# X1 / Y = (k1 + i w c1) / (a11 - (ka + i w ca)^2 / a22), stroke = X1 w^2 ma / a22
			br = ka; bi = w * ca; a22r = ka - w * w * ma; a22i = w * ca
			# b^2 / a22
			b2r = br * br - bi * bi; b2i = 2 * br * bi; d = a22r * a22r + a22i * a22i
			qr = (b2r * a22r + b2i * a22i) / d; qi = (b2i * a22r - b2r * a22i) / d
			a11r = k1 + ka - w * w * M - qr; a11i = w * (c1 + ca) - qi
			nr = k1; ni = w * c1; d2 = a11r * a11r + a11i * a11i
			x1 = sqrt((nr * nr + ni * ni) / d2)
			s = x1 * ma / sqrt(d)           # |stroke| per input acceleration
			lo = i > 1 ? fr[i - 1] : f; hi = i < nf ? fr[i + 1] : f
			g = G(f) * (hi - lo) / 2
			m0 += s * s * g; m2 += w * w * s * s * g
		}
		rms = sqrt(m0); nu = sqrt(m2 / m0) / (2 * pi); q = sqrt(2 * log(nu * 600))
		printf "%.17g %.17g", rms, rms * (q + 0.5772 / q)
	}' psd.out psd.out)
echo "# stroke under the signal: dva list (rms, peak) $got; closed form through the PSD $ref"
t "the rms stroke and its expected peak equal the closed form through the signal's PSD" \
	"awk -v a='$got' -v b='$ref' 'BEGIN { split(a, x, \" \"); split(b, y, \" \");
		d1 = x[1] / y[1] - 1; d2 = x[2] / y[2] - 1; if (d1 < 0) d1 = -d1; if (d2 < 0) d2 = -d2
		exit !(y[1] > 0 && d1 < 1e-9 && d2 < 1e-9) }'"
# a limit of 80 % of the free design's peak under the signal, kept by optimize
peak=$(echo "$got" | awk '{ print $2 }')
lim=$(awk -v p="$peak" 'BEGIN { printf "%.6g", 0.8 * p * 1e3 }')
"$DVA" --no-tui -c "$setup; band 5 15; limit stroke ${lim}mm under signal; optimize a outside free; dva list" >opt.out 2>&1
p1=$(awk -F, '$1 == "a" && $10 == "yes" { print $21 }' opt.out)
echo "# limit ${lim} mm under the signal: the optimised design's expected peak $p1 m"
t "optimize keeps the stroke limit under the signal" \
	"awk -v p='$p1' -v l='$lim' 'BEGIN { exit !(p > 0 && p <= l * 1e-3 * (1 + 1e-9)) }' &&
	grep -q '^stroke under the signal (expected peak): at most .* of the limit' opt.out && ! grep -q broken opt.out"
"$DVA" --no-tui -k -c "model sdof freq 10 mass 100 zeta 5%; dva add a node 1 mass 5 freq 9.5 zeta 0.1;
limit stroke 1mm under signal; limit; optimize a band 5 15" >nosig.out 2>&1
t "without a signal: the limit under it is refused at optimize, the setting printed" \
	"grep -q 'limits under the loaded signal (expected peak): stroke 0.001 m' nosig.out &&
	grep -q 'the limits under the signal need a signal at the input' nosig.out"
done_testing
