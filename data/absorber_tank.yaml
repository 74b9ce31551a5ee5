# The generating-absorbing zone (absorber.*, docs/waves.md) in a tank whose far wall
# reflects everything: an 8 m x 1 m flap tank, 1 Hz, H = 20 mm, no beach. Between the
# flap and the zone (gauge g06, 0.6 m) only the paddle's own wave should be seen; without
# the zone the wall's reflection comes back, is reflected again by the flap, and the
# first harmonic there swings from 4.4 to 10.6 mm (docs/validation.md, "Absorbing the
# reflections at the paddle"; test_absorber_validation).
#   nwt run data/absorber_tank.yaml                                   # with the zone
#   nwt run data/absorber_tank.yaml --set absorber.length=0           # without
#   nwt run data/absorber_tank.yaml --set absorber.length=0 --set beach.enabled=true   # reference: a beach
name: absorber_tank
tank: {length: 8.0, depth: 1.0}   # m, m
wavemaker: {type: flap, hinge_height: 0.0, frequency: 1.0, amplitude: 0, wave_height: 0.02, ramp: 2.0, stop: .inf}  # m, Hz, m, m, s, s
beach: {enabled: false, length: 3.0, strength: 1.0}  # m (the reference run's beach)
absorber:
  start: 1.0          # m
  length: 2.5         # m (1.6 wavelengths at 1 Hz, 1.56 m)
  strength: 1.0
mesh: {free_surface_spacing: 0.06, wall_spacing: 0.1, bottom_spacing: 0.25}  # m
time: {dt: 0.02, end: 30.0, integrator: abm4}  # s
gauges:
  - {name: g06, x: 0.6}   # m: between the flap and the zone
  - {name: g4, x: 4.0}    # m: between the zone and the wall
output: {snapshot_every: 0, plots: false}
