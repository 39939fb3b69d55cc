#!/bin/sh
# A run cut by a crash: `tactus explore --realtime` (robot time paced to the wall clock, as
# a real rig runs) killed with SIGKILL after SECONDS leaves a run.mcap that Foxglove's
# stream reader recovers to within 1 s of robot time of the journal's last row (log.csv,
# flushed every 50 ms), i.e. of the kill (tests/js/read_mcap.mjs --cut).
#   check_mcap_cut.sh TACTUS OUT_DIR JS_DIR [SECONDS]
set -eu
tactus=$1 out=$2 js=$3 seconds=${4:-4}
rm -rf "$out"
"$tactus" explore --realtime --quiet --out "$out" &
pid=$!
sleep "$seconds"
kill -KILL "$pid"
wait "$pid" 2>/dev/null || true
node "$js/read_mcap.mjs" --cut "$out"
