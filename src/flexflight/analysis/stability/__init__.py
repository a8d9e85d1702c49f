"""Stability of linear models: labelled modes, eigenvalue tracking across a parameter, flutter
and divergence sweeps of aircraft and clamped wings, root loci."""
