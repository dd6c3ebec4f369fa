#!/bin/sh
# The teaching scripts: each runs in batch (pauses do nothing) and shows what
# its comments promise, against the closed forms: Den Hartog's peaks at
# sqrt(1 + 2/mu) static deflections, the fixed points' height, two absorbers
# lowering both modes. In the workbench a pause waits for a key.
n=0
fails=0
ok() { n=$((n + 1)); if [ "$1" -eq 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fails=$((fails + 1)); fi; }
[ -x "$DVA" ] || { echo "1..0 # SKIP DVA not set"; exit 0; }
ex="$DVA_SRCDIR/share/examples"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dva-teach.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
export XDG_STATE_HOME="$tmp/state" HOME="$tmp" LC_ALL=C
unset DISPLAY
k=394784.176 # 100 kg (2 pi 10 Hz)^2

for f in "$ex"/teach-*.dva; do
	"$DVA" "$f" > "$tmp/$(basename "$f").out" 2>&1
	ok $? "$(basename "$f") runs in batch"
done

# mass ratio: the sweep's peaks times k against sqrt(1 + 2/mu), within 1%
awk -v k=$k '
	/^ *0\.[0-9]+ +1 / { mu = $1; peak = $4; want = sqrt(1 + 2 / mu); got = peak * k
		n++; if (got / want < 0.99 || got / want > 1.01) { bad++; printf "# mu %s: %g vs %g\n", mu, got, want } }
	END { exit !(n == 5 && !bad) }' "$tmp/teach-mass-ratio.dva.out"
ok $? "mass ratio: five Den Hartog peaks at sqrt(1 + 2/mu) within 1%"

# fixed points: the tuned absorber's two peaks at 1.622e-5 m/N (6.403 / k), within 0.5%
awk -v k=$k '
	/^peaks of the receptance/ { on = 1; next }
	on && /^[0-9]/ { got = $2 * k; want = sqrt(1 + 2 / 0.05); n++
		if (got / want < 0.995 || got / want > 1.005) bad++ }
	END { exit !(n == 2 && !bad) }' "$tmp/teach-fixed-points.dva.out"
ok $? "fixed points: the optimum's two peaks at sqrt(1 + 2/mu) = 6.403 static deflections"
grep -c "^kept curve" "$tmp/teach-fixed-points.dva.out" | grep -qx 5
ok $? "fixed points: five damping values kept for the plot"

# two against one: with one absorber mode 2's peak is unchanged; with two, every peak drops by > 50%
awk '
	/^peaks of the receptance/ { set++; next }
	set == 1 && /^[0-9]/ && $1 > 25 && $1 < 28 { if ($4 > -1 && $4 < 1) one_ok = 1 }
	set == 2 && /^[0-9]/ { n2++; if ($4 < 50) bad = 1 }
	END { exit !(one_ok && n2 >= 3 && !bad) }' "$tmp/teach-two-vs-one.dva.out"
ok $? "two vs one: one absorber leaves mode 2, two bring every peak down by half or more"

# in the workbench the pause waits for a key
if command -v tmux > /dev/null 2>&1; then
	TM="tmux -u -L dvateach-$$ -f /dev/null"
	$TM new-session -d -s p -x 120 -y 40 \
		"env XDG_STATE_HOME='$XDG_STATE_HOME' HOME='$tmp' TERM=screen-256color LC_ALL=C.UTF-8 '$DVA'; sleep 30"
	wait_for() {
		end=$(($(date +%s) + $2))
		while [ "$(date +%s)" -le "$end" ]; do $TM capture-pane -p -t p | grep -qF -- "$1" && return 0; sleep 0.05; done
		return 1
	}
	wait_for "dva>" 10
	$TM send-keys -t p -l "source $ex/teach-fixed-points.dva"
	$TM send-keys -t p Enter
	wait_for "paused: light damping" 20
	ok $? "the workbench stops at the first pause"
	$TM capture-pane -p -t p | grep -qF "zeta 0.02"
	ok $? "with the panes drawn up to that point"
	$TM send-keys -t p Space
	wait_for "paused: move the cursor" 20
	ok $? "a key goes on to the next pause"
	$TM send-keys -t p Space
	wait_for "paused: Den Hartog" 20
	$TM send-keys -t p Space
	wait_for "0.1336" 20
	ok $? "the script ends with the tuned absorber"
	$TM kill-server > /dev/null 2>&1
else
	for i in 1 2 3 4; do n=$((n + 1)); echo "ok $n # SKIP tmux not installed"; done
fi
echo "1..$n"
[ "$fails" -eq 0 ]
