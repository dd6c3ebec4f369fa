#!/bin/sh
# The same answer on any BLAS thread count, and a clean end under a memory
# limit: dva runs one BLAS thread (its own threads do the parallel work), so
# an optimisation gives the same design with OPENBLAS_NUM_THREADS unset, 1, 2
# or 4 (dva 0.1.0: 3.71035 with one thread, 3.71054 with two or four); under
# ulimit -v a too large job ends with "out of memory" and dva exits (0.1.0
# hung in OpenBLAS's allocator, and even `echo hi` hung at exit). TAP.
n=0
fail=0
t() { n=$((n + 1)); if eval "$2"; then echo "ok $n - $1"; else echo "not ok $n - $1"; fail=$((fail + 1)); fi; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ex="$DVA_SRCDIR"
cd "$ex" || exit 1
env -u OPENBLAS_NUM_THREADS "$DVA" --no-tui share/examples/paper-final.dva >"$tmp/unset.out" 2>&1
for th in 1 2 4; do
	OPENBLAS_NUM_THREADS=$th "$DVA" --no-tui share/examples/paper-final.dva >"$tmp/$th.out" 2>&1
	t "share/examples/paper-final.dva with OPENBLAS_NUM_THREADS=$th: the same output as unset" 'cmp -s "$tmp/unset.out" "$tmp/$th.out"'
done
t "... and it optimised (a design table was printed)" 'grep -q "optimize peak over 30 .. 40 Hz" "$tmp/unset.out"'
# dva starts itself once more to set the thread count: still named dva in
# ps, top and pgrep (a start through /proc/self/exe is named "exe")
mkfifo "$tmp/in"
"$DVA" --no-tui <"$tmp/in" >/dev/null 2>&1 &
pid=$!
exec 9>"$tmp/in"
i=0
while [ $i -lt 50 ] && ! grep -q '^OPENBLAS_NUM_THREADS=1$' "/proc/$pid/environ" 2>/dev/null; do sleep 0.1; i=$((i + 1)); done
sleep 0.2
comm=$(cat "/proc/$pid/comm" 2>/dev/null)
exec 9>&-
wait $pid
t "after its start with one BLAS thread the process is named dva (ps: '$comm')" '[ "$comm" = dva ]'
# memory limits: AddressSanitizer reserves terabytes of address space, so not in that build
if ldd "$DVA" 2>/dev/null | grep -q 'libasan\|libubsan'; then
	n=$((n + 1)); echo "ok $n # SKIP ulimit -v cannot be used with a sanitizer build"
	n=$((n + 1)); echo "ok $n # SKIP ulimit -v cannot be used with a sanitizer build"
else
	out=$( (ulimit -v 150000; OPENBLAS_NUM_THREADS=4 timeout 30 "$DVA" --no-tui -c 'echo hi') 2>&1)
	rc=$?
	t "under ulimit -v 150000, echo hi prints and exits 0 (rc $rc)" '[ $rc -eq 0 ] && [ "$out" = hi ]'
	# the sizing that refuses it at once is off here (t-size.sh tests it): the
	# allocation's own failure is the backstop
	out=$( (ulimit -v 500000; DVA_MEMORY=off timeout 60 "$DVA" --no-tui -c 'model sdof freq 10 mass 100 zeta 0.02; freq 1 100 points 10000000; solve') 2>&1)
	rc=$?
	t "under ulimit -v 500000 without the sizing, a 10-million-point solve says out of memory (rc $rc)" '[ $rc -ne 0 ] && [ $rc -ne 124 ] && echo "$out" | grep -q "out of memory"'
fi
echo "1..$n"
[ $fail -eq 0 ]
