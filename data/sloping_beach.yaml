# A sloping beach under the absorbing zone: the piston tank of data/piston_tank.yaml
# (0.6 Hz in 0.6 m of water, kh = 1.0, lambda = 3.8 m, a 30 mm linear wave) with the
# bottom rising at 1:20 from x = 12 m to 0.2 m at the far wall, under the 7 m
# absorbing zone (x = 13-20 m). The three gauges on the flat part separate the
# incident and reflected waves (Mansard & Funke 1980; docs/validation.md).
name: sloping_beach
tank:
  length: 20.0        # m
  depth: 0.6          # m
  bottom: [[0, 0.6], [12, 0.6], [20, 0.2]]
wavemaker:
  type: piston
  hinge_height: 0.0   # m (unused by a piston)
  frequency: 0.6      # Hz
  amplitude: 0        # m (0: derived from wave_height)
  wave_height: 0.03   # m
  ramp: 3.0           # s
  stop: .inf          # s
beach:
  enabled: true
  length: 7.0         # m (about 2 wavelengths)
  strength: 1.0
mesh:
  free_surface_spacing: 0.15  # m (25 nodes per wavelength)
  wall_spacing: 0.075         # m
  bottom_spacing: 0.2         # m
time:
  dt: 0.04            # s (42 steps per period)
  end: 40.0           # s
  integrator: abm4
gauges:
  - {name: g1, x: 6.0}
  - {name: g2, x: 6.7}
  - {name: g3, x: 7.5}
