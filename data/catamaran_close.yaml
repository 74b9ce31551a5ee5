# The seed's elastic catamaran (data/catamaran.yaml) with the hulls CLOSER together and
# the beam RAISED: centre lines 1.2 m apart instead of 1.85 m, the beam's ends 0.1 m
# outboard of each centre line and 0.3 m above the still waterline (0.1 m above the
# decks). Everything else, the hull section included, is data/catamaran.yaml's, so a
# single hull's roll (0.47 Hz) and the rigid heave (0.56 Hz) are unchanged.
# Why: the seed gives neither the spacing nor the beam's height, and this is the best
# match to its roll phases (check 1) in a map over both (docs/validation.md, "Session
# 6"): phi7 - phi1 = +43, -169, +142, -4 deg at 0.6, 0.8, 1.0, 1.2 Hz (the seed: in
# phase, counter-phase, counter-phase, in phase), against +89, -42, -20, -23 deg with
# data/catamaran.yaml (nwt_phase.py --trend 3). Its cost: the beam no longer
# balances the 6 mm offset of the centres of mass; the hulls float heeled apart by
# 2.24 deg (nwt statics data/catamaran_close.yaml), where the run starts at rest
# (initial.statics; from the upright pose they heeled 0 to 4.8 deg and back every 7.6 s).
# With statics: +55, -177, +141, -12 deg (docs/validation.md, "Session 7").
#   nwt sweep data/catamaran_close_sweep.yaml     # the four frequencies
name: catamaran_close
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
  integrator: abm4     # 2 BEM solves a step (the seed's scheme)
  structure_substeps: 3  # RK4 sub-steps of the beam: its 40 Hz mode has w dt = 2.5, beyond ABM4's limit (w dt / 3 = 0.84)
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
    position: [4.775, 0.0]           # m: 1.2 m from hull 1 (data/catamaran.yaml: 1.85 m)
beams:
  - name: beam
    from: hull1
    to: hull2
    from_point: [-0.1, 0.3]    # m: 0.1 m outboard of hull 1's centre line, 0.1 m above its deck
    to_point: [0.1, 0.3]       # m: the same on hull 2 (the ends are 1.4 m apart)
    links: 7
    link_mass: 0.9             # kg
    link_length: 0.2           # m (checked against the end points)
    stiffness: 67.71           # N m/rad
    damping: 0.1               # N m s
    rigid: false
