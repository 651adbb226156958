"""A shear-campaign case's factors, read from its own scene: the line make_scenes.py writes under the
first (FACTORS_TAG + JSON), e.g.

    # shear case factors: {"bc": "cs", "damage": true, "grain": "C5A", "preparation": "C5A_dense", ...}

role "preparation" (grain, state) or "shear" (grain, state, bc, damage, variant, W0_J_m3, preparation).
The reports read a case's factors here, never out of its name. Standard library only.
"""

import json
from pathlib import Path

TAG = "# shear case factors: "  # = make_scenes.FACTORS_TAG (tests/shear keeps the two equal)
REPO = Path(__file__).resolve().parents[2]


def parse(text):
    """The factors of a scene text, or None when it has no factors line."""
    for line in text.splitlines():
        if line.startswith(TAG):
            return json.loads(line[len(TAG):])
        if line and not line.startswith("#"):
            return None  # the factors are in the header comment
    return None


def of_run(folder, summary):
    """The factors of a run folder's scene: summary.json names the scene relative to the root the
    campaign ran from (ROOT/runs/<campaign>/<case>: the folder's third ancestor; the nearest ancestor
    that holds the scene), else relative to this repository."""
    scene = Path(summary.get("scene", ""))
    for root in list(Path(folder).resolve().parents)[:3] + [REPO]:
        path = scene if scene.is_absolute() else root / scene
        if path.is_file():
            return parse(path.read_text())
    return None
