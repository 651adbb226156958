#!/usr/bin/env python3
"""The verdict of a report: exit 1 when any check of REPORT_DIR/results.json has the verdict "fail".

    python3 scripts/report_verdict.py reports/latest

Prints the counts per verdict and every failing check (id, measured, reference, tolerance). `make report`
ends with it, so the README's main command fails whenever one check fails, whichever step wrote it.
Standard library only.
"""

import json
import sys
from collections import Counter
from pathlib import Path


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    path = Path(argv[1]) / "results.json"
    try:
        checks = json.loads(path.read_text(encoding="utf-8"))["checks"]
    except (OSError, ValueError, KeyError) as e:
        print(f"report_verdict: cannot read the checks of {path}: {e}", file=sys.stderr)
        return 1
    counts = Counter(str(c.get("verdict")) for c in checks)
    failing = [c for c in checks if c.get("verdict") == "fail"]
    print(f"report_verdict: {len(checks)} checks: " + ", ".join(f"{n} {v}" for v, n in sorted(counts.items())))
    for c in failing:
        print(f"  FAIL {c.get('id')}: measured {c.get('measured')}, reference {c.get('reference')}, "
              f"tolerance {c.get('tolerance')} ({c.get('tolerance_mode')})")
    return 1 if failing or not checks else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
