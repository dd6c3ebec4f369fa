#!/bin/sh
# catalogue FILE.csv: optimize returns absorbers built of catalogue values
# only, and on a small catalogue the best of all its combinations, found here
# by brute force through solve (every combination of masses, springs and
# dampers for two absorbers, the mass budget kept); dva list names the
# catalogue lines; bad files are refused at FILE:LINE:COL and change nothing.
. "$DVA_SRCDIR/tests/cli/tap.sh"
model="$DVA_SRCDIR/share/models/paper-floor.dvm"
cat >parts.csv <<'EOF'
# a small catalogue: 3 masses, 4 springs, 2 dampers
part,m,k,c
A,3,150000,100
B,4.5,200000,250
C,6,260000,
D,,330000,
EOF
setup="load model $model; input node 57,449,91,483 force; output node 270;
response transmissibility; freq 0.5 80 step 0.05; band 30 40; set format csv;
dva add a node 270 mass 4.5 freq 34 zeta 0.1; dva add b node 247 mass 4.5 freq 37 zeta 0.1"
"$DVA" --no-tui -c "$setup; catalogue parts.csv; optimize all objective mean outside free total-mass 9kg vary freq,zeta,mass; dva list; solve" >opt.out 2>&1
# dva list: mass_kg, k and c are columns 3, 6 and 7, the catalogue last
got=$(awk -F, '($1 == "a" || $1 == "b") && $10 == "yes" { printf "%s %s %s %s ", $1, $3, $6, $7 }' opt.out)
mean=$(awk -F, '$1 == "mean" { print $3 }' opt.out)
inlist() { awk -v v="$1" -v col="$2" -F, 'NR > 2 && $col != "" && $col + 0 == v + 0 { f = 1 } END { exit !f }' parts.csv; }
only=1
set -- $got
while [ $# -ge 4 ]; do
	inlist "$2" 2 && inlist "$3" 3 && inlist "$4" 4 || only=0
	shift 4
done
t "the returned absorbers use catalogue values only ($got)" "[ -n '$got' ] && [ $only = 1 ]"
t "dva list names each absorber's catalogue lines" \
	"grep -q '^a,.*,m:[0-9]* k:[0-9]* c:[0-9]*\$' opt.out && grep -q '^b,.*,m:[0-9]* k:[0-9]* c:[0-9]*\$' opt.out"
# brute force: 24 parts per absorber, 576 pairs, those within 9 kg solved
awk 'BEGIN {
	split("3 4.5 6", M, " "); split("150000 200000 260000 330000", K, " "); split("100 250", C, " ")
	for (i = 1; i <= 3; i++) for (j = 1; j <= 4; j++) for (l = 1; l <= 2; l++) {
		n++; pm[n] = M[i]; pk[n] = K[j]; pc[n] = C[l] }
	for (x = 1; x <= n; x++) for (y = 1; y <= n; y++) if (pm[x] + pm[y] <= 9)
		printf "dva set a mass %s k %s c %s; dva set b mass %s k %s c %s; echo %s %s %s %s %s %s; solve\n",
			pm[x], pk[x], pc[x], pm[y], pk[y], pc[y], pm[x], pk[x], pc[x], pm[y], pk[y], pc[y]
}' >brute.dva
"$DVA" --no-tui -c "$setup; source brute.dva" >brute.out 2>&1
best=$(awk -F, 'NF == 1 && $1 ~ / / { cur = $1 } $1 == "mean" { n++; if (bv == "" || $3 < bv) { bv = $3; bc = cur } }
	END { printf "%s|%.17g|%d", bc, bv, n }' brute.out)
echo "# returned: $got mean $mean; brute force over all pairs: $best"
t "the returned design is the brute-force best over all combinations" \
	"awk -v g='$got' -v m='$mean' -v b='$best' 'BEGIN { split(b, q, \"|\"); split(g, x, \" \"); split(q[1], y, \" \");
		same = x[2] == y[1] && x[3] == y[2] && x[4] == y[3] && x[6] == y[4] && x[7] == y[5] && x[8] == y[6]
		d = m - q[2]; if (d < 0) d = -d; exit !(q[3] > 100 && same && d <= 1e-12 * q[2]) }'"
grep -q '^catalogue: .* the best of [0-9]* combinations of the 2 masses nearest each absorber.s optimum, the 3 springs nearest its tuning on each and the 2 dampers' opt.out
t "optimize says how the catalogue search was bounded" "grep -q 'combinations of the 2 masses nearest each absorber.s optimum, the 3 springs nearest its tuning on each and the 2 dampers' opt.out"
"$DVA" --no-tui -c "$setup; catalogue parts.csv; optimize all objective mean outside free total-mass 9kg vary freq,zeta,mass continuous; dva list" >cont.out 2>&1
t "optimize ... continuous keeps the continuous optimum" "grep -q '^a,.*,none\$' cont.out"

# bad files: FILE:LINE:COL, the catalogue as it was
printf 'm,k\n3,1e5\n4,x\n' >bad1.csv
printf 'm,c\n3,10\n' >bad2.csv
printf 'm,k\n3,1e5\n-4,2e5\n' >bad3.csv
printf 'm,k\n3,1e5,7\n' >bad4.csv
"$DVA" --no-tui -k -c "catalogue parts.csv; catalogue bad1.csv; catalogue bad2.csv; catalogue bad3.csv; catalogue bad4.csv; catalogue" >bad.out 2>&1
t "bad catalogue files refused at FILE:LINE:COL; the catalogue unchanged" \
	"grep -q \"bad1.csv:3:3: stiffness 'x' is not a number\" bad.out && grep -q 'bad2.csv:1:1: the header names no stiffness' bad.out &&
	grep -q 'bad3.csv:3:1: mass -4 is not positive' bad.out && grep -q 'bad4.csv:2:7: more fields' bad.out &&
	grep -q 'parts.csv: 3 masses (3 .. 6 kg), 4 springs' bad.out"
done_testing
