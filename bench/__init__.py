"""Benchmarks of the generated attitude code: `python -m bench [--quick]`
(see bench/README.md and bench/run.py)."""
