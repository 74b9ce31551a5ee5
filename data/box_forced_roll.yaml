# Forced roll of a rectangular section (beam 0.4 m, draft 0.2 m: beam/draft 2; sharp
# bilges, deck 0.2 m above the waterline) at 15 deg amplitude about its waterline centre,
# at its natural roll frequency, 0.808 Hz: the free roll decay of the same section with
# the mass properties below (KG 0.1 m, GM 0.067 m, radius of gyration 0.14 m), measured
# by
#   nwt run data/box_forced_roll.yaml --set bodies.0.motion.type=free \
#     --set bodies.0.initial.droll=0.05236 --set time.end=20
# (docs/validation.md, "The waterline under large motions"). Beaches at both ends.
name: box_forced_roll
tank:
  length: 12.0         # m
  depth: 1.0           # m
wavemaker:
  type: none
  hinge_height: 0.0
  frequency: 0.808    # Hz: the roll frequency, tunes the beaches
  amplitude: 0
  wave_height: 0
  ramp: 0
  stop: .inf
beach:
  enabled: true
  length: 4.0          # m: 1.7 wavelengths at 0.81 Hz
  left_length: 4.0     # m
mesh:
  free_surface_spacing: 0.08   # m (30 nodes per wavelength)
  body_spacing: 0.02           # m at the waterlines, like the hull's waterline elements
  body_transition: 0.5         # m
  wall_spacing: 0.1            # m
  bottom_spacing: 0.3          # m
  regrid_every: 5              # steps: check the spacing every 0.05 s, and
  regrid_ratio: 1.5            # regrid a segment whose spacing drifted by 1.5 (docs/validation.md, "Regridding")
time:
  dt: 0.01             # s: omega_N dt = 0.39 for the 0.02 m waterline spacing (ABM4 limit 0.8)
  end: 60.0            # s
  integrator: abm4
gauges:
  - {name: left, x: 4.5}    # m: the radiated waves, 1.5 m from the box, before the beaches
  - {name: right, x: 7.5}
output:
  snapshot_every: 0.5
  output_every: 0.02
bodies:
  - name: box
    shape: polygon
    vertices: [[-0.2, -0.2], [0.2, -0.2], [0.2, 0.2], [-0.2, 0.2]]   # m, the frame at the waterline centre
    nodes_per_segment: 9
    node_grading: 1.5          # nodes graded toward the sharp bilges
    mass: 80.0                 # kg/m = rho B T
    inertia: 1.568             # kg m^2/m about G: radius of gyration 0.14 m (0.35 beam)
    center_of_mass: [0.0, -0.1]  # m: KG = 0.1 m, GM = 0.067 m
    position: [6.0, 0.0]       # m
    motion: {type: roll, amplitude: 0.261799, frequency: 0.808, ramp: 3.0}   # rad (15 deg), Hz, s
