"""The interface shear test: its scenes, metrics, checks, paper comparisons and report section."""
