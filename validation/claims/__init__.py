"""The paper's claims measured on shear runs, one metric per claim (reference_data/paper_claims.csv).

    claim_table.py      the claims, their bands and the source of each band; Metric (one value)
    curves.py           what the metrics read from a run: B(W), break events against W, twins
    usability.py        which damage runs test a damage claim: thresholds derived from twin noise
    cv_cs_ratio.py      peak shear force, constant volume over constant stress (with, without damage)
    breakage_rate.py    breakage never decreases (an invariant); breakage grows at a decreasing rate
    angularity.py       the angular C5A breaks more than C3 and C4 at equal work
    unique_relation.py  one B(W) relation for loose and dense, CS and CV: B - 1 ratios at equal work
    shear_zone.py       the shear-zone thickness, continuous: the width of the layer velocity profile
    damage_effects.py   damage against its no-damage twin: steady shear, shear zone, loose CV unloading
    evaluate.py         every claim's metric on one group of runs (a campaign, or a configuration and seed)

A group of runs maps role names `<grain>_<state>_<bc>_<damage>` (C3_dense_cs_damage, ...) to runs with
the methods of validation.shear.shear_metrics.Run. One group is one realisation: a verdict rests on
the seed ensemble of a configuration (validation/study/verdicts.py). Standard library only.
"""
