# Gibson dropback and pitch-rate overshoot guidance (no level boundaries).
criterion: Gibson dropback
kind: plane
# Gibson's frequency-domain PIO guidance [L]: phase rate above about 100 deg/Hz
# together with f_180 below about 1 Hz is PIO-prone (note section 2.4).
phase_rate_guidance: {phase_rate: 100.0, f_180: 1.0}
axes: {x: "dropback / q_ss [s]", y: "q_max / q_ss [-]"}
tables:
  - name: Gibson dropback guidance
    classes: [I, II-C, II-L, III, IV]
    categories: [A]
    citation: "Gibson, AGARD-CP-333 (1982); Gibson (1995, 1999)"
    source: "tertiary summary quoted in the note section 2.4: precise tracking wants small positive dropback (0..0.25 s) and overshoot q_max/q_ss between 1 and about 3 [L]"
    confirmed: false
    notes: "A guidance region, not a level boundary: the result is not rated. Digitise the regions of Gibson or MIL-HDBK-1797 before rating."
    levels:
      - level: null
        label: "tracking guidance"
        drawn: [[0.0, 1.0], [0.25, 1.0], [0.25, 3.0], [0.0, 3.0], [0.0, 1.0]]
        closure: []
