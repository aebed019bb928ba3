"""Demonstrations: DAPG's released files read as data, and datasets in Minari's format."""
