# Pilot rating scales as data. "confirmed" says whether the wording was copied
# from the primary document (true) or is the note's summary (false).
scales:
  cooper-harper:
    title: "Cooper-Harper handling qualities rating scale (HQR)"
    citation: "Cooper & Harper, NASA TN D-5153 (1969)"
    source: "wording verbatim from the summary in notes/handling-qualities.md section 1.2 [scale text L]; copy the full text from NASA TN D-5153 before use on a data-entry form"
    confirmed: false
    half_points: true
    decision_tree:
      - {question: "Is it controllable?", "no": [10]}
      - {question: "Is adequate performance attainable with a tolerable pilot workload?", "no": [7, 8, 9]}
      - {question: "Is it satisfactory without improvement?", "no": [4, 5, 6], "yes": [1, 2, 3]}
    level_limits: [3.5, 6.5]  # HQR <= 3.5 Level 1, <= 6.5 Level 2, else Level 3 (note section 1.1) [L]
    points:
      - {value: 1, descriptor: "excellent"}
      - {value: 2, descriptor: "good"}
      - {value: 3, descriptor: "fair (minimal compensation)"}
      - {value: 4, descriptor: "minor but annoying (moderate compensation for desired)"}
      - {value: 5, descriptor: "moderately objectionable (considerable compensation for adequate)"}
      - {value: 6, descriptor: "very objectionable but tolerable (extensive compensation for adequate)"}
      - {value: 7, descriptor: "major deficiencies (adequate not attainable with maximum tolerable compensation; controllability not in question)"}
      - {value: 8, descriptor: "considerable compensation required for control"}
      - {value: 9, descriptor: "intense compensation required to retain control"}
      - {value: 10, descriptor: "control will be lost"}
  pio:
    title: "PIO tendency rating scale (PIOR)"
    citation: "MIL-STD-1797A (1990), PIO tendency classification (Calspan scale)"
    source: "wording verbatim from the summary in notes/handling-qualities.md section 1.2 [L]"
    confirmed: false
    half_points: false
    level_limits: [2, 4]  # PIOR 1-2 ~ Level 1, 3-4 ~ Level 2, 5-6 ~ Level 3 (Mitchell & Hoh) [L]
    points:
      - {value: 1, descriptor: "no tendency to induce undesirable motions"}
      - {value: 2, descriptor: "undesirable motions tend to occur with abrupt manoeuvres / tight control, preventable by pilot technique"}
      - {value: 3, descriptor: "undesirable motions easily induced with abrupt manoeuvres / tight control, preventable only at a sacrifice in task performance or with considerable attention"}
      - {value: 4, descriptor: "oscillations tend to develop with abrupt manoeuvres / tight control, pilot must reduce gain or abandon the task to recover"}
      - {value: 5, descriptor: "divergent oscillations tend to develop with abrupt manoeuvres / tight control, pilot must open the loop (release or freeze the stick)"}
      - {value: 6, descriptor: "disturbance or normal pilot control may cause divergent oscillation, pilot must open the loop"}
  rqr:
    title: "Ride quality rating (RQR), ASE influence rating scale"
    citation: "Raney, Jackson, Buttrill & Adams, AIAA 2001-4006, as reproduced in seed 001 Table 5"
    source: "seed 001 (f91f0552e689e4a2) Table 5, verbatim"
    confirmed: true
    half_points: false
    footnotes: {Acceptable: "No improvement necessary.", Marginal: "Improvement desired/warranted.", Unacceptable: "Improvement required/mandatory."}
    points:
      - {value: 1, descriptor: "Cockpit vibrations do not impact ride quality", assessment: Acceptable}
      - {value: 2, descriptor: "Cockpit vibrations are perceptible but not objectionable", assessment: Acceptable}
      - {value: 3, descriptor: "Cockpit vibrations are mildly objectionable", assessment: Marginal}
      - {value: 4, descriptor: "Cockpit vibrations are moderately objectionable", assessment: Marginal}
      - {value: 5, descriptor: "Cockpit vibrations are highly objectionable", assessment: Unacceptable}
      - {value: 6, descriptor: "Cockpit vibrations cause abandonment of task", assessment: Unacceptable}
  cir:
    title: "Control influence rating (CIR), ASE influence rating scale"
    citation: "Raney, Jackson, Buttrill & Adams, AIAA 2001-4006, as reproduced in seed 001 Table 5"
    source: "seed 001 (f91f0552e689e4a2) Table 5, verbatim"
    confirmed: true
    half_points: false
    footnotes: {Acceptable: "No improvement necessary.", Marginal: "Improvement desired/warranted.", Unacceptable: "Improvement required/mandatory."}
    points:
      - {value: 1, descriptor: "Pilot does not alter control inputs as a result of aircraft flexibility", assessment: Acceptable}
      - {value: 2, descriptor: "Pilot intentionally modifies control inputs to avoid excitation of flexible modes", assessment: Marginal}
      - {value: 3, descriptor: "Cockpit vibrations impact precision of voluntary control inputs", assessment: Unacceptable}
      - {value: 4, descriptor: "Cockpit vibrations cause occasional involuntary control inputs", assessment: Unacceptable}
      - {value: 5, descriptor: "Cockpit vibrations cause frequent involuntary control inputs", assessment: Unacceptable}
      - {value: 6, descriptor: "Cockpit vibrations cause sustained involuntary control inputs or loss of control", assessment: Unacceptable}
