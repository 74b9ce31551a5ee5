# A half-immersed circular cylinder (radius 0.1 m) held fixed in regular waves of
# K a = omega^2 a / g = 1 (1.576 Hz, 0.63 m long, 5 mm amplitude): the model test of
# the exciting forces. Its heave force (bodies.csv cylinder.fy, the first harmonic)
# against the Haskind relation from Ursell's radiation damping, |F3| = rho g A Abar / K,
# with A the incident amplitude split from the reflected one (Mansard & Funke 1980) at
# gauges g1-g6 between the generating-absorbing zone and the body; its mean sway force,
# the drift force, against Maruo's rho g a_R^2 / 2 with the reflected amplitude a_R split
# there (docs/validation.md, "Model tests"; tests/apps/test_model_tests.cpp). 0.6 m
# deep: k h = 6, deep water. The body reflects 98.6 % of the wave.
#   nwt run data/fixed_circle_waves.yaml
name: fixed_circle_waves
tank:
  length: 5.6         # m
  depth: 0.6          # m
wavemaker:
  type: flap
  absorption: zone    # the absorbing zone alone (the default with a zone and bodies is both; docs/waves.md)
  hinge_height: 0.0   # m
  frequency: 1.5763   # Hz: K a = 1 for a = 0.1 m, g = 9.81 m/s^2
  amplitude: 0        # m
  wave_height: 0.01   # m: A = 5 mm, k A = 0.05
  ramp: 2.0           # s
  stop: .inf
absorber:
  start: 0.6          # m
  length: 1.3         # m: two wavelengths
  strength: 1.0       # -  (the default until 2026-12: the figures of docs/validation.md were measured with it)
beach:
  enabled: true
  length: 1.6         # m: 2.5 wavelengths, ending at the far wall
mesh:
  free_surface_spacing: 0.025   # m: 25 nodes a wavelength
  body_spacing: 0.0125          # m at the waterline points (with the step below: at 0.0127 s, 50 steps a
                                # period, a saw-tooth grows at the waterline from 19 s and the mean sway
                                # force doubles by 23 s; the uniform 0.025 m surface is steady there)
  wall_spacing: 0.04
  bottom_spacing: 0.1
time:
  dt: 0.006345        # s: 100 steps a period
  end: 24.0           # s: steady from 16 s
  integrator: abm4
gauges:               # m: between the zone (ends at 1.9 m) and the body, 0.1 to 0.6 m apart
  - {name: g1, x: 1.95}
  - {name: g2, x: 2.05}
  - {name: g3, x: 2.15}
  - {name: g4, x: 2.25}
  - {name: g5, x: 2.40}
  - {name: g6, x: 2.55}
  - {name: behind, x: 3.75}   # m: the transmitted wave
bodies:
  - name: cylinder
    shape: circle
    radius: 0.1           # m
    nodes_per_segment: 25 # on the wetted arc
    position: [3.0, 0.0]  # m: the centre on the still water line
    motion: {type: fixed}
output:
  snapshot_every: 0
  output_every: 0
