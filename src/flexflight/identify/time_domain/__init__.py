"""Time-domain estimators: output error and filter error with Cramér–Rao bounds, equation
error and stepwise regression, time-domain verification."""
