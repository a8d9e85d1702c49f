"""Frequency-domain estimators: frequency responses with coherence, transfer-function
and state-space fits (CIFER-type cost)."""
