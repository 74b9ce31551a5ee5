# Free roll decay of the rounded-bilge section of data/bilge_waves.yaml (beam 0.4 m,
# draft 0.2 m: beam/draft 2; bilge radius 0.05 m, a quarter circle of 4 straight
# segments), released 3 deg from its equilibrium in still water, free in sway, heave
# and roll, beaches at both ends. Gives the section's natural roll frequency
# (docs/validation.md, "The waterline under large motions"), at which
# data/bilge_waves.yaml and data/box_forced_roll.yaml are driven.
name: bilge_roll_decay
tank:
  length: 12.0         # m
  depth: 1.0           # m
wavemaker:
  type: none
  hinge_height: 0.0
  frequency: 0.8       # Hz: about the roll frequency, tunes the beaches
  amplitude: 0
  wave_height: 0
  ramp: 0
  stop: .inf
beach:
  enabled: true
  length: 4.0          # m: 1.6 wavelengths at 0.8 Hz
  left_length: 4.0     # m
mesh:
  free_surface_spacing: 0.08   # m (30 nodes per wavelength at 0.8 Hz)
  body_spacing: 0.02           # m at the waterlines, like the hull's waterline elements
  body_transition: 0.5         # m
  wall_spacing: 0.1            # m
  bottom_spacing: 0.3          # m
time:
  dt: 0.01             # s: omega_N dt = 0.39 for the 0.02 m waterline spacing (ABM4 limit 0.8), c dt / dx = 0.98
  end: 20.0            # s
  integrator: abm4
gauges:
  - {name: near, x: 5.0}
output:
  snapshot_every: 0.5
bodies:
  - name: section
    shape: polygon
    # bottom and sides split into straight edges of 0.1 m and 0.0875 m, the bilges quarter circles of 4 segments
    vertices: [[-0.150000, -0.200000], [-0.050000, -0.200000], [0.050000, -0.200000], [0.150000, -0.200000],
               [0.169134, -0.196194], [0.185355, -0.185355], [0.196194, -0.169134], [0.200000, -0.150000],
               [0.200000, -0.062500], [0.200000, 0.025000], [0.200000, 0.112500], [0.200000, 0.200000],
               [-0.200000, 0.200000], [-0.200000, 0.112500], [-0.200000, 0.025000], [-0.200000, -0.062500],
               [-0.200000, -0.150000], [-0.196194, -0.169134], [-0.185355, -0.185355], [-0.169134, -0.196194]]
    nodes_per_segment: 5
    mass: 78.826834            # kg/m = rho x the submerged area 0.0788268 m^2: floats at 0.2 m
    inertia: 1.545006          # kg m^2/m about G: radius of gyration 0.14 m (0.35 beam)
    center_of_mass: [0.0, -0.1]  # m: KG = 0.1 m, GM = 0.069 m
    position: [6.0, 0.0]       # m
    initial: {droll: 0.05236}  # rad: released 3 deg from its equilibrium
    mooring: {stiffness: 20.0, damping: 10.0, point: [0.0, -0.1]}   # N/m, N s/m: the sway spring of data/bilge_waves.yaml
