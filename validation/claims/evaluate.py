"""Every claim's metric on one group of runs ({role: run}: a campaign, or a configuration and seed)."""

from validation.claims.angularity import angular_breaks_more
from validation.claims.breakage_rate import breakage_concave, breakage_monotone
from validation.claims.claim_table import Metric, load_claims
from validation.claims.cv_cs_ratio import cv_cs_ratios
from validation.claims.damage_effects import damage_localises, damage_shear_drop, loose_cv_damage_unloads
from validation.claims.unique_relation import unique_relation
from validation.claims.usability import derive


def evaluate(runs, thresholds=None, claims=None):
    """The Metrics of every claim of paper_claims.csv (and their sub-rows) on `runs`. `thresholds`
    (usability.Thresholds) default to those derived from these runs alone."""
    claims = claims or load_claims()
    thresholds = thresholds if thresholds is not None else derive([runs])
    damage = cv_cs_ratios(runs, True, thresholds)
    lab = Metric("lab_cv_cs_ratio", "lab_cv_cs_ratio", damage[0].value, damage[0].runs,
                 "the DEM ratio with damage (cv_cs_peak_ratio_damage) against the laboratory range: " + damage[0].notes,
                 damage[0].untested, damage[0].sources)
    metrics = (cv_cs_ratios(runs, False, thresholds) + damage + [lab, breakage_monotone(runs)] + breakage_concave(runs)
               + angular_breaks_more(runs) + unique_relation(runs) + damage_shear_drop(runs, thresholds)
               + damage_localises(runs, thresholds) + loose_cv_damage_unloads(runs, thresholds, claims["loose_cv_damage_unloads"])
               + [Metric("W0_match", "W0_match", None, 0, "", "the laboratory breakage data (Zeghal, Hoteit) are not in the paper's text")])
    missing = set(claims) - {m.claim for m in metrics}
    if missing:
        raise KeyError(f"reference_data/paper_claims.csv: claims without a metric in validation/claims/: {sorted(missing)}")
    return metrics
