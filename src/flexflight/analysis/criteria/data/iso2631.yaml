# ISO 2631-1:1997 / ISO 8041 frequency weightings: parameters of the analogue
# filter definitions (note section 7.1, [V-doc] in a secondary reproduction:
# the ISO 8041 parameter table of the Larson Davis HVM200 reference manual,
# manualshive.com/en/manual/larson-davis/hvm200/3698114?page=33). null = infinite
# frequency (the factor is absent). Frequencies in Hz.
citation: "ISO 2631-1:1997 Table 3 and Annex A; ISO 8041 (weighting-filter parameters)"
source: "Larson Davis HVM200 reference manual, ISO 8041 parameter table (manualshive.com/en/manual/larson-davis/hvm200/3698114?page=33) [V-doc, secondary]"
confirmed: true
weightings:
  Wb: {f1: 0.4, f2: 100.0, f3: 16.0, f4: 16.0, Q4: 0.55, f5: 2.5, Q5: 0.9, f6: 4.0, Q6: 0.95, K: 1.024, use: "vertical, rail (ISO 2631-4) / BS 6841"}
  Wc: {f1: 0.4, f2: 100.0, f3: 8.0, f4: 8.0, Q4: 0.63, f5: null, Q5: null, f6: null, Q6: null, K: 1.0, use: "x seat-back"}
  Wd: {f1: 0.4, f2: 100.0, f3: 2.0, f4: 2.0, Q4: 0.63, f5: null, Q5: null, f6: null, Q6: null, K: 1.0, use: "x, y seat / standing"}
  We: {f1: 0.4, f2: 100.0, f3: 1.0, f4: 1.0, Q4: 0.63, f5: null, Q5: null, f6: null, Q6: null, K: 1.0, use: "rotational (roll, pitch, yaw)"}
  Wf: {f1: 0.08, f2: 0.63, f3: null, f4: 0.25, Q4: 0.86, f5: 0.0625, Q5: 0.80, f6: 0.10, Q6: 0.80, K: 1.0, use: "motion sickness (z)"}
  Wj: {f1: 0.4, f2: 100.0, f3: null, f4: null, Q4: null, f5: 3.75, Q5: 0.91, f6: 5.32, Q6: 0.91, K: 1.0, use: "head, recumbent"}
  Wk: {f1: 0.4, f2: 100.0, f3: 12.5, f4: 12.5, Q4: 0.63, f5: 2.37, Q5: 0.91, f6: 3.35, Q6: 0.91, K: 1.0, use: "z seat / standing / feet"}
# ISO 2631-1:1997 Annex C comfort reactions in public transport, a_w [m/s^2]
# (overlapping ranges, as in the standard) [L]: not read in the standard.
comfort:
  citation: "ISO 2631-1:1997 Annex C (C.2.3)"
  source: "note section 7.2 [L]"
  confirmed: false
  bands:
    - {low: 0.0, high: 0.315, wording: "not uncomfortable"}
    - {low: 0.315, high: 0.63, wording: "a little uncomfortable"}
    - {low: 0.5, high: 1.0, wording: "fairly uncomfortable"}
    - {low: 0.8, high: 1.6, wording: "uncomfortable"}
    - {low: 1.25, high: 2.5, wording: "very uncomfortable"}
    - {low: 2.0, high: null, wording: "extremely uncomfortable"}
