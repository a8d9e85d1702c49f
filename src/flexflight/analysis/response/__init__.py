"""Responses of linear models: frequency responses and factors, residualization and
truncation, modal alignment across mass cases (MAC)."""
