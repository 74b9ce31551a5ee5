# The survival table of issue 30 (docs/validation.md, "The survival table"): the elastic
# catamaran of data/catamaran_irregular.yaml in JONSWAP seas Hs 0.05 / 0.08 / 0.11 / 0.14 m
# x Tp 1.0 / 1.4 / 1.8 s, 120 s each, the band 0.5 / tp to 2 / tp and the beach's scale
# (wavemaker.frequency) 1 / tp, with the file's other keys (seed 1, absorber zone, beach,
# moorings). The step: ABM4 at dt = 0.01 s. `time.dt: auto` (0.0136 s at Tp 1.0 s, 0.0174 s
# at 1.4 s, 0.0203 s at 1.8 s: the stability of the 0.02 m waterline spacing, omega_N dt <= 0.8,
# and the phase error at f_max) completed 1 of the 12 cases: 10 of the 11 stops are at a hull's
# contact, its last free-surface node driven into the hull within a step (the spacing next to
# a contact falls below mesh.body_spacing, to 0.013-0.016 m, as regrid_ratio 1.5 allows, so
# omega_N dt reaches 0.9-1.0, where ABM4's parasitic root grows). At 0.01 s the Hs 0.14 m,
# Tp 1.8 s case, which stopped at 10.25 s with auto, ran 20 s. docs/validation.md.
#   nice nwt sweep data/catamaran_survival_sweep.yaml --jobs 2   # -> runs/catamaran_survival/
#   python3 apps/plots/nwt_survival.py runs/catamaran_survival  # the table and the figure
scenario: catamaran_irregular.yaml
name: catamaran_survival
cases:
  - {wavemaker.tp: 1.0, wavemaker.frequency: 1.0, wavemaker.f_min: 0.5, wavemaker.f_max: 2.0}
  - {wavemaker.tp: 1.4, wavemaker.frequency: 0.7142857142857143, wavemaker.f_min: 0.35714285714285715, wavemaker.f_max: 1.4285714285714286}
  - {wavemaker.tp: 1.8, wavemaker.frequency: 0.5555555555555556, wavemaker.f_min: 0.2777777777777778, wavemaker.f_max: 1.1111111111111112}
grid:
  wavemaker.hs: [0.05, 0.08, 0.11, 0.14]   # m
set:
  time.end: 120.0                          # s
  time.dt: 0.01                            # s (omega_N dt = 0.39 at 0.02 m; above)
  time.integrator: abm4
  output.snapshot_every: 0                 # s: no snapshots (12 cases)
  output.plots: false
