#!/bin/sh
# Universal-file reader and .dvam benchmark: a medium model for the MB/s of
# the 55 reader, then the 100,000-node, 200-mode model (about 1.8 GB of text
# with 6 values per node) and its .dvam reload. Files go to $DVA_BENCH_DIR
# (default /tmp) and are removed afterwards unless DVA_BENCH_KEEP is set.
set -e
B=${DVA_BUILDDIR:-.}
dir=${DVA_BENCH_DIR:-/tmp}/dva-bench-uff.$$
mkdir -p "$dir"
trap 'test -n "$DVA_BENCH_KEEP" || rm -rf "$dir"' EXIT
nodes=${DVA_BENCH_NODES:-100000}
modes=${DVA_BENCH_MODES:-200}
echo "-- medium: 20000 nodes x 50 modes, 3 values per node"
"$B/scripts/uffgen" -d 3 -o "$dir/medium.unv" 20000 50
"$B/scripts/uff-bench" -r 3 "$dir/medium.unv" "$dir/medium.dvam"
echo "-- big: $nodes nodes x $modes modes, 6 values per node"
t0=$(date +%s.%N)
"$B/scripts/uffgen" -d 6 -o "$dir/big.unv" "$nodes" "$modes"
t1=$(date +%s.%N)
echo "generated $(du -m "$dir/big.unv" | cut -f1) MB in $(echo "$t1 - $t0" | bc) s"
"$B/scripts/uff-bench" -r 1 "$dir/big.unv" "$dir/big.dvam"
