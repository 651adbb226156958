"""The report generator: results.json (its schema), rendered as index.html and report.md."""
