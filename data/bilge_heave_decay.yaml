# Heave decay of the rounded-bilge section of data/bilge_waves.yaml (beam 0.4 m, draft
# 0.2 m, bilge radius 0.05 m), free in sway, heave and roll, released half its draft
# (0.1 m) above its equilibrium in still water: its bottom starts 0.1 m below the surface,
# it falls to about 1.3 drafts, its waterline runs 0.2 m up and down its sides. A closed
# tank (walls at both ends, no beach), so that the fluid's and the body's energy together
# stay at their start, less what a cut removes (docs/validation.md, "The waterline under
# large motions"), for 60 s.
name: bilge_heave_decay
tank:
  length: 12.0         # m: the waves the fall radiates come back from the walls after 12 s
  depth: 1.0           # m
wavemaker:
  type: none
  hinge_height: 0.0
  frequency: 0.75      # Hz: about the heave frequency (no beach: only the step's advice uses it)
  amplitude: 0
  wave_height: 0
  ramp: 0
  stop: .inf
mesh:
  free_surface_spacing: 0.08   # m (35 nodes per wavelength at 0.75 Hz)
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
  - {name: near, x: 5.0}
output:
  snapshot_every: 0.5
  output_every: 0.02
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
    initial: {dy: 0.1}         # m: released half its draft above its equilibrium
