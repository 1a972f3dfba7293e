"""Helpers for the FMU test suite in python/tests (fmpy + pytest)."""
