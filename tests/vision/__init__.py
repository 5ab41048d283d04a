"""Tests of cbl."""
