#!/bin/sh
# Generates share/signals/airspring-350kmh.csv: 5 min at 1024 Hz of car-body
# vertical acceleration above the air springs at 350 km/h, a seeded Gaussian
# signal of dva's documented `hsr350` spectrum (see share/signals/README and
# dva(5)), rms 0.155 m/s^2, written in whole mm/s^2 to keep the file small.
# Run from the top of the source tree after building: sh scripts/gen-airspring-signal.sh
set -e
DVA=${DVA:-./src/dva}
out=${1:-share/signals/airspring-350kmh.csv}
"$DVA" --no-tui -c "signal synth shape hsr350 rms 0.155 duration 300 rate 1024 seed 350; signal save $out units mm/s^2 decimals 0"
echo "wrote $out ($(wc -c <"$out") bytes)"
