# Short-period CAP, frequency and damping boundaries (MIL-F-8785C 3.2.2.1).
# Provenance tags follow ../shared/notes/handling-qualities.md section 0: every
# number here is [V-code] or [L], none was read in the primary document, so every
# table is confirmed: false until someone checks it against MIL-F-8785C.
criterion: short period
kind: limits
quantities:
  cap: "1/(g s^2)"
  omega_sp: rad/s
  zeta_sp: "-"
tables:
  - name: CAP, category A
    part: cap
    classes: [I, II-C, II-L, III, IV]
    categories: [A]
    citation: "MIL-F-8785C (1980), 3.2.2.1.1 and Fig. 1 (CAP iso-lines in the n/alpha-omega_sp plane)"
    source: "UASLab/OpenFlightAnalysis CapCrit.m and ShortPeriodCrit.m, commit 78f21d90084d4038a0ab809c3a24d46332c5bad1 [V-code]; note section 2.2"
    confirmed: false
    notes: "Level 3: the CAP 0.16 line extended without an omega_sp floor (ShortPeriodCrit.m)."
    levels:
      - {level: 1, min: {cap: 0.28, omega_sp: 1.0}, max: {cap: 3.6}}
      - {level: 2, min: {cap: 0.16, omega_sp: 0.6}, max: {cap: 10.0}}
      - {level: 3, min: {cap: 0.16}}
  - name: CAP, category B
    part: cap
    classes: [I, II-C, II-L, III, IV]
    categories: [B]
    citation: "MIL-F-8785C (1980), 3.2.2.1.1 and Fig. 2"
    source: "UASLab/OpenFlightAnalysis CapCrit.m, commit 78f21d90084d4038a0ab809c3a24d46332c5bad1 [V-code]; note section 2.2"
    confirmed: false
    notes: "No omega_sp floor for category B."
    levels:
      - {level: 1, min: {cap: 0.085}, max: {cap: 3.6}}
      - {level: 2, min: {cap: 0.038}, max: {cap: 10.0}}
      - {level: 3, min: {cap: 0.038}}
  - name: CAP, category C, classes I, II-C, IV
    part: cap
    classes: [I, II-C, IV]
    categories: [C]
    citation: "MIL-F-8785C (1980), 3.2.2.1.1 and Fig. 3"
    source: "Level 1 CAP range: UASLab CapCrit.m [V-code]; Level 2 lower CAP 0.096 and the omega_sp floors 0.87/0.6 rad/s [L]; note section 2.2"
    confirmed: false
    notes: "Level 2 lower CAP bound: CapCrit.m has 0.05, the figure value commonly quoted is 0.096 [L], used here. The n/alpha minima of Fig. 3 [L] are not included."
    levels:
      - {level: 1, min: {cap: 0.16, omega_sp: 0.87}, max: {cap: 3.6}}
      - {level: 2, min: {cap: 0.096, omega_sp: 0.6}, max: {cap: 10.0}}
      - {level: 3, min: {cap: 0.096}}
  - name: CAP, category C, classes II-L, III
    part: cap
    classes: [II-L, III]
    categories: [C]
    citation: "MIL-F-8785C (1980), 3.2.2.1.1 and Fig. 3"
    source: "Level 1 CAP range: UASLab CapCrit.m [V-code]; Level 2 lower CAP 0.096 and the omega_sp floors 0.7/0.4 rad/s [L]; note section 2.2"
    confirmed: false
    notes: "Level 2 lower CAP bound: CapCrit.m has 0.05, the figure value commonly quoted is 0.096 [L], used here. The n/alpha minima of Fig. 3 [L] are not included."
    levels:
      - {level: 1, min: {cap: 0.16, omega_sp: 0.7}, max: {cap: 3.6}}
      - {level: 2, min: {cap: 0.096, omega_sp: 0.4}, max: {cap: 10.0}}
      - {level: 3, min: {cap: 0.096}}
  - name: short-period damping, categories A and C
    part: damping
    classes: [I, II-C, II-L, III, IV]
    categories: [A, C]
    citation: "MIL-F-8785C (1980), 3.2.2.1.2 and Table IV"
    source: "SIDPAC milstd.m (E. A. Morelli) zeta_lim = [0.35, 1.30; 0.25, 2.00; 0.15, 10] and UASLab CapCrit.m [V-code]; note section 2.2"
    confirmed: false
    notes: "The Level 3 minimum 0.15 may be reduced at high altitude with procuring-activity approval [L]."
    levels:
      - {level: 1, min: {zeta_sp: 0.35}, max: {zeta_sp: 1.30}}
      - {level: 2, min: {zeta_sp: 0.25}, max: {zeta_sp: 2.00}}
      - {level: 3, min: {zeta_sp: 0.15}}
  - name: short-period damping, category B
    part: damping
    classes: [I, II-C, II-L, III, IV]
    categories: [B]
    citation: "MIL-F-8785C (1980), 3.2.2.1.2 and Table IV"
    source: "[L], note section 2.2"
    confirmed: false
    notes: "Level 3 minimum: 0.15 [L]; UASLab CapCrit.m uses 0.10 for category B (conflict, check MIL-F-8785C)."
    levels:
      - {level: 1, min: {zeta_sp: 0.30}, max: {zeta_sp: 2.00}}
      - {level: 2, min: {zeta_sp: 0.20}, max: {zeta_sp: 2.00}}
      - {level: 3, min: {zeta_sp: 0.15}}
