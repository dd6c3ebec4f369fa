#!/bin/sh
# Two workbench sessions of one user at once (two ssh logins: two tmux
# sessions, one HOME and one XDG_STATE_HOME): the second is told the first's
# journal is in use and journals to session-2.dva; commands typed into each
# are journaled in its own file only, without NUL bytes; after both quit,
# --resume takes the newest free journal and --resume=NAME the named one,
# and while one still runs --resume takes the other's. TAP.
. "${DVA_SRCDIR:-.}/tests/tui/lib.sh"
cd "$tmp" || exit 1
st="$XDG_STATE_HOME/dva"
# open NAME: the workbench in tmux session tNAME; its status lands in exit.NAME
open() {
	$TM new-session -d -s "t$1" -x 100 -y 30 \
		"env XDG_STATE_HOME='$XDG_STATE_HOME' HOME='$tmp' TERM=screen-256color LC_ALL=C.UTF-8 DISPLAY= '$DVA'; echo \$? > '$tmp/exit.$1'; sleep 60"
	$TM set-option -t "t$1" status off >/dev/null 2>&1
}
# in_journal FILE TEXT: polls until FILE holds the line TEXT (bounded)
in_journal() {
	deadline=$(($(date +%s) + 10))
	while [ "$(date +%s)" -le "$deadline" ]; do
		grep -qxF -- "$2" "$1" 2>/dev/null && return 0
		sleep 0.05
	done
	return 1
}
exited() {
	deadline=$(($(date +%s) + 15))
	while [ "$(date +%s)" -le "$deadline" ]; do
		[ -s "$tmp/exit.$1" ] && return 0
		sleep 0.05
	done
	return 1
}
open A
sess=A
wait_for "dva>" 15
ok $? "the first workbench starts"
type_line "model sdof freq 10 mass 100 zeta 0.02"
in_journal "$st/session.dva" "model sdof freq 10 mass 100 zeta 0.02"
ok $? "its command reaches session.dva"
open B
sess=B
wait_for "dva>" 15
ok $? "the second workbench starts beside it"
wait_for "session-2.dva" 10
ok $? "... and says it journals to session-2.dva, the first's being in use"
type_line "model sdof freq 20 mass 50 zeta 0.01"
in_journal "$st/session-2.dva" "model sdof freq 20 mass 50 zeta 0.01"
ok $? "the second's command reaches session-2.dva"
# commands typed in turn into each
for k in 1 2 3; do
	sess=A; type_line "band $k 15"
	sess=B; type_line "band $k 30"
done
in_journal "$st/session.dva" "band 3 15" && in_journal "$st/session-2.dva" "band 3 30"
ok $? "both journals reach their last band"
# the first quits; the second runs on: --resume takes the first's journal
sess=A; type_line "quit"
exited A
ok $? "the first workbench quits"
out=$("$DVA" --resume -c "set format csv; modes" 2>&1)
echo "$out" | grep -q "^1,10," && echo "$out" | grep -q "resumed .*session.dva (4 commands)"
ok $? "with the second still running, --resume takes the first's journal (10 Hz, 4 commands)"
sess=B; type_line "quit"
exited B
ok $? "the second workbench quits"
[ "$(grep -c '^band [123] 15$' "$st/session.dva")" = 3 ] && ! grep -q ' 30$\|freq 20' "$st/session.dva"
ok $? "session.dva holds the first session's commands only"
[ "$(grep -c '^band [123] 30$' "$st/session-2.dva")" = 3 ] && ! grep -q ' 15$\|freq 10' "$st/session-2.dva"
ok $? "session-2.dva holds the second session's commands only"
! tr -d '[:print:]\n\t' <"$st/session.dva" | grep -q . && ! tr -d '[:print:]\n\t' <"$st/session-2.dva" | grep -q .
ok $? "neither journal holds a NUL or another control byte"
touch -d '1 minute ago' "$st/session.dva"
out=$("$DVA" --resume -c "set format csv; modes" 2>&1)
echo "$out" | grep -q "^1,20," && echo "$out" | grep -q "resumed .*session-2.dva (4 commands)"
ok $? "both ended: --resume takes the newest journal, the second's (20 Hz)"
out=$("$DVA" --resume=session.dva -c "set format csv; modes" 2>&1)
echo "$out" | grep -q "^1,10,"
ok $? "--resume=session.dva takes the first's by name"
done_testing
