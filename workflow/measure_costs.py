#!/usr/bin/env python3
"""Writes the measured cost of each completed case into workflow/costs.json (the SLURM time and
memory of a case come from there, see workflow/costs.py).

  python3 -m workflow.measure_costs RUNS/CAMPAIGN [RUNS/CAMPAIGN ...]

  (from the repository root, or with it on PYTHONPATH: docs/architecture.md "Outside the solver")

Per case: cpu_s, the CPU time of all its dem2d segments (a resumed run counts every part the
workflow saw), and max_rss_mb, dem2d's peak resident memory, both from provenance.json. Run it after
a local campaign (make campaign CAMPAIGN=quick) to size the cluster jobs of the same case types;
entries are keyed "<campaign>/<case>" and replace earlier measurements of the same key. Patterns
("paper/*_prepare") can be added by hand to cover a whole case type.
"""
import json
import os
import sys
from pathlib import Path

from workflow import costs


def main(folders):
    table = costs.load()
    n = 0
    for folder in map(Path, folders):
        for marker in sorted(folder.glob("*/provenance.json")):
            prov = json.loads(marker.read_text(encoding="utf-8"))
            if prov.get("status") != "completed":
                continue
            cpu = max(prov.get("cpu_s_all_segments") or 0, prov.get("cpu_s") or 0)
            table["cases"][f"{prov['campaign']}/{prov['case']}"] = {
                "cpu_s": round(cpu, 3), "max_rss_mb": prov["max_rss_mb"],
                "source": f"measured {prov.get('finished', '')} on {prov.get('host', '')}"}
            n += 1
    tmp = costs.COSTS.with_name(costs.COSTS.name + ".tmp")
    tmp.write_text(json.dumps(table, indent=2) + "\n", encoding="utf-8")
    os.replace(tmp, costs.COSTS)
    print(f"measure_costs: {n} cases written to {costs.COSTS}")
    return 0 if n else 1


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1:]))
