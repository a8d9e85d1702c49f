# Pitch-attitude bandwidth and phase delay (omega_BW [rad/s], tau_p [s]).
# Regions are closed polygons; "drawn" is the source's polyline, "closure" the
# vertices added here to close it (not from the source; stated in notes).
criterion: bandwidth
kind: plane
axes: {x: "omega_BW [rad/s]", y: "tau_p [s]"}
tables:
  - name: pitch bandwidth, category A
    axis: pitch
    classes: [I, II-C, II-L, III, IV]
    categories: [A]
    citation: "MIL-STD-1797A (1990), Appendix A, 4.2.1.2; Hoh & Hodgkinson, 'Bandwidth - a criterion for highly augmented aircraft', AGARD-CP-333 (1982)"
    source: "UASLab/OpenFlightAnalysis BandwidthCrit.m ('based on Pat Stoliker's routines', 'TODO: Check these values'), commit 78f21d90084d4038a0ab809c3a24d46332c5bad1 [V-code]; note section 2.3"
    confirmed: false
    notes: "The source's Level 1 loop starts at (11.2, 0.0) and closes back to it, which would make ratings worse at higher bandwidth ((12, 0.01) outside Level 1); the region is open towards high bandwidth, as Level 2 is, so that vertex is left out of 'drawn' and the polyline from (8.8, 0.06) down to (6.5, 0) is closed along tau_p = 0 and tau_p = 0.06 s out to omega_BW = 100 rad/s (closure vertices, not from the source; the Level 1 tau_p ceiling above 8.8 rad/s is an assumption). The source's Level 2 polyline is open; it is closed here along tau_p = 0.15 s and tau_p = 0 out to omega_BW = 100 rad/s (closure vertices, not from the source). Level 3 is not given by the source: outside Level 2 counts as Level 3. Category B/C and roll boundaries are not coded in any source read."
    levels:
      - level: 1
        drawn: [[8.8, 0.06], [8.16, 0.055], [7.6, 0.05], [7.08, 0.045], [6.8, 0.04], [6.6, 0.035], [6.54, 0.03], [6.5, 0.02], [6.5, 0.0]]
        closure: [[100.0, 0.0], [100.0, 0.06]]
      - level: 2
        drawn: [[3.4, 0.15], [2.6, 0.14], [2.08, 0.13], [1.76, 0.12], [1.40, 0.11], [1.16, 0.10], [1.0, 0.085], [1.0, 0.0]]
        closure: [[100.0, 0.0], [100.0, 0.15]]
