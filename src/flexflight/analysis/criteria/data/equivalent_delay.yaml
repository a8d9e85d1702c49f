# Equivalent time delay of a low-order equivalent system fit.
criterion: equivalent time delay
kind: limits
quantities:
  tau_e: s
tables:
  - name: equivalent time delay, all axes
    classes: [I, II-C, II-L, III, IV]
    categories: [A, B, C]
    citation: "MIL-F-8785C (1980), 3.5.3; MIL-STD-1797A (1990)"
    source: "SIDPAC milstd.m (E. A. Morelli) [V-code]; note section 2.1 item 6"
    confirmed: false
    notes: ""
    levels:
      - {level: 1, max: {tau_e: 0.10}}
      - {level: 2, max: {tau_e: 0.20}}
      - {level: 3, max: {tau_e: 0.25}}
