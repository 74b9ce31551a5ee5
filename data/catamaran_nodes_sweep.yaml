# The seed's Fig. 12: the rigid catamaran with 5, 9 and 13 nodes on each of the six
# wetted segments of both hulls (the time step unchanged), at the Fig. 11 waves
# (0.6 Hz, 30 mm), with the nodes graded and the free surface refined at the hulls as in
# catamaran_rigid.yaml (node_grading 1.5, mesh.body_spacing 0.02 m).
# The seed finds the sway of the finest and the coarsest within
# 0.45 % (127 um); nwt_compare.py prints the largest differences.
#   nwt sweep data/catamaran_nodes_sweep.yaml      # -> runs/catamaran_nodes/
scenario: catamaran_rigid.yaml
name: catamaran_nodes
cases:   # both hulls together (a grid would also mix 5 on one hull with 13 on the other)
  - {bodies.0.nodes_per_segment: 5, bodies.1.nodes_per_segment: 5}
  - {bodies.0.nodes_per_segment: 9, bodies.1.nodes_per_segment: 9}
  - {bodies.0.nodes_per_segment: 13, bodies.1.nodes_per_segment: 13}
set:
  wavemaker.frequency: 0.6     # Hz
  wavemaker.wave_height: 0.03  # m
  time.end: 20.0               # s
