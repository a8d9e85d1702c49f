"""L5: system identification from flight data, as generic estimators.

- :mod:`~flexflight.identify.data`: preprocessing, compatibility check, input design;
- :mod:`~flexflight.identify.frequency_domain`: frequency responses, transfer-function and
  state-space fits;
- :mod:`~flexflight.identify.time_domain`: output error, filter error, regression,
  verification;
- :mod:`~flexflight.identify.structures`: model structures the estimators fit.
"""
