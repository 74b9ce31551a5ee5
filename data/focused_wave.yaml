# A focused wave group (NewWave, Tromans et al. 1991) in the 15 m x 1 m flap tank of
# data/irregular_tank.yaml (issue 15, check 2): the JONSWAP shape of Tp = 1.4 s,
# 200 components from 0.5 fp to 3 fp, a linear crest of 10 mm (kp A = 0.02) at
# x = 6 m, t = 25 s; gauges every 0.25 m from 4 m to 8 m. docs/waves.md.
#   nwt run data/focused_wave.yaml
#   nwt run data/focused_wave.yaml --set wavemaker.crest=0.05   # steeper: kp A = 0.1
name: focused_wave
tank:
  length: 15.0        # m
  depth: 1.0          # m
wavemaker:
  type: flap
  hinge_height: 0.0   # m above the bottom
  frequency: 0.7142857142857143  # Hz = 1 / tp: the beach's damping scale
  amplitude: 0        # m (regular signal only)
  wave_height: 0      # m (regular signal only)
  ramp: 5.0           # s (the group leaves the flap from about 8 s)
  stop: .inf          # s
  signal: focused
  spectrum: jonswap
  tp: 1.4             # s
  gamma: 3.3
  components: 200
  focus_x: 6.0        # m
  focus_t: 25.0       # s
  crest: 0.01         # m, linear crest amplitude
beach:
  enabled: true
  length: 4.0         # m
  strength: 1.0
mesh:
  free_surface_spacing: 0.04  # m
  wall_spacing: 0.1           # m
  bottom_spacing: 0.3         # m
time:
  dt: auto            # s: the phase error at f_max (docs/scenario.md)
  end: 28.0           # s
  integrator: abm4
gauges:
  - {name: x400, x: 4.0}
  - {name: x425, x: 4.25}
  - {name: x450, x: 4.5}
  - {name: x475, x: 4.75}
  - {name: x500, x: 5.0}
  - {name: x525, x: 5.25}
  - {name: x550, x: 5.5}
  - {name: x575, x: 5.75}
  - {name: x600, x: 6.0}
  - {name: x625, x: 6.25}
  - {name: x650, x: 6.5}
  - {name: x675, x: 6.75}
  - {name: x700, x: 7.0}
  - {name: x725, x: 7.25}
  - {name: x750, x: 7.5}
  - {name: x775, x: 7.75}
  - {name: x800, x: 8.0}
output:
  snapshot_every: 0.5 # s
