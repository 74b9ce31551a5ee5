# Roll free decay of one hull of the seed's catamaran with its viscous roll damping from the
# section (bodies.0.damping.roll: ikeda; docs/validation.md, "Decay tests and viscous roll damping"): the
# hull of data/seed_hull_roll.yaml (docs/catamaran.md), released 10 deg beyond its 3.77 deg
# rest heel, so that the quadratic eddy term shows. Its sharp chines make it Ikeda's (1993)
# barge at the chines (0.6 m apart, 0.432 m deep, G 0.304 m below the waterline): C_R 0.6657,
# B2 11.59 N m s^2/rad^2; Kato's friction adds B1 0.154 N m s/rad and B2 0.091. The decay's fit
# (docs/validation.md: zeta 0.0218 at the mean amplitude, 0.0093 without the damping):
#   nwt run data/seed_hull_roll_ikeda.yaml && nwt analyze runs/seed_hull_roll_ikeda --decay roll
# and the same without the damping (the radiation part alone):
#   nwt run data/seed_hull_roll.yaml --set bodies.0.initial.droll=0.174533 --out runs/seed_hull_roll_10deg
name: seed_hull_roll_ikeda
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
    initial: {droll: 0.174533}     # rad: released 10 deg beyond it
    motion: {type: free}
    damping:
      roll: ikeda                  # Ikeda's eddy making (barge: sharp chines) and Kato's friction about G
output:
  snapshot_every: 0.5
