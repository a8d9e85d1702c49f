# Acceptance of a low-order equivalent system fit: the mismatch cost and the
# maximum unnoticeable added dynamics (MUAD) envelopes of Wood & Hodgkinson,
# as transfer functions [numerator, denominator] in s, highest power first.
criterion: LOES acceptance
kind: envelopes
mismatch_limit: 10.0
envelopes:
  gain_upper: {numerator: [3.16, 31.61, 22.79], denominator: [1.0, 27.14, 1.84]}
  gain_lower: {numerator: [0.095, 9.92, 2.15], denominator: [1.0, 11.6, 4.95]}
  phase_upper: {numerator: [68.89, 1100.12, -275.22], denominator: [1.0, 39.94, 9.99]}
  phase_lower: {numerator: [475.32, 184100.0, 29460.0], denominator: [1.0, 11.66, 0.039]}
tables:
  - name: LOES mismatch and MUAD envelopes
    classes: [I, II-C, II-L, III, IV]
    categories: [A, B, C]
    citation: "Hodgkinson (mismatch M <= 10, 'pilot would not notice the difference'); Wood & Hodgkinson, maximum unnoticeable added dynamics; MIL-STD-1797A"
    source: "UASLab/OpenFlightAnalysis LoesBound.m and LoesCost.m, commit 78f21d90084d4038a0ab809c3a24d46332c5bad1 ('TODO: Check bounary values') [V-code]; the mismatch limit is [L]; note section 2.1 items 4-5"
    confirmed: false
    notes: "The published phase envelopes also carry e^{+0.006 s} (upper) and e^{-0.0072 s} (lower) [L]; they are left out here, as in LoesBound.m. The phase envelopes are the phase of the transfer functions in the principal branch (-180, 180] deg, as MATLAB's bode gives it."
    levels: []
