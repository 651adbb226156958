"""The V&V side's Python steps, one package tree rooted at the repository (docs/architecture.md,
"Outside the solver"). The C++ validation cases beside it (analytic/, clusters/, harness/, stability/)
are not Python."""
