#!/usr/bin/env bash
# A shear run of the paper's kind (a prepared sample continued from its contacts file, discs glued to
# a load platen, a moving sawtooth floor, damage with clusters breaking) stopped by SIGTERM after a
# checkpoint mid-shear and continued with --resume ends bit-identical to the uninterrupted run: final
# state, time series, clusters, contacts, layers and breakage events (the shear report's former
# resume check, moved here: the report step runs no solver).
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$tmp/scenes" && cp "$src"/reference_data/golden/scenes/grains_C3_*.toml "$tmp/scenes/"
cd "$tmp/scenes" || exit 1
"$dem2d" run grains_C3_prepare.toml --out ../out/grains_C3_prepare --quiet || fail "preparation"
set_args=(--set output.checkpoint_interval_steps=2000 --set output.interval_steps=200)
"$dem2d" run grains_C3_shear.toml --out ../whole "${set_args[@]}" --quiet || fail "uninterrupted shear run"
"$dem2d" run grains_C3_shear.toml --out ../stopped "${set_args[@]}" --quiet & pid=$!
for _ in $(seq 600); do [ -f ../stopped/checkpoint.bin ] && break; sleep 0.05; done
kill -TERM "$pid" 2> /dev/null; wait "$pid"; first=$?
[ "$first" -eq 143 ] || [ "$first" -eq 0 ] || fail "the stopped run exited $first"
[ "$first" -eq 143 ] || echo "note: the run ended before SIGTERM reached it (the resume below starts from its end)"
"$dem2d" run grains_C3_shear.toml --out ../stopped --resume "${set_args[@]}" --quiet; second=$?
[ "$second" -eq 0 ] || fail "resume exited $second"
n=0
for f in state_final.csv timeseries.csv clusters_final.toml contacts_final.csv layers_final.csv breakage_events.csv; do
  [ -f "../whole/$f" ] || continue
  cmp -s "../whole/$f" "../stopped/$f" || fail "$f differs after SIGTERM + --resume"
  n=$((n + 1))
done
[ "$n" -ge 4 ] || fail "only $n outputs compared"
grep -q '"sliding_work"' ../whole/summary.json && echo "PASS: $n files bit-identical after SIGTERM (exit $first) and --resume mid-shear"
