#!/usr/bin/env bash
# Builds the libFuzzer targets for the scene reader (fuzz_scene), the disc-state CSV reader
# (fuzz_state) and the clusters-file reader (fuzz_clusters) with clang++ and ASan/UBSan into build-fuzz/, then runs each for SECONDS seconds
# (default 120) and prints how many inputs each tried.
#   tests/fuzz/run_fuzz.sh [SECONDS]
# Findings (crashes, sanitizer reports, exceptions other than dem2d::InputError) are written to
# build-fuzz/artifacts/<target>-crash-*; the grown corpora stay in build-fuzz/corpus_<target>/.
# Fork mode with -ignore_crashes keeps fuzzing after a finding (known ones are in the seed corpus:
# tests/bad_input/*), so the whole time budget is used; each finding is listed at the end.
set -euo pipefail
SECS="${1:-120}"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
OUT="$ROOT/build-fuzz"
CXX="${CXX_FUZZ:-clang++}"
JOBS="${JOBS:-2}"
mkdir -p "$OUT/obj" "$OUT/artifacts"
export DEM2D_DATA="$ROOT/reference_data"  # the fuzz binaries live in build-fuzz/, not beside share/dem2d (solver/io/reference_data.hpp)

CXXFLAGS=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
          -I"$ROOT/solver" -I/usr/include/eigen3 -I/usr/include -DDEM2D_SOURCE_DIR="\"$ROOT\"")
# What load_scene and read_disc_state reach: the scene loader, I/O, discs, contact, walls, clusters;
# the CSV writer in io/ refers to the simulation, which reaches most of the engine, so every solver
# source except the command line (solver/app/) is compiled (unused code costs only build time).
mapfile -t SOURCES < <(cd "$ROOT" && find solver -name '*.cpp' -not -path 'solver/app/*' | sort)

