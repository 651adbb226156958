#!/usr/bin/env python3
"""The verdict of a report: exit 1 when any check of REPORT_DIR/results.json failed ("fail", or an
invariant "violated": reports/vocabulary.py).

    python3 -m reports.report_verdict reports/latest

Prints the counts per verdict family and every check that failed or differs from the paper, led by its
verdict (id, measured, reference, tolerance). `make report` ends with it, so the README's main command
fails whenever one check fails, whichever step wrote it; a claim of the paper that differs is a finding.
"""

import json
import sys
from pathlib import Path

from reports import vocabulary


def main(argv):
    if len(argv) != 2:
        print("usage: python3 -m reports.report_verdict REPORT_DIR", file=sys.stderr)
        return 2
    path = Path(argv[1]) / "results.json"
    try:
        checks = json.loads(path.read_text(encoding="utf-8"))["checks"]
    except (OSError, ValueError, KeyError) as e:
        print(f"report_verdict: cannot read the checks of {path}: {e}", file=sys.stderr)
        return 1
    failing = [c for c in checks if c.get("verdict") in vocabulary.FAILURES]
    print(f"report_verdict: {vocabulary.counts_text(c.get('verdict') for c in checks)}; "
          + (f"{len(failing)} failed" if failing else "none failed"))
    for c in checks:
        if c.get("verdict") in vocabulary.ATTENTION:
            print(f"  {c['verdict']} {c.get('id')}: measured {c.get('measured')}, reference {c.get('reference')}, "
                  f"tolerance {c.get('tolerance')} ({c.get('tolerance_mode')})")
    return 1 if failing or not checks else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
