#!/bin/sh
# robust, robust check, optimize ... robust worst|mean on the bundled floor
# model. The corners' worst case is checked against the full solver: every
# corner evaluated by hand (dva set with the absorbers detuned, the
# structure's frequencies scaled in a copy of the model file, solve's band
# mean); the modal-mass change against a model file of heavier modes; a mass
# on nodes against the exact answer (the same mass hung on stiff springs far
# above the grid). A robust design beats the nominal one on the worst case;
# the sampled mean repeats with its seed; bad input is refused and changes
# nothing.
. "$DVA_SRCDIR/tests/cli/tap.sh"
model="$DVA_SRCDIR/share/models/paper-floor.dvm"
# a copy of the model with every modal frequency x $1 and modal mass x $2
scaled() {
	awk -v fs="$1" -v ms="$2" '
		/^modes / { inm = 1; print; next }
		inm && NF == 4 { printf "%s %.17g %.17g %s\n", $1, $2 * fs / sqrt(ms), $3 * ms, $4; next }
		{ inm = 0; print }' "$model"
}
scaled 0.98 1 >lo.dvm
scaled 1.02 1 >hi.dvm
scaled 1 1.1 >heavy.dvm
exc="input node 57,449,91,483 force; output node 270; response transmissibility;
freq 0.5 80 step 0.05; band 30 40; set format csv"
# the same with tables as text (their titles shown)
txt="$exc; set format text"
abs="dva add a node 270 mass 3.9872306545948204 freq 30.5 zeta 0.18; dva add b node 270 mass 1.77 freq 36 zeta 0.1"
tol="robust dva-f 3% dva-zeta 20% temp -10 40 temp-coef -0.3% structure 2%"
"$DVA" --no-tui -c "load model $model; $exc; $abs; $tol; robust check objective mean" >chk.out 2>&1
worst=$(awk -F, '$1 == "worst_corner" { print $2 }' chk.out)
nom=$(awk -F, '$1 == "nominal" { print $2 }' chk.out)
# the 64 corners by hand: 32 absorber corners on each structure
corners() {
	for fa in -1 1; do for za in -1 1; do for fb in -1 1; do for zb in -1 1; do for T in -10 40; do
		awk -v fa=$fa -v za=$za -v fb=$fb -v zb=$zb -v T=$T 'BEGIN {
			t = 1 - 0.003 * (T - 20)
			printf "dva set a freq %.17g zeta %.17g; dva set b freq %.17g zeta %.17g; solve\n",
				30.5 * (1 + 0.03 * fa) * t, 0.18 * (1 + 0.2 * za),
				36 * (1 + 0.03 * fb) * t, 0.1 * (1 + 0.2 * zb) }'
	done; done; done; done; done
}
corners >corners.dva
for m in lo hi; do
	"$DVA" --no-tui -c "load model $m.dvm; $exc; $abs; source corners.dva" 2>&1
done >byhand.out
hand=$(awk -F, '$1 == "mean" { n++; if ($3 > w) w = $3 } END { printf "%.17g %d", w, n }' byhand.out)
echo "# worst corner: robust check $worst, by hand (max of solve over 64 corners) $hand; nominal $nom"
t "the corners' worst case equals the worst of 64 corners solved by hand" \
	"awk -v a='$worst' -v b='$hand' 'BEGIN { split(b, h, \" \"); d = a - h[1]; exit !(h[2] == 64 && (d < 0 ? -d : d) <= 1e-12 * h[1]) }'"
t "the worst corner is named" "grep -q '^worst_corner,.*temperature .*structure x' chk.out"
t "the sensitivity lists every tolerance" \
	"[ \$(grep -c -E '^(a f|b f|a zeta|b zeta|temperature|structure),' chk.out) -eq 6 ]"

# a modal mass change: the heavier modes' file through solve
"$DVA" --no-tui -c "load model $model; $exc; $abs; robust modal-mass 10%; robust check objective mean" >mm.out 2>&1
"$DVA" --no-tui -c "load model heavy.dvm; $exc; $abs; solve" >mmh.out 2>&1
mw=$(awk -F, '$1 == "worst_corner" { print $2 }' mm.out)
mh=$(awk -F, '$1 == "mean" { print $3 }' mmh.out)
echo "# modal masses x 1.1: robust check $mw, the heavier model solved $mh"
t "modal-mass 10%: the loaded corner equals the model with heavier modes" \
	"awk -v a='$mw' -v b='$mh' 'BEGIN { d = a - b; exit !((d < 0 ? -d : d) <= 1e-12 * b) }'"

# a mass on nodes: first order in the mass; against the exact answer (a
# rigid mass: 9 stiff springs of 4/9 kg each, tuned to 5 kHz)
nodes="269,270,271,246,247,248,292,293,294"
"$DVA" --no-tui -c "load model $model; $exc; $abs; robust mass 4kg on $nodes; robust check objective mean" >nm.out 2>&1
rigid=""
for nd in $(echo $nodes | tr , ' '); do rigid="$rigid; dva add m$nd node $nd mass 0.4444444444444444 freq 5000 zeta 0"; done
"$DVA" --no-tui -c "load model $model; $exc; $abs$rigid; solve" >nme.out 2>&1
# the load's end of the sensitivity table (at_high), and the nominal
nw=$(awk -F, '$1 == "nominal" { n = $2 } $1 == "load" { l = $5 } END { print n, l }' nm.out)
ne=$(awk -F, '$1 == "mean" { print $3 }' nme.out)
echo "# 4 kg on 9 floor nodes: nominal and loaded (first order) $nw, exact $ne"
t "mass on nodes: within 1 % of the exact answer, and it moved the response" \
	"awk -v a='$nw' -v b='$ne' 'BEGIN { split(a, v, \" \"); d = v[2] - b; if (d < 0) d = -d; e = v[1] - b; if (e < 0) e = -e; exit !(d <= 0.01 * b && e > 5 * d) }'"

