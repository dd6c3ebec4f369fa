#!/bin/sh
# Partially coherent inputs for comfort (input ... coherence G coherence-decay
# A seed N): coherence 1 is the load case itself (every 5 s block of export
# comfort, to its 10 digits); coherence 0 makes the four air springs'
# responses add in power (the sum of what each input alone gives, each
# driven by the record, within the scatter of the blocks); a seed repeats
# and another differs; refusals name the reason. The synthesis of the
# channels is checked from the channels in tests/unit/t-coherent. TAP.
. "${DVA_SRCDIR:-.}/tests/cli/tap.sh"
top=$(cd "${DVA_SRCDIR:-.}" && pwd)
m="load model $top/share/models/paper-car.dvm; output node 270; response transmissibility; dva add f1 node 275 mu 0.02 mode 8 freq 33 zeta 0.1"
awk 'NR <= 3 + 61440' "$top/share/signals/airspring-350kmh.csv" >rec.csv # 60 s
in='input node 57,449,91,483 motion speed 97.2 positions 0,2.5,17.5,20'
blocks() { # INPUT OUT.csv
	"$DVA" --no-tui -q -c "$m; load signal rec.csv at input; $1; export comfort $2" >/dev/null 2>err.txt
}
blocks "$in" lc.csv
blocks "$in coherence 1" c1.csv
r=$(paste -d, lc.csv c1.csv | awk -F, 'BEGIN { m = 0 } NR > 1 { for (k = 5; k <= 6; k++) { d = ($k - $(k + 8)) / $k; if (d < 0) d = -d; if (d > m) m = d } } END { printf "%.3g", m }')
t "coherence 1 = the load case (every block, largest relative difference $r)" \
	'awk -v r="$r" "BEGIN { exit !(r <= 1e-9) }"'
# coherence 0: the sum of the mean squares of the four inputs alone
blocks "$in coherence 0" c0.csv
for b in 1 2 3 4; do
	sc=$(case $b in 1) echo 1,0,0,0 ;; 2) echo 0,1,0,0 ;; 3) echo 0,0,1,0 ;; 4) echo 0,0,0,1 ;; esac)
	blocks "input node 57,449,91,483 motion speed 97.2 positions 0,2.5,17.5,20 scale $sc" "one$b.csv"
done
r=$(paste -d, c0.csv one1.csv one2.csv one3.csv one4.csv lc.csv | awk -F, 'NR > 1 { c += $5 * $5; a += $13 * $13 + $21 * $21 + $29 * $29 + $37 * $37; l += $45 * $45 } END { printf "%.4g %.4g %.4g", c, a, l }')
read ms0 msone msl <<EOR
$r
EOR
t "coherence 0: the inputs add in power (sum of block ms $ms0, of the four inputs alone $msone; fully coherent $msl)" \
	'awk -v c=$ms0 -v a=$msone -v l=$msl "BEGIN { d = (c - a) / a; if (d < 0) d = -d; exit !(d < 0.15 && l > 1.2 * c) }"'
blocks "$in coherence 0.5 seed 3" s3.csv
blocks "$in coherence 0.5 seed 3" s3b.csv
blocks "$in coherence 0.5 seed 4" s4.csv
t "a seed repeats its draw, another seed differs" 'cmp -s s3.csv s3b.csv && ! cmp -s s3.csv s4.csv'
out=$("$DVA" --no-tui -q -c "$m; input node 57,449,91,483 coherence 0.5; load signal rec.csv at input; comfort" 2>&1)
t "force inputs: refused, saying why" 'echo "$out" | grep -q "prescribed motions"'
out=$("$DVA" --no-tui -q -c "$m; input node 57 motion coherence 0.5" 2>&1)
t "one input: refused" 'echo "$out" | grep -q "between inputs"'
out=$("$DVA" --no-tui -q -c "$m; input node 57,91 motion seed 3" 2>&1)
t "a seed without coherence: refused" 'echo "$out" | grep -q "seed draws"'
out=$("$DVA" --no-tui -q -c "$m; $in coherence 0.5; load signal rec.csv at input; band 30 40; optimize objective comfort" 2>&1)
t "objective comfort says it takes the inputs fully coherent" 'echo "$out" | grep -q "partially coherent"'
out=$("$DVA" --no-tui -q -c "$m; $in coherence 0.5 coherence-decay 2 seed 9; save session s.dva" 2>&1)
t "save session keeps the coherence" 'grep -q "coherence 0.5 coherence-decay 2 seed 9" s.dva'
done_testing
