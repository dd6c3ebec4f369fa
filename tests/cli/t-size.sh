#!/bin/sh
# Jobs sized before they allocate: a job whose arrays need more memory than
# the process may still take (ulimit -v, ulimit -d, MemAvailable, or
# DVA_MEMORY) is refused at once with "WORD: needs X (SIZES); the limit is Y
# (WHY)", nothing changes, and the session goes on (dva 0.1.0 hung in
# OpenBLAS's allocator; later the allocation's own failure said "out of
# memory"). The ulimit checks skip in the sanitizer build (AddressSanitizer
# reserves terabytes of address space); those through DVA_MEMORY run in every
# build. TAP.
. "$DVA_SRCDIR/tests/cli/tap.sh"
plate='model plate lx 1.2 ly 0.8 thickness 8mm nx 13 ny 9 modes 12; input node 15; output node 20'
big='model plate lx 1.2 ly 0.8 thickness 8mm nx 50 ny 50 modes 100; input node 15; output node 20'
if ldd "$DVA" 2>/dev/null | grep -q 'libasan\|libubsan'; then
	for i in 1 2 3 4 5 6; do
		n=$((n + 1)); echo "ok $n # SKIP ulimit -v cannot be used with a sanitizer build"
	done
else
	# the issue's own case, then the same session on: the grid as it was set,
	# the model unchanged, a small solve works
	out=$( (ulimit -v 500000; timeout 60 "$DVA" --no-tui -k -c "$plate; freq 1 100 points 10000000; solve; set format csv; model; freq 1 100 points 1000; solve") 2>&1)
	rc=$?
	t "ulimit -v 500000: freq 1 100 points 10000000; solve is refused with its size and the limit (rc $rc)" \
		'[ $rc -ne 124 ] && echo "$out" | grep -q "^-c:1:[0-9]*: solve: needs [0-9.]* MiB (10000000 points); the limit is [0-9.]* MiB (ulimit -v)$"'
	t "... and not by a failed allocation" '! echo "$out" | grep -q "out of memory"'
	t "... the session goes on: the model and the grid as they were, and a 1000-point solve answers" \
		'echo "$out" | grep -q "^nodes,117$" && echo "$out" | grep -q "^grid,\"1 .. 100 Hz, 10000000 points\"$" && echo "$out" | grep -q "^peak,[0-9.e-]*,[0-9.e-]*,"'
	# an optimisation over every node of a larger plate: the plan is sized
	out=$( (ulimit -v 500000; timeout 60 "$DVA" --no-tui -k -c "$big; freq 1 100 points 20000; dva add a node 30 mass 1 mode 1 freq 50 zeta 0.1; optimize vary freq,zeta,node candidates all; set format csv; dva list") 2>&1)
	t "optimize over 2500 candidates x 20000 frequencies x 100 modes: refused with those sizes, the absorber unchanged" \
		'echo "$out" | grep -q "optimize: needs [0-9.]* GiB (20000 frequencies x 2500 candidate nodes x 100 modes); the limit is .* (ulimit -v)$" && echo "$out" | grep -q "^a,30,1,50,0.1,"'
	out=$( (ulimit -v 500000; timeout 60 "$DVA" --no-tui -k -c "$big; freq 1 100 points 20000; dva add a node 30 mass 1 mode 1 freq 50 zeta 0.1; sweep map; export map m.csv") 2>&1)
	t "sweep map of 2500 points x 20000 frequencies: refused, and no map was made" \
		'echo "$out" | grep -q "sweep map: needs [0-9.]* GiB (2500 points x 20000 frequencies); the limit is .* (ulimit -v)$" && [ ! -e m.csv ]'
	out=$( (ulimit -v 500000; timeout 60 "$DVA" --no-tui -k -c "$plate; model plate lx 1 ly 1 thickness 0.01 nx 2000 ny 2000 modes 20; set format csv; model") 2>&1)
	t "model plate of 2000 x 2000 nodes x 20 modes: refused with its sizes, the model before it kept" \
		'echo "$out" | grep -q "model plate: needs [0-9.]* MiB (2000 x 2000 nodes x 20 modes); the limit is .* (ulimit -v)$" && echo "$out" | grep -q "^nodes,117$"'
fi
# DVA_MEMORY sets the limit in place of the system's (every build)
out=$(DVA_MEMORY=30M "$DVA" --no-tui -k -c "$plate; solve; freq 1 100 points 1000000; solve" 2>&1)
t "DVA_MEMORY=30M: a 2000-point solve runs, a million-point one is refused naming DVA_MEMORY" \
	'echo "$out" | grep -q "^peak " && echo "$out" | grep -q "solve: needs 76.3 MiB (1000000 points); the limit is 30.0 MiB (DVA_MEMORY)$"'
out=$(DVA_MEMORY=30M "$DVA" --no-tui -k -c "signal synth duration 4000 rate 1000; signal synth duration 1000 rate 1000; $plate; input node 15 motion; comfort; signal" 2>&1)
t "signal synth of 4e6 samples refused at its duration; 1e6 samples made" \
	'echo "$out" | grep -q "^-c:1:23: signal synth: needs [0-9.]* MiB (4000000 samples); the limit is 30.0 MiB (DVA_MEMORY)$" && echo "$out" | grep -q "1000 Hz, 1000 s"'
t "comfort through the model of those 1e6 samples: refused with the sample count, the signal kept" \
	'echo "$out" | grep -q "comfort: needs [0-9.]* MiB (1000000 samples); the limit is 30.0 MiB (DVA_MEMORY)$" && echo "$out" | grep -q "1000 Hz, 1000000 samples (1000 s)"'
# measured FRFs: the table holds every pair of points at every line
awk 'BEGIN { printf "freq_hz"; for (k = 1; k <= 30; k++) printf ",H%d_%d_re,H%d_%d_im", k, k, k, k; print ""
	for (i = 1; i <= 100; i++) { printf "%d", i; for (k = 1; k <= 30; k++) printf ",1e-6,0"; print "" } }' >drive.csv
out=$(DVA_MEMORY=1M "$DVA" --no-tui -k -c "$plate; load frf drive.csv; set format csv; model" 2>&1)
t "load frf of 30 points x 100 lines under DVA_MEMORY=1M: refused with the table's sizes, the model kept" \
	'echo "$out" | grep -q "load frf: needs 1.4 MiB (30 points x 30 points x 100 lines); the limit is 1.0 MiB (DVA_MEMORY)" && echo "$out" | grep -q "^nodes,117$"'
out=$("$DVA" --no-tui -k -c "load frf drive.csv; set format csv; model" 2>&1)
t "... and read without the limit" 'echo "$out" | grep -q "^nodes,30$"'
out=$(DVA_MEMORY=off "$DVA" --no-tui -c "$plate; freq 1 100 points 100000; solve" 2>&1)
t "DVA_MEMORY=off: no sizing (the job runs)" 'echo "$out" | grep -q "^peak "'
done_testing
