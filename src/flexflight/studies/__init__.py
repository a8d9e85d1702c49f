"""L6: reproductions of published work, each built only on the public API of the layers below.

- :mod:`flexflight.studies.seed000`: the mode cases, the rigid-to-flexible identification
  build-up and the tracking task of seed 000.
- :mod:`flexflight.studies.seed002`: the wide-body lateral campaign of seed 002 (truth model,
  simulated flight tests, two-pass identification).
"""
