"""Runnable speed benchmarks of powergraph (not tests): see README.md."""
