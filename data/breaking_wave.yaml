# A focused group that breaks in open water (issue 30): the NewWave group of
# data/focused_wave.yaml (JONSWAP shape, Tp = 1.4 s, 200 components over 0.5-3 fp,
# asked to focus at x = 6 m, t = 25 s) at a linear crest of 0.13 m (kp A = 0.28),
# which breaks at about x = 5.1 m, t = 23.1 s (B = u/c >= 0.85: docs/waves.md,
# "Breaking crests"). Gauges before (2 m) and after (10 m) the break give the energy
# flux it lost (docs/validation.md, "Breaking crests").
#   nwt run data/breaking_wave.yaml
#   nwt run data/breaking_wave.yaml --set wavemaker.crest=0.05   # no breaking: the reference
# The nodes crowd at the breaking crest's front face until two cross: the free surface
# is regridded where its spacing drifted by more than 1.3 (mesh.regrid_*).
name: breaking_wave
tank:
  length: 15.0        # m
  depth: 1.0          # m
wavemaker:
  type: flap
  hinge_height: 0.0   # m above the bottom
  frequency: 0.7142857142857143  # Hz = 1 / tp: the beach's damping scale
  amplitude: 0        # m (regular signal only)
  wave_height: 0      # m (regular signal only)
  ramp: 5.0           # s
  stop: .inf          # s
  signal: focused
  spectrum: jonswap
  tp: 1.4             # s
  gamma: 3.3
  components: 200
  focus_x: 6.0        # m
  focus_t: 25.0       # s
  crest: 0.13         # m, linear crest amplitude
waves:
  breaking: model
beach:
  enabled: true
  length: 4.0         # m
  strength: 1.0
mesh:
  free_surface_spacing: 0.04  # m
  wall_spacing: 0.1           # m
  bottom_spacing: 0.3         # m
  regrid_every: 1             # steps
  regrid_ratio: 1.3
time:
  dt: 0.016           # s
  end: 40.0           # s
  integrator: rk4
gauges:
  - {name: up, x: 2.0}
  - {name: x400, x: 4.0}
  - {name: x500, x: 5.0}
  - {name: x600, x: 6.0}
  - {name: x700, x: 7.0}
  - {name: down, x: 10.0}
output:
  snapshot_every: 0.5 # s
