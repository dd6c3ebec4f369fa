#!/bin/sh
# README "Test and FE in the loop": every sh block of the section runs as
# written (dva on the PATH, the source tree's tests/ and share/ beside it);
# the design it prints is the one the README carries to the FE model; the FE
# model's prediction agrees with the one on the measured FRFs; with ccx, the
# deck with the exported cards has the coupled modes dva predicts; step 4 on
# interpolated lines, sweep n and comfort says what it rests on.
src=${DVA_SRCDIR:-.}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
mkdir bin && ln -s "$DVA" bin/dva && PATH=$tmp/bin:$PATH
ln -s "$src/tests" tests && ln -s "$src/share" share
echo "1..7"
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
nok() { n=$((n + 1)); echo "not ok $n - $1"; [ -f "$2" ] && sed 's/^/# /' "$2"; }
# the section's blocks: b1.sh b2.sh b3.sh (sh), and the plain block after b1 (shown output)
awk '/^## Test and FE in the loop/ { s = 1; next } s && /^## / { s = 0 }
	s && /^```sh$/ { b++; f = "b" b ".sh"; next }
	s && /^```$/ && f == "" && b == 1 && !shown { f = "shown.txt"; shown = 1; next }
	s && /^```$/ { f = ""; next }
	f != "" { print > f }' "$src/README.md"
[ -s b1.sh ] && [ -s b2.sh ] && [ -s b3.sh ] && [ -s shown.txt ] || { echo "Bail out! README section or its blocks not found"; exit 1; }

sh -e b1.sh >b1.out 2>&1 && [ -s predicted.unv ] && ok "step 1 runs: design on the measured FRFs, predicted.unv written" || nok "step 1" b1.out
missing=$(while IFS= read -r l; do grep -qxF -- "$l" b1.out || echo "$l"; done <shown.txt)
[ -z "$missing" ] && ok "the output the README shows is what step 1 prints" || { nok "README output differs from the program's"; echo "$missing" | sed 's/^/# /'; }
# the design step 2 carries: freq and zeta from step 1's optimize, rounded
d=$(awk '$1 == "a" && $2 == "213" { print $3, $4 }' b1.out)
u=$(sed -n 's/.*dva add a node 213 mass 0.2 freq \([0-9.]*\) zeta \([0-9.]*\)$/\1 \2/p' b2.sh)
echo "$d $u" | awk 'NF == 4 { exit !($1 - $3 < 0.05 && $3 - $1 < 0.05 && $2 - $4 < 0.005 && $4 - $2 < 0.005) } { exit 1 }' &&
	ok "step 2 uses step 1's design ($u for $d)" || nok "step 2's design ($u) is not step 1's ($d)" b1.out

sh -e b2.sh >b2.out 2>&1 && [ -s absorber.inp ] || nok "step 2 runs" b2.out
# the peaks on the FE modes (first table of step 2) against those on the measured lines
awk 'FNR == 1 { t = 0; f++ } /^freq_hz/ { t++; next } t == 1 && NF == 5 && $1 ~ /^[0-9.]+$/ { print f, $1, $2 }' b1.out b2.out >pk
awk '{ fq[$1, ++k[$1]] = $2; h[$1, k[$1]] = $3 }
	END { if (k[1] != 2 || k[2] != 2) exit 1
		for (i = 1; i <= 2; i++) { best = 1e9; for (j = 1; j <= 2; j++) { d = fq[2, i] / fq[1, j] - 1; d = d < 0 ? -d : d; if (d < best) { best = d; bj = j } }
			e = h[2, i] / h[1, bj] - 1; e = e < 0 ? -e : e
			printf "# FE peak %s Hz %s, FRF peak %s Hz %s: %.2f %% apart, heights %.2f %%\n", fq[2, i], h[2, i], fq[1, bj], h[1, bj], 100 * best, 100 * e
			# the equal peaks of an optimum are flat-topped: noise and 0.5 Hz lines move
			# where the top sits more than how high it is
			if (best > 0.03 || e > 0.03) bad = 1 }
		exit bad }' pk >cmp.log
[ $? = 0 ] && [ -s absorber.inp ] && ok "step 2: the FE model's peaks within 3 % in frequency and height of the FRF design's" || nok "FE against FRF peaks" cmp.log
cat cmp.log

# step 4: interpolated lines said, the effective mass read, a sweep n row per count, the
# comfort note with the share left out that the README quotes
sh -e b4.sh >b4.out 2>&1 && [ "$(grep -c '^note: on 3401 lines interpolated between the 681 measured ones' b4.out)" = 2 ] &&
	grep -q 'the peak of H_213,213 at .* effective mass .* an estimate (on the interpolated lines)' b4.out &&
	[ "$(grep -c '^[12]   213 ' b4.out)" = 2 ] && grep -q 'outside the band it is taken as 0: 84.7 % of the wb-weighted input energy' b4.out &&
	grep -q '84.7 % of the Wb-weighted input' "$src/README.md" &&
	ok "step 4 runs and says what it rests on: interpolated lines, the effective mass, 84.7 % of the input left out" || nok "step 4" b4.out

if command -v ccx >/dev/null 2>&1; then
	sh -e b3.sh >b3.out 2>&1 && ok "step 3 runs: ccx on the deck with the cards, its modes loaded" || nok "step 3" b3.out
	# ccx's first two modes against dva's undamped peaks (the second table of step 2)
	awk 'FILENAME == "b2.out" && /^freq_hz/ { t++; next } FILENAME == "b2.out" && t == 2 && NF == 5 && $1 ~ /^[0-9.]+$/ { p[++np] = $1 }
		FILENAME == "b3.out" && $1 ~ /^[12]$/ && NF == 7 { c[$1] = $2 }
		END { if (np != 2 || !c[1] || !c[2]) exit 1
			lo = p[1] < p[2] ? p[1] : p[2]; hi = p[1] < p[2] ? p[2] : p[1]
			a = lo / c[1] - 1; b = hi / c[2] - 1; a = a < 0 ? -a : a; b = b < 0 ? -b : b
			printf "# ccx %s %s Hz, dva %s %s Hz: %.3f %% and %.3f %%\n", c[1], c[2], lo, hi, 100 * a, 100 * b
			exit !(a < 0.005 && b < 0.005) }' b2.out b3.out >ccx.cmp
	[ $? = 0 ] && ok "ccx's coupled modes within 0.5 % of dva's undamped prediction (truncation)" || nok "ccx against dva" ccx.cmp
	cat ccx.cmp
else
	n=$((n + 1)); echo "ok $n # SKIP ccx not installed (apt-get install calculix-ccx)"
	n=$((n + 1)); echo "ok $n # SKIP ccx not installed"
fi
