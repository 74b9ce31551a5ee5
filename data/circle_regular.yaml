# The regular-wave side of issue 15's check 3: data/circle_irregular.yaml's tank,
# cylinder and gauge in a regular sea of H = 20 mm (the irregular run's Hs), one
# frequency a run. The first harmonic of the cylinder's heave over that of the incident
# gauge `inc` (apps/plots/nwt_rao_check.py --gauge inc) is the RAO that the irregular
# run's transfer function must match (docs/validation.md, check 3).
#   for f in 1.1 1.2 1.3 1.5; do nwt run data/circle_regular.yaml --set wavemaker.frequency=$f --out runs/circle_$f; done
name: circle_regular
tank:
  length: 8.0         # m
  depth: 1.0          # m
wavemaker:
  type: flap
  absorption: zone    # the absorbing zone alone (the default with a zone and bodies is both; docs/waves.md)
  hinge_height: 0.0   # m above the bottom
  frequency: 1.3      # Hz
  amplitude: 0        # m: derived from wave_height
  wave_height: 0.02   # m (the Biesel transfer function of the flap)
  ramp: 3.0           # s
  stop: .inf          # s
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
  end: 30.0          # s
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
