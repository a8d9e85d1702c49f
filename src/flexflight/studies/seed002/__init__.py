"""Seed 002: the wide-body lateral-directional flight-test campaign and its identification."""
