#!/usr/bin/env bash
# Contact history travels with a written state (docs/scene_reference.md, "The contacts file"): a run
# of 2N steps and a run of N steps continued for N steps from its state_final.csv, clusters_final.toml
# and contacts_final.csv end bit-identical (the data rows of state_final.csv; the comment header
# names the scene file). The scene has a sawtooth wall, the periodic seam, gravity, friction, bonds
# and breakage. Without contacts_path the continuation differs (its tangential springs start
# unloaded), so the comparison can fail; [output] contacts = false writes no contacts files. Also
# [discs_file] sliding_work = "keep" | "reset" (the preparation's sliding work at the start of a run).
set -u
dem2d=$1; src=$2
tmp=${KEEP_TMP:-$(mktemp -d)}; [ -n "${KEEP_TMP:-}" ] || trap 'rm -rf "$tmp"' EXIT; mkdir -p "$tmp"
fail() { echo "FAIL: $*"; exit 1; }
base=$src/tests/cli/scenes/clusters_into_sawtooth.toml
# a fixed step (dt_s) so that the runs take N and 2N steps exactly (N = 300000), and four times the
# gravity, so that the clusters land (at about 4 ms) before the N-th step; with W0 = 3e4 J/m^3 five
# of the twelve clusters break on landing and seven keep their bonds
scene() {  # $1 = duration_s
  sed -e 's/^dt_fraction = .*/dt_s = 2.0e-8/' -e "s/^duration_s = .*/duration_s = $1/" \
      -e 's/^gravity_m_s2 = .*/gravity_m_s2 = [0.0, -3.924e4]/' -e 's/^W0_J_m3 = .*/W0_J_m3 = 3.0e4/' \
      -e 's/^checkpoint_interval_steps = .*/checkpoint_interval_steps = 1000000/' "$base"
}
scene 1.2e-2 > "$tmp/full.toml"
scene 6.0e-3 > "$tmp/half.toml"
"$dem2d" run "$tmp/full.toml" --out "$tmp/full" --quiet || fail "run of 2N steps"
"$dem2d" run "$tmp/half.toml" --out "$tmp/half" --quiet || fail "run of N steps"
for f in contacts_final.csv clusters_final.toml; do [ -s "$tmp/half/$f" ] || fail "no $f beside state_final.csv"; done
grep -q '^contact,' "$tmp/half/contacts_final.csv" || fail "no disc-disc contact rows"
grep -q '^wall,' "$tmp/half/contacts_final.csv" || fail "no wall contact rows"
grep -q '^bond,' "$tmp/half/contacts_final.csv" || fail "no bond rows"
continued() {  # $1 = extra [discs_file] line
  sed '/^\[\[cluster\]\]/,$d' "$tmp/half.toml"
  printf '[discs_file]\npath = "half/state_final.csv"\nclusters_path = "half/clusters_final.toml"\n%s\n' "$1"
}
continued 'contacts_path = "half/contacts_final.csv"' > "$tmp/cont.toml"
continued '' > "$tmp/nohist.toml"
"$dem2d" run "$tmp/cont.toml" --out "$tmp/cont" --quiet || fail "continued run"
"$dem2d" run "$tmp/nohist.toml" --out "$tmp/nohist" --quiet || fail "continued run without contacts_path"
grep -v '^#' "$tmp/full/state_final.csv" > "$tmp/a.csv"
grep -v '^#' "$tmp/cont/state_final.csv" > "$tmp/b.csv"
grep -v '^#' "$tmp/nohist/state_final.csv" > "$tmp/c.csv"
cmp -s "$tmp/a.csv" "$tmp/b.csv" || fail "2N steps and N + N steps (with contacts_path) differ: $(cmp "$tmp/a.csv" "$tmp/b.csv")"
cmp -s "$tmp/full/clusters_final.toml" "$tmp/cont/clusters_final.toml" || fail "clusters_final.toml differs"
cmp -s "$tmp/a.csv" "$tmp/c.csv" && fail "the continuation without contacts_path is identical too: the test cannot tell"
# [discs_file] sliding_work: "keep" (default) continues the time series' sliding_work_J from the state's
# total beside the discs' W_i; "reset" starts both at zero
column() {  # file column-name row(first|last): the value in the first or last data row
  awk -F, -v name="$2" -v which="$3" '/^#/ {next} !h {for (i = 1; i <= NF; i++) if ($i == name) c = i; h = 1; next}
    {v = $c; if (which == "first" && !done) {print v; done = 1}} END {if (which == "last") print v}' "$1"
}
for col in sliding_work_J disc_sliding_work_sum_J; do
  before=$(column "$tmp/half/timeseries.csv" $col last); after=$(column "$tmp/cont/timeseries.csv" $col first)
  [ "$before" = "$after" ] || fail "sliding_work = keep: $col $before at the end of the first run, $after at the start of the continuation"
done
[ "$(column "$tmp/half/timeseries.csv" sliding_work_J last)" != 0 ] || fail "no sliding work in the first run: the keep/reset test cannot tell"
continued 'contacts_path = "half/contacts_final.csv"
sliding_work = "reset"' > "$tmp/reset.toml"
sed -i 's/^duration_s = .*/duration_s = 2.0e-5/' "$tmp/reset.toml"
"$dem2d" run "$tmp/reset.toml" --out "$tmp/reset" --quiet || fail "continued run with sliding_work = reset"
for col in sliding_work_J disc_sliding_work_sum_J; do
  [ "$(column "$tmp/reset/timeseries.csv" $col first)" = 0 ] || fail "sliding_work = reset: $col does not start at zero"
done
# [output] contacts = false: no contacts files
sed 's/^\[output\]/[output]\ncontacts = false/' "$tmp/half.toml" > "$tmp/off.toml"
"$dem2d" run "$tmp/off.toml" --out "$tmp/off" --quiet || fail "run with contacts = false"
ls "$tmp/off" | grep -q '^contacts_' && fail "contacts = false wrote a contacts file"
echo "PASS: 2N steps = N + N steps continued with contacts_path (cmp of state_final.csv data rows, clusters_final.toml); without it they differ; sliding_work keep/reset"