echo "building ${#SOURCES[@]} solver sources with $CXX into $OUT ..."
OBJS=()
pids=()
for src in "${SOURCES[@]}"; do
  obj="$OUT/obj/$(echo "$src" | tr '/' '_' | sed 's/\.cpp$/.o/')"
  OBJS+=("$obj")
  # rebuilt when its source or any solver header is newer (headers change struct layouts)
  if [[ ! -f "$obj" || "$ROOT/$src" -nt "$obj" || -n "$(find "$ROOT/solver" -name '*.hpp' -newer "$obj" -print -quit)" ]]; then
    "$CXX" "${CXXFLAGS[@]}" -fsanitize=fuzzer-no-link -c "$ROOT/$src" -o "$obj" &
    pids+=($!)
    if (( ${#pids[@]} >= JOBS )); then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
  fi
done
for p in "${pids[@]}"; do wait "$p"; done

for t in scene state clusters; do
  "$CXX" "${CXXFLAGS[@]}" -fsanitize=fuzzer "$ROOT/tests/fuzz/fuzz_$t.cpp" "${OBJS[@]}" -lgsl -lgslcblas -o "$OUT/fuzz_$t"
done

# Dictionaries: the keys and tokens the readers know, so mutations reach the checks quickly.
cat > "$OUT/scene.dict" <<'DICT'
"[stop]"
"at_rest"
"max_unbalanced_force_ratio"
"min_time_s"
"clusters_path"
"layers"
"point_from_discs_file"
"\"servo\""
"servo_gain"
"servo_max_speed_m_s"
"load_N"
"mass_kg"
"glue"
"[time]"
"[domain]"
"[material]"
"[[disc]]"
"[[wall]]"
"[discs_file]"
"[output]"
"[checks]"
"[neighbours]"
"[scene]"
"[bond_material]"
"[[bond]]"
"dt_fraction"
"dt_s"
"allow_unstable_dt"
"duration_s"
"periodic_width_m"
"gravity_m_s2"
"density_kg_m3"
"thickness_m"
"kn_N_m"
"kt_N_m"
"friction"
"damping_ratio"
"tangential_damping_ratio"
"x_m"
"y_m"
"radius_m"
"vx_m_s"
"vy_m_s"
"omega_rad_s"
"theta_rad"
"name"
"shape"
"\"flat\""
"\"sawtooth\""
"point_m"
"normal"
"base_y_m"
"valley_x_m"
"facing"
"tooth_period_m"
"face_angle_deg"
"motion"
"\"load\""
"velocity_m_s"
"load_N"
"mass_kg"
"glue"
"discs"
"interval_steps"
"state_times_s"
"vtk_interval_steps"
"max_overlap_fraction"
"max_energy_growth"
"[clusters]"
"[[cluster]]"
"[damage]"
"type"
"\"C3\""
"\"C7A\""
"angle_deg"
"size_scale"
"W0_J_m3"
"max_bond_tension_N"
"max_bond_shear_N"
"declustering"
"\"rigidity\""
"energy_check_interval_steps"
"skin_m"
"sort_discs"
"nan"
"inf"
"-inf"
"1e300"
"1e-300"
"true"
"= "
"[0.0, 0.0]"
DICT
cat > "$OUT/clusters.dict" <<'DICT'
"[[cluster]]"
"[[bond]]"
"index"
"type"
"alive"
"members"
"reference_x_m"
"reference_y_m"
"radius_m"
"shape_bonds"
"discs"
"rest_length_m"
"tangential_m"
DICT
cat > "$OUT/state.dict" <<'DICT'
"id,x,y,theta,vx,vy,omega,radius,cluster,sliding_work,x_image"
"# time_s = "
","
"nan"
"inf"
"1e300"
"-1"
"0.001"
"\x0d\x0a"
DICT

for t in scene state clusters; do
  corpus="$OUT/corpus_$t"
  mkdir -p "$corpus"
  cp "$ROOT"/tests/fuzz/seeds/"$t"_* "$corpus"/
  if [[ $t == scene ]]; then cp "$ROOT"/tests/bad_input/*.toml "$corpus"/ 2>/dev/null || true; fi
  if [[ $t == state ]]; then cp "$ROOT"/tests/bad_input/*.csv "$corpus"/ 2>/dev/null || true; fi
  if [[ $t == clusters ]]; then cp "$ROOT"/tests/bad_input/*.clusters.toml "$corpus"/ 2>/dev/null || true; fi
  log="$OUT/fuzz_$t.log"
  echo "fuzzing $t for $SECS s (log $log) ..."
  set +e
  ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    "$OUT/fuzz_$t" "$corpus" -dict="$OUT/$t.dict" -max_total_time="$SECS" -max_len=8192 -timeout=10 \
    -rss_limit_mb=2048 -fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 \
    -artifact_prefix="$OUT/artifacts/$t-" >"$log" 2>&1
  rc=$?
  set -e
  # fork mode: the parent's status lines read "#<inputs>: cov: ... crash: <n> ..."
  runs=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#')
  crashes=$(grep -oE 'oom/timeout/crash: [0-9]+/[0-9]+/[0-9]+' "$log" | tail -1 | sed 's/.* //')
  echo "fuzz_$t: $SECS s, ${runs:-?} inputs tried, oom/timeout/crash: ${crashes:-0/0/0} (exit code $rc)"
  ncrash=${crashes##*/}
  if [[ ${ncrash:-0} -gt 0 ]]; then found=1; fi
  # distinct findings: sanitizer summaries and uncaught exceptions, with where they happened
  grep -hE 'SUMMARY: |uncaught exception|deadly signal|out-of-memory|timeout after' "$log" | sort | uniq -c | sort -rn | head -10 || true
done
if [[ ${found:-0} -ne 0 ]]; then
  echo "run_fuzz.sh: crashes found (artifacts in $OUT/artifacts/): minimise them and add them to tests/bad_input" >&2
  exit 1
fi
