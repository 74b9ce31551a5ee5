# A box section (beam 0.4 m, draft 0.1 m, freeboard 0.1 m, 40 kg/m) on a roll rig:
# motion.dofs [roll], the axle through its centre of mass G, 0.02 m below the still
# water line (GM = 0.1033 m), sway and heave held. Released 0.03 rad from upright, it
# rolls at its natural period, set by the restoring m g GM and its inertia plus the
# added inertia about G (docs/validation.md, "Model tests": the added inertia from a
# forced roll about G, the same section with motion.type: roll). Beaches at both ends.
# The rig's moment and forces on the box: joints.csv box.rig.*.
#   nwt run data/rig_roll_decay.yaml
#   nwt run data/rig_roll_decay.yaml --set 'bodies.0.motion={type: roll, amplitude: 0.03, frequency: 1.0}'
name: rig_roll_decay
tank:
  length: 6.0         # m
  depth: 0.6          # m
wavemaker:
  type: none
  hinge_height: 0.0
  frequency: 1.0      # Hz: near the roll frequency, tunes the beaches
  amplitude: 0
  wave_height: 0
  ramp: 0
  stop: .inf
beach:
  enabled: true
  length: 2.0         # m
  left_length: 2.0    # m
mesh:
  free_surface_spacing: 0.04   # m: 38 nodes a wavelength at 1 Hz
  wall_spacing: 0.04
  bottom_spacing: 0.1
time:
  dt: 0.01            # s
  end: 10.0
  integrator: abm4
gauges:
  - {name: left, x: 2.3}
bodies:
  - name: box
    shape: polygon
    vertices: [[-0.2, -0.08], [0.2, -0.08], [0.2, 0.12], [-0.2, 0.12]]  # m: the body frame at G
    nodes_per_segment: 17
    node_grading: 1.5
    mass: 40.0               # kg/m = rho B T: floats at the 0.1 m draft
    inertia: 0.6667          # kg m^2/m about G: m (B^2 + H^2) / 12, a uniform 0.4 x 0.2 m section
    center_of_mass: [0, 0]
    position: [3.0, -0.02]   # m: G 0.02 m below the still water line, the bottom at -0.1 m
    motion: {type: free, dofs: [roll]}   # the axle at the centre of mass (motion.axis)
    initial: {droll: 0.03}   # rad
output:
  snapshot_every: 0
