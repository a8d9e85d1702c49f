"""Seed 000: mode cases (Table 2), the identification build-up and the piloted tracking task."""
