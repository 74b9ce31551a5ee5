# An irregular sea in the 15 m x 1 m flap tank of data/flap_tank.yaml (issue 15,
# check 1): a JONSWAP spectrum of Hs = 50 mm, Tp = 1.4 s (kp h = 2.1, lambda_p = 2.97 m,
# kp Hs / 2 = 0.05), 200 components from 0.5 fp to 3 fp (the sea repeats after
# 1 / df = 112 s), a 3 m beach, a gauge 3 m from the flap. docs/waves.md.
#   nwt run data/irregular_tank.yaml                 # 120 s
#   nwt run data/irregular_tank.yaml --set wavemaker.seed=2
name: irregular_tank
tank:
  length: 15.0        # m
  depth: 1.0          # m
wavemaker:
  type: flap
  hinge_height: 0.0   # m above the bottom
  frequency: 0.7142857142857143  # Hz = 1 / tp: the beach's damping scale
  amplitude: 0        # m (regular signal only)
  wave_height: 0      # m (regular signal only)
  ramp: 5.0           # s (7 peak periods)
  stop: .inf          # s
  signal: irregular
  spectrum: jonswap
  hs: 0.05            # m
  tp: 1.4             # s
  gamma: 3.3
  components: 200
  f_min: 0.35714285714285715  # Hz = 0.5 / tp
  f_max: 2.142857142857143    # Hz = 3 / tp (lambda = 0.34 m)
  seed: 1
  random_amplitudes: false
beach:
  enabled: true
  length: 4.0         # m (1.3 peak wavelengths)
  strength: 1.0
mesh:
  free_surface_spacing: 0.04  # m (8.5 nodes per wavelength at f_max, 74 at the peak)
  wall_spacing: 0.1           # m
  bottom_spacing: 0.3         # m
time:
  dt: auto            # s: 0.0127 s, the phase error at f_max (docs/scenario.md); RK4 at 0.016 s took 2.3x the CPU for the same check-1 figures
  end: 120.0          # s
  integrator: abm4
gauges:
  - {name: g3, x: 3.0}
  - {name: g6, x: 6.0}
output:
  snapshot_every: 1.0 # s
