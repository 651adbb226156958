"""What examples/cluster_hits_wall shows, read with python/dem2d: usage  look.py OUT_DIR.
Prints the breaks and what remains; exits 1 unless a disc broke off by the sliding-work criterion
and the cluster lost exactly the discs the events list."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))  # python/dem2d: a user script, run without PYTHONPATH
from dem2d import load_run  # noqa: E402

run = load_run(sys.argv[1])
ts, events = run.timeseries, run.breakage_events
for k in range(len(events)):
    row = events.rows()[k]
    print(f"t = {row['time_s']:.3e} s: disc {int(row['disc_id'])} left the {row['cluster_type']} ({row['criterion']}; "
          f"W = {row['sliding_work_J']:.3g} J >= W0 V = {row['threshold_J']:.3g} J)")
print(f"at the end: {int(ts['clusters'][-1])} cluster(s), {int(ts['free_discs'][-1])} free disc(s), "
      f"breakage factor (paper D50) {ts['breakage_factor_paper_d50'][-1]:.3f}")
ok = len(events) > 0 and "sliding_work" in events["criterion"] and int(ts["free_discs"][-1]) == len(events)
sys.exit(0 if ok else 1)
