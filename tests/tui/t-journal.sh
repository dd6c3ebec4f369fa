#!/bin/sh
# Sessions that survive: commands typed into the workbench (in tmux, as over
# ssh) are journaled as they succeed; dva is killed with SIGKILL in the middle
# of a long command, and `dva --resume` then restores the same absorbers and
# settings: its `save session` matches that of a clean run of the commands
# that had finished.
. "$DVA_SRCDIR/tests/tui/lib.sh"
journal="$XDG_STATE_HOME/dva/session.dva"
cat > "$tmp/done.dva" <<'EOS'
model plate lx 1.2 ly 0.8 thickness 8mm nx 13 ny 9 modes 30
freq 5 300 points 1500
band 20 120
response accelerance
input node 40
output node 59
dva add front node 59 mu 0.02 tune denhartog mode 1
dva add rear node 46 mass 0.5kg freq 61Hz zeta 0.08
dva set rear zeta 0.12
dva off rear
EOS

# dva as the pane's process itself, so its pid is known
sess=1
$TM new-session -d -s t1 -x 120 -y 40 \
	"echo \$\$ > '$tmp/pid'; exec env XDG_STATE_HOME='$XDG_STATE_HOME' HOME='$tmp' TERM=screen-256color LC_ALL=C.UTF-8 DISPLAY= '$DVA'"
wait_for "dva>" 10
ok $? "the workbench starts"
while read -r line; do type_line "$line"; done < "$tmp/done.dva"
want=$(grep -c . "$tmp/done.dva")
count() { grep -vc '^#' "$journal" 2>/dev/null || true; }
i=0
while [ "$(count)" != "$want" ] && [ $i -lt 200 ]; do sleep 0.05; i=$((i + 1)); done
[ "$(count)" = "$want" ]
ok $? "the journal holds the $want finished commands"
# a script that runs long: killed in its middle, it has not finished, so
# none of it is journaled and the resumed state is the one before it
printf 'dva add extra node 20 mu 0.01 tune denhartog mode 2\nfreq 1 2000 points 400000\nsolve\nsolve\nsolve\n' > "$tmp/long.dva"
type_line "source $tmp/long.dva"
sleep 1
pid=$(cat "$tmp/pid")
kill -0 "$pid" 2>/dev/null
ok $? "dva is alive, running the sourced script"
kill -9 "$pid"
i=0
while kill -0 "$pid" 2>/dev/null && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
! kill -0 "$pid" 2>/dev/null
ok $? "dva killed with SIGKILL"
! grep -q "source\|extra\|400000" "$journal"
ok $? "nothing of the unfinished script is journaled"
"$DVA" --resume -c "save session $tmp/resumed.dva" > "$tmp/resume.out" 2>&1
ok $? "dva --resume runs"
grep -q "resumed" "$tmp/resume.out"
ok $? "it says it resumed"
"$DVA" "$tmp/done.dva" -c "save session $tmp/clean.dva" > /dev/null 2>&1
ok $? "a clean run of the finished commands"
diff "$tmp/clean.dva" "$tmp/resumed.dva" > "$tmp/diff"
ok $? "the resumed session saves the same script as the clean run"
sed 's/^/# /' "$tmp/diff" | head -20
grep -q "dva add front" "$tmp/resumed.dva" && grep -q "rear" "$tmp/resumed.dva" && ! grep -q extra "$tmp/resumed.dva"
ok $? "both absorbers are back"
done_testing