# robust design against the nominal one (peak, out-of-band rule off to
# compare the tunings alone)
rt="robust dva-f 5% dva-zeta 20% structure 3%"
one="dva add a node 270 mu 0.1 mode 7 tune denhartog"
"$DVA" --no-tui -c "load model $model; $exc; $one; $rt; optimize a outside free; robust check" >n.out 2>&1
"$DVA" --no-tui -c "load model $model; $exc; $one; $rt; optimize a outside free robust worst; robust check" >r.out 2>&1
"$DVA" --no-tui -c "load model $model; $txt; $one; $rt; optimize a outside free robust worst" >rt.out 2>&1
get() { awk -F, -v q="$2" '$1 == q { print $2 }' "$1"; }
n0=$(get n.out nominal) w0=$(get n.out worst_corner) n1=$(get r.out nominal) w1=$(get r.out worst_corner)
echo "# peak, nominal design: nominal $n0, worst corner $w0; robust design: nominal $n1, worst corner $w1"
t "the robust design's worst corner is below the nominal design's" \
	"awk -v a='$w1' -v b='$w0' 'BEGIN { exit !(a < 0.95 * b) }'"
t "the robust design loses little at nominal (at most 15 %)" \
	"awk -v a='$n1' -v b='$n0' 'BEGIN { exit !(a >= b * (1 - 1e-9) && a <= 1.15 * b) }'"
t "optimize robust worst reports the worst it minimised" \
	"grep -q '^robust: nominal .*, worst .* (a f ' rt.out && grep -q 'worst of the nominal and all 8 corners' rt.out"

# the sampled mean: the same with the same seed, another with another
sm() {
	"$DVA" --no-tui -c "load model $model; $exc; $abs; $tol samples 40 seed $1; robust check" 2>&1 |
		awk -F, '$1 == "sample_mean" { print $2 }'
}
s1=$(sm 7) s2=$(sm 7) s3=$(sm 8)
echo "# sampled mean over 40: seed 7 $s1, again $s2, seed 8 $s3"
t "the sampled mean repeats with its seed and changes with another" "[ -n '$s1' ] && [ '$s1' = '$s2' ] && [ '$s1' != '$s3' ]"
"$DVA" --no-tui -c "load model $model; $exc; $txt; $one; $rt samples 16 seed 3; optimize a outside free robust mean" >m1.out 2>&1
"$DVA" --no-tui -c "load model $model; $txt; $one; $rt samples 16 seed 3; optimize a outside free robust mean" >m2.out 2>&1
t "optimize robust mean repeats exactly" "grep -q 'mean of 16 samples, seed 3' m1.out && cmp -s m1.out m2.out"

# many absorbers: the bounded set, said so
four="dva add a node 270 mu 0.02 freq 31Hz zeta 0.1; dva add b node 270 mu 0.02 freq 33Hz zeta 0.1;
dva add c node 270 mu 0.02 freq 35Hz zeta 0.1; dva add d node 270 mu 0.02 freq 37Hz zeta 0.1"
"$DVA" --no-tui -c "load model $model; $txt; $four; robust dva-f 3% dva-zeta 20% temp 0 30 temp-coef -0.2%; robust check" >b.out 2>&1
# 2^9 = 512 corners in all; bounded: (4 + 2 * 4) * 2^1 = 24
t "more than 64 corners: the bounded set of (4 + 2n) 2^g, said so" \
	"grep -q 'worst of the nominal and 24 corners: 512 in all, bounded (corners 64)' b.out"

# bad input: refused naming the word, nothing changed
"$DVA" --no-tui -k -c "load model $model; robust dva-f 3%; robust temp -10 40; robust mass 80kg;
robust mass 80kg on 99999; robust temp 40 -10 temp-coef 1%; robust dva-f 3kg; robust" >bad.out 2>&1
t "bad tolerances refused naming the word; the tolerances stay as they were" \
	"grep -q 'a temperature range needs the absorbers. coefficient' bad.out &&
	grep -q 'the added mass needs both: mass KG on NODES' bad.out &&
	grep -q 'no node 99999 in the model' bad.out && grep -q 'temp expects LO HI' bad.out &&
	grep -q '^robust: absorbers f +-3 %, zeta +-0 %; corners up to 64' bad.out"
"$DVA" --no-tui -k -c "load model $model; $exc; $one; optimize a robust worst; optimize a robust sideways" >bad2.out 2>&1
t "optimize robust without tolerances, or a bad word, refused" \
	"grep -q 'no tolerance is set' bad2.out && grep -q \"robust expects worst or mean .* not 'sideways'\" bad2.out"
done_testing
