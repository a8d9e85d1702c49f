# C* = n_zp + (V_co / g) q time-response envelope.
criterion: C*
kind: envelope
crossover_speed: 121.92  # V_co = 400 ft/s [m/s] [L]
tables:
  - name: C* envelope
    classes: [I, II-C, II-L, III, IV]
    categories: [A, B, C]
    citation: "Tobie, Elliott & Malcom, Boeing D6-10725 (1966)"
    source: "note section 2.5: the crossover speed 400 ft/s is [L]; the envelope coordinates were not retrievable"
    confirmed: false
    notes: "No envelope polylines: the C* response is computed and drawn, not rated, until the envelope is digitised from Tobie et al. or a textbook reproduction."
    levels: []
