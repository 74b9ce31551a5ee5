# The heave RAO of a freely floating half-immersed circular cylinder from one
# irregular run (issue 15, check 3): radius 0.1 m (data/heave_decay.yaml's body,
# damped heave frequency 1.44 Hz) in an 8 m x 1 m flap tank with a 2.5 m beach,
# a JONSWAP sea of Hs = 20 mm, Tp = 0.8 s (kp a = 0.13 at the peak), a gauge 1 m in
# front of the cylinder and an incident gauge at it (the paddle's linear wave). `nwt
# analyze --reference inc` gives the transfer function incident wave -> heave;
# regular runs at single frequencies (--set wavemaker.signal=regular ...) give the
# same ratio by a harmonic fit (docs/validation.md, "Wavemaker signals").
#   nwt run data/circle_irregular.yaml && nwt analyze runs/circle_irregular --reference inc
name: circle_irregular
tank:
  length: 8.0         # m
  depth: 1.0          # m
wavemaker:
  type: flap
  absorption: zone    # the absorbing zone alone (the default with a zone and bodies is both; docs/waves.md)
  hinge_height: 0.0   # m above the bottom
  frequency: 1.25     # Hz = 1 / tp: the beach's damping scale
  amplitude: 0        # m (regular signal only)
  wave_height: 0      # m (regular signal only)
  ramp: 3.0           # s
  stop: .inf          # s
  signal: irregular
  spectrum: jonswap
  hs: 0.02            # m
  tp: 0.8             # s
  gamma: 3.3
  components: 200
  f_min: 0.7          # Hz
  f_max: 2.0          # Hz (lambda = 0.39 m)
  seed: 1
  random_amplitudes: false
beach:
  enabled: true
  length: 2.5         # m (2.5 peak wavelengths)
  strength: 1.0
absorber:             # generating-absorbing zone (docs/waves.md): the cylinder's reflection is absorbed
  start: 0.8          # m   in front of the flap, not re-reflected by it
  length: 1.5         # m   1.5 peak wavelengths (1.0 m)
  strength: 1.0       # -   the strength of these cases (the default was 1 until 2026-12, now 0.3)
mesh:
  free_surface_spacing: 0.025  # m (16 nodes per wavelength at f_max)
  wall_spacing: 0.05           # m
  bottom_spacing: 0.2          # m
  regrid_ratio: 1.5            # regrid a free-surface segment whose spacing drifted by 1.5 (docs/scenario.md)
time:
  dt: 0.01            # s (80 steps per peak period)
  end: 100.0          # s
  integrator: abm4
gauges:
  - {name: g3, x: 3.0}
  - {name: inc, x: 4.0, incident: true}  # the paddle's linear wave at the cylinder: the RAO reference
bodies:
  - name: cylinder
    shape: circle
    radius: 0.1                 # m
    nodes_per_segment: 25       # on the wetted arc
    mass: 15.70796              # kg/m = rho pi a^2 / 2
    inertia: 0.0785398          # kg m^2/m
    position: [4.0, 0.0]        # m
    mooring: {stiffness: 3.0, damping: 2.0}  # N/m, N s/m: holds it against the drift force (sway period about 20 s)
output:
  snapshot_every: 0           # s (off)
