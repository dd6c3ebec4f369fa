#!/bin/sh
# Reads have bounds: a device without line ends, random bytes and directories
# are refused at once with the file's name, whatever the command or format
# (dva 0.1.0 read /dev/zero into memory until it ran out); a long script is
# read a command at a time. TAP.
n=0
fail=0
t() { n=$((n + 1)); if eval "$2"; then echo "ok $n - $1"; else echo "not ok $n - $1"; fail=$((fail + 1)); fi; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
setup='model sdof freq 10 mass 100 zeta 0.02'
# each command must fail within the time limit, name the file and keep the model
try() {
	out=$(timeout 20 "$DVA" --no-tui -c "$setup; $1; modes" 2>&1)
	rc=$?
	[ $rc -ne 0 ] && [ $rc -ne 124 ] && echo "$out" | grep -q "$2" &&
		! echo "$out" | grep -q '^1 *10 '
}
t "source /dev/zero: not text" 'try "source /dev/zero" "/dev/zero:1: not text"'
t "source /dev/urandom: refused" 'try "source /dev/urandom" "/dev/urandom:[0-9]*:"'
t "source of a directory: refused" 'try "source /tmp" "/tmp: is a directory"'
mkdir sub
"$DVA" --no-tui sub >out.txt 2>&1
rc=$?
t "dva DIRECTORY: refused with non-zero status" '[ $rc -ne 0 ] && grep -q "sub: is a directory" out.txt'
t "load model /dev/zero (by content)" 'try "load model /dev/zero" "/dev/zero: unknown model format"'
for f in uff dva frd pch csv dvam op2; do
	t "load model /dev/zero format $f: refused" 'try "load model /dev/zero format $f" "/dev/zero"'
done
t "load model /dev/urandom format uff" 'try "load model /dev/urandom format uff" "not a universal file"'
t "load model /dev/zero format op2: refused at its start" 'try "load model /dev/zero format op2" "/dev/zero: not an OP2 file (no header record at its start)"'
t "load model /dev/urandom format op2" 'try "load model /dev/urandom format op2" "not an OP2 file"'
t "load model DIRECTORY" 'try "load model sub" "sub: is a directory"'
t "load signal /dev/zero" 'try "load signal /dev/zero" "/dev/zero:1:1: binary data"'
t "load signal /dev/zero format uff" 'try "load signal /dev/zero format uff" "not a universal file"'
t "load signal DIRECTORY" 'try "load signal sub" "sub: is a directory"'
t "load residual /dev/zero" 'try "load residual /dev/zero" "/dev/zero:1:1: binary data"'
t "load residual DIRECTORY" 'try "load residual sub" "sub: is a directory"'
# a stream without line ends (no NUL byte): the line bound
out=$(head -c 3000000 /dev/zero | tr '\0' 'a' | timeout 20 "$DVA" --no-tui - 2>&1)
t "a script line over 1 MiB from a pipe: refused" 'echo "$out" | grep -q "<stdin>:1: a line longer than 1 MiB"'
head -c 3000000 /dev/zero | tr '\0' 'a' >long.csv
t "a model line over 64 MiB is the bound; 3 MB of one line is read and refused as a model" \
	'try "load model long.csv format csv" "long.csv"'
# a script is read a command at a time: 200,000 lines in little memory
awk 'BEGIN { print "model sdof freq 10 mass 100"; for (i = 0; i < 200000; i++) print "band 5 15" }' >long.dva
if ldd "$DVA" 2>/dev/null | grep -q 'libasan'; then
	# AddressSanitizer's shadow memory and quarantine dwarf what is measured here
	n=$((n + 1)); echo "ok $n # SKIP memory is not measured in a sanitizer build"
elif [ -x /usr/bin/time ]; then
	kb=$(/usr/bin/time -f %M "$DVA" --no-tui long.dva 2>&1 >/dev/null | tail -1)
	t "a 200,000-line script runs in under 40 MB ($kb KB)" '[ "$kb" -lt 40000 ]'
else
	n=$((n + 1)); echo "ok $n # SKIP /usr/bin/time not installed"
fi
# a lexical error at the end still stops the file before its first command
printf 'echo first\nband 5 15\necho "open\n' >late.dva
out=$("$DVA" --no-tui late.dva 2>&1)
t "a lexical error on the last line: nothing runs" '! echo "$out" | grep -q "^first" && echo "$out" | grep -q "late.dva:3:6: unterminated string"'
# bytes that are not UTF-8 are refused with their place, never printed raw
printf 'echo ok\necho "caf\351"\n' >latin1.dva
out=$("$DVA" --no-tui latin1.dva 2>&1)
t "a Latin-1 byte in a script: FILE:LINE:COL and its value" 'echo "$out" | grep -q "latin1.dva:2:10: not UTF-8 text (byte 0xe9)"'
printf 'echo "caf\303\251"\n' >utf8.dva
t "UTF-8 text runs" '"$DVA" --no-tui utf8.dva 2>&1 | grep -q "café"'
echo "1..$n"
[ $fail -eq 0 ]
