# Neal-Smith pilot compensation [deg] and closed-loop resonant peak [dB].
criterion: Neal-Smith
kind: plane
axes: {x: "pilot compensation [deg]", y: "resonant peak [dB]"}
tables:
  - name: Neal-Smith, revised boundaries
    variant: new
    classes: [I, II-C, II-L, III, IV]
    categories: [A]
    citation: "Neal & Smith, AFFDL-TR-70-74 (1970), as revised in MIL-STD-1797A"
    source: "UASLab/OpenFlightAnalysis NealSmithCrit.m 'new' ('TODO: Check bounary values'), commit 78f21d90084d4038a0ab809c3a24d46332c5bad1 [V-code]; note section 2.6"
    confirmed: false
    notes: "The source's polylines are closed here down to -30 dB and, for Level 2, horizontally out to -70 deg compensation (closure vertices, not from the source); outside Level 2 counts as Level 3."
    levels:
      - level: 1
        drawn: [[90.0, -17.0], [45.0, 2.0], [30.0, 3.0], [-15.0, 3.0], [-30.0, -5.0]]
        closure: [[-30.0, -30.0], [90.0, -30.0]]
      - level: 2
        drawn: [[90.0, 5.4375], [-30.0, 12.1875]]
        closure: [[-70.0, 12.1875], [-70.0, -30.0], [90.0, -30.0]]
  - name: Neal-Smith, original boundaries
    variant: old
    classes: [I, II-C, II-L, III, IV]
    categories: [A]
    citation: "Neal & Smith, AFFDL-TR-70-74 (1970)"
    source: "UASLab/OpenFlightAnalysis NealSmithCrit.m 'old' ('TODO: Check bounary values'), commit 78f21d90084d4038a0ab809c3a24d46332c5bad1 [V-code]; note section 2.6"
    confirmed: false
    notes: "Closed as the revised table (closure vertices, not from the source)."
    levels:
      - level: 1
        drawn: [[90.0, -18.8889], [42.5, 1.1667], [15.0, 3.0], [-15.0, 3.0], [-30.0, -5.0]]
        closure: [[-30.0, -30.0], [90.0, -30.0]]
      - level: 2
        drawn: [[90.0, 6.5], [0.0, 11.0], [-30.0, 11.0]]
        closure: [[-70.0, 11.0], [-70.0, -30.0], [90.0, -30.0]]
