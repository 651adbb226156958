"""The reproduction study: its scenes, cases, scorecard, choice of a paper profile and report."""
