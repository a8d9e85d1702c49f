# Smith-Geddes: attitude phase at the criterion frequency Phi_theta(omega_c) [deg]
# against Psi = Phi_nz(omega_c) - 14.3 omega_c [deg].
criterion: Smith-Geddes
kind: plane
axes: {x: "Phi_theta(omega_c) [deg]", y: "Psi [deg]"}
tables:
  - name: Smith-Geddes levels
    classes: [I, II-C, II-L, III, IV]
    categories: [A, B, C]
    citation: "Smith & Geddes, AFWAL-TR-81-3090 (1981)"
    source: "UASLab/OpenFlightAnalysis SmithGeddesCrit.m ('TODO: Check bounary values'), commit 78f21d90084d4038a0ab809c3a24d46332c5bad1 [V-code]; note section 4"
    confirmed: false
    notes: "Level 1: Phi_theta > -123 deg for Psi <= -160 deg, > -130 deg above; Level 2: > -148 deg for Psi <= -220 deg, > -165 deg above. Polygons continued vertically beyond the source's Psi range -380..-90 deg and closed at Phi_theta = 0 (closure vertices, not from the source); outside Level 2 counts as Level 3. Type III PIO line Phi_theta = -180 deg; Type I PIO region bounded by Phi_theta = -165 deg and Psi = -180 deg."
    levels:
      - level: 1
        drawn: [[-123.0, -380.0], [-123.0, -160.0], [-130.0, -160.0], [-130.0, -90.0]]
        closure: [[-130.0, 360.0], [0.0, 360.0], [0.0, -720.0], [-123.0, -720.0]]
      - level: 2
        drawn: [[-148.0, -380.0], [-148.0, -220.0], [-165.0, -220.0], [-165.0, -90.0]]
        closure: [[-165.0, 360.0], [0.0, 360.0], [0.0, -720.0], [-148.0, -720.0]]
    lines:
      type III PIO: [[-180.0, -380.0], [-180.0, -90.0]]
      type I PIO: [[-165.0, -380.0], [-165.0, -180.0], [-220.0, -180.0]]
