# Roll free decay of one hull of the seed's catamaran (seed section 3, Fig. 6),
# reconstructed in docs/catamaran.md: 237.3 kg/m, 20 kg m^2/m about the centre of
# mass, which lies 6 mm outboard (-x: this is the LEFT hull) of the centre of
# buoyancy and 0.304 m below the waterline. The offset heels the lone hull to
# 0.065755 rad (3.77 deg) at rest; it is released 2 deg (0.034907 rad) beyond that
# in still water, 1 m deep, with beaches at both ends tuned to its roll frequency.
# Measured (tests/coupling/test_seed_hull.cpp): 0.470 Hz (seed: about 0.47 Hz).
name: seed_hull_roll
tank:
  length: 16.0
  depth: 1.0
wavemaker:
  type: none
  hinge_height: 0.0
  frequency: 0.47     # Hz: the hull's roll frequency, tunes the beaches
  amplitude: 0
  wave_height: 0
  ramp: 0
  stop: .inf
beach:
  enabled: true
  length: 5.5         # m
  left_length: 5.5    # m
mesh:
  free_surface_spacing: 0.08
  wall_spacing: 0.16
  bottom_spacing: 0.32
time:
  dt: 0.02
  end: 20.0
  integrator: abm4
gauges:
  - {name: near, x: 7.0}
bodies:
  - name: hull
    shape: polygon
    # m, body frame at the centre of the still waterline, counter-clockwise:
    # keel, bottom chine, knuckle, deck edge, ... (six submerged segments)
    vertices: [[0.0, -0.492], [0.3, -0.432], [0.225, -0.1], [0.225, 0.2],
               [-0.225, 0.2], [-0.225, -0.1], [-0.3, -0.432]]
    nodes_per_segment: 9
    node_grading: 1.5                # nodes graded toward the hull vertices (docs/validation.md, check 2)
    mass: 237.3                    # kg/m (seed, per unit width)
    inertia: 20.0                  # kg m^2/m about the centre of mass (seed)
    center_of_mass: [-0.006, -0.304]
    position: [8.0, 0.0]           # m
    roll: 0.065755                 # rad: static equilibrium heel (G 6 mm off B)
    initial: {droll: 0.034907}     # rad: released 2 deg beyond it
    motion: {type: free}
output:
  snapshot_every: 0.5
