"""The campaign workflow's Python steps (workflow/Snakefile runs them): cases, costs, provenance, summaries."""
