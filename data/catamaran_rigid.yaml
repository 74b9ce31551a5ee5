# The seed's catamaran with a RIGID coupling (all links welded), as in its Fig. 11;
# otherwise as data/catamaran.yaml. The seed's elastic catamaran in a flap tank ("Elasto-dynamics of multihulls in
# nonlinear beam seas"): two hulls of 237.3 kg and 20 kg m^2 joined by a beam of 7
# links (0.9 kg, 0.2 m) with springs of 67.71 N m/rad and dashpots of 0.1 N m s,
# 1.0 Hz waves of about 50 mm, the flap stopped after 10 s, a reflecting far wall.
# Reconstructed values (hull section, centre of mass height, hull spacing, tank) and
# why: docs/catamaran.md. Masses are per unit width of the 2D tank.
name: catamaran_rigid
tank:
  length: 9.0          # m (2 L - x_body = 13.5 m, docs/catamaran.md)
  depth: 1.0           # m
wavemaker:
  type: flap
  absorption: zone     # no active absorption: the seed's tank (the default with bodies is active; docs/waves.md)
  hinge_height: 0.0    # m
  frequency: 1.0       # Hz (the seed: 0.6 - 1.2 Hz)
  amplitude: 0         # m: from wave_height
  wave_height: 0.05    # m
  ramp: 2.0            # s
  stop: 10.0           # s (the seed stops the flap after 10 s)
mesh:
  free_surface_spacing: 0.065  # m (24 nodes per wavelength at 1 Hz)
  body_spacing: 0.02           # m at the hulls' waterlines, like their waterline elements (docs/validation.md, check 2)
  body_transition: 0.5         # m over which it grows to free_surface_spacing
  wall_spacing: 0.1            # m
  bottom_spacing: 0.3          # m
time:
  dt: 0.01             # s (the seed's step)
  end: 20.0            # s
  integrator: abm4     # 2 BEM solves a step (the seed's scheme); the welded beam has no fast modes
gauges:
  - {name: g2, x: 2.0}   # between the flap and the hulls
  - {name: g3, x: 3.0}
output:
  snapshot_every: 0.1
bodies:
  - name: hull1
    shape: polygon
    # six submerged straight segments, deck 0.2 m above the waterline (docs/catamaran.md)
    vertices: [[0.0, -0.492], [0.3, -0.432], [0.225, -0.1], [0.225, 0.2], [-0.225, 0.2], [-0.225, -0.1], [-0.3, -0.432]]
    nodes_per_segment: 9
    node_grading: 1.5                # nodes graded toward the hull vertices (docs/validation.md, check 2)
    mass: 237.3                      # kg
    inertia: 20.0                    # kg m^2 about the centre of mass
    center_of_mass: [-0.006, -0.304] # m: 6 mm outboard of the centre of buoyancy
    position: [3.575, 0.0]           # m
  - name: hull2
    shape: polygon
    vertices: [[0.0, -0.492], [0.3, -0.432], [0.225, -0.1], [0.225, 0.2], [-0.225, 0.2], [-0.225, -0.1], [-0.3, -0.432]]
    nodes_per_segment: 9
    node_grading: 1.5
    mass: 237.3
    inertia: 20.0
    center_of_mass: [0.006, -0.304]
    position: [5.425, 0.0]
beams:
  - name: beam
    from: hull1
    to: hull2
    from_point: [0.225, 0.2]   # m: the inner side of hull 1 at deck level
    to_point: [-0.225, 0.2]    # m: the inner side of hull 2
    links: 7
    link_mass: 0.9             # kg
    link_length: 0.2           # m (checked against the end points)
    stiffness: 67.71           # N m/rad
    damping: 0.1               # N m s
    rigid: true                # the rigid coupling of the seed's Fig. 11
