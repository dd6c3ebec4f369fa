# Helpers for the workbench tests: a private tmux server at a fixed size,
# typing, and polling the screen with a timeout (no fixed sleeps).
# Sourced by tests/tui/t-*.sh; prints TAP.
n=0
fails=0
ok() { # status description
	n=$((n + 1))
	if [ "$1" -eq 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fails=$((fails + 1)); fi
}
done_testing() {
	echo "1..$n"
	[ "$fails" -eq 0 ]
	exit $?
}
skip_all() { echo "1..0 # SKIP $1"; exit 0; }

command -v tmux >/dev/null 2>&1 || skip_all "tmux not installed"
[ -x "$DVA" ] || { echo "1..0 # SKIP DVA is not set to the built binary"; exit 0; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/dva-tui.XXXXXX")
sock="dvatest-$$"
TM="tmux -u -L $sock -f /dev/null"
cleanup() {
	$TM kill-server >/dev/null 2>&1
	rm -rf "$tmp"
}
trap cleanup EXIT INT TERM
export XDG_STATE_HOME="$tmp/state"
mkdir -p "$XDG_STATE_HOME"

# start W H [ENV=VALUE ...] -- ARGS...: dva in a new session; its exit status
# lands in $tmp/exit.
start() {
	w=$1 h=$2
	shift 2
	envs=""
	while [ $# -gt 0 ] && [ "$1" != "--" ]; do envs="$envs $1"; shift; done
	[ "$1" = "--" ] && shift
	rm -f "$tmp/exit"
	# a new session per start; the old one goes after the new one exists, so
	# the server never ends in between
	sess=$((${sess:-0} + 1))
	$TM new-session -d -s "t$sess" -x "$w" -y "$h" \
		"env XDG_STATE_HOME='$XDG_STATE_HOME' HOME='$tmp' TERM=screen-256color LC_ALL=C.UTF-8 DISPLAY= $envs '$DVA' $*; echo \$? > '$tmp/exit'; sleep 60"
	$TM set-option -t "t$sess" status off >/dev/null 2>&1
	[ "$sess" -gt 1 ] && $TM kill-session -t "t$((sess - 1))" >/dev/null 2>&1
	return 0
}
screen() { $TM capture-pane -p -t "t$sess" 2>/dev/null; }
# wait_for TEXT [SECONDS]: polls until TEXT is on the screen
wait_for() {
	deadline=$(($(date +%s) + ${2:-10}))
	while [ "$(date +%s)" -le "$deadline" ]; do
		screen | grep -qF -- "$1" && return 0
		sleep 0.05
	done
	return 1
}
# wait_gone TEXT [SECONDS]
wait_gone() {
	deadline=$(($(date +%s) + ${2:-10}))
	while [ "$(date +%s)" -le "$deadline" ]; do
		screen | grep -qF -- "$1" || return 0
		sleep 0.05
	done
	return 1
}
# wait_change FILE [SECONDS]: until the screen differs from FILE
wait_change() {
	deadline=$(($(date +%s) + ${2:-10}))
	while [ "$(date +%s)" -le "$deadline" ]; do
		screen > "$tmp/now"
		cmp -s "$1" "$tmp/now" || return 0
		sleep 0.05
	done
	return 1
}
# wait_idle [SECONDS]: until two captures 0.2 s apart agree
wait_idle() {
	deadline=$(($(date +%s) + ${1:-10}))
	screen > "$tmp/idle.a"
	while [ "$(date +%s)" -le "$deadline" ]; do
		sleep 0.2
		screen > "$tmp/idle.b"
		cmp -s "$tmp/idle.a" "$tmp/idle.b" && return 0
		mv "$tmp/idle.b" "$tmp/idle.a"
	done
	return 1
}
wait_exit() {
	deadline=$(($(date +%s) + ${1:-10}))
	while [ "$(date +%s)" -le "$deadline" ]; do
		[ -s "$tmp/exit" ] && return 0
		sleep 0.05
	done
	return 1
}
type_line() { $TM send-keys -t "t$sess" -l -- "$1"; $TM send-keys -t "t$sess" Enter; }
keys() { $TM send-keys -t "t$sess" "$@"; }
resize() { $TM resize-window -t "t$sess" -x "$1" -y "$2"; }
# the columns of the absorber row NAME after the marker: node f zeta m mu
abs_row() { sed -n "s/.*[> ] $1  *\([0-9]\)/\1/p" | head -1; }
# display width of the widest line
widest() { LC_ALL=C.UTF-8 wc -L; }
