# A freely floating box (beam 0.4 m, draft 0.1 m) in flap-generated waves of
# 1 Hz and 20 mm, with an absorbing beach behind it.
name: floating_box
tank:
  length: 8.0
  depth: 1.0
wavemaker:
  type: flap
  absorption: zone   # no active absorption (the default with bodies is active; docs/waves.md)
  hinge_height: 0.0
  frequency: 1.0
  amplitude: 0
  wave_height: 0.02
  ramp: 2.0
  stop: .inf
beach:
  enabled: true
  length: 3.0
mesh:
  free_surface_spacing: 0.06
  wall_spacing: 0.1
  bottom_spacing: 0.25
time:
  dt: 0.02
  end: 10.0
  integrator: abm4
gauges:
  - {name: g2, x: 2.0}
bodies:
  - name: box
    shape: polygon
    vertices: [[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.2, 0.1]]   # m, body frame at the waterline centre
    nodes_per_segment: 9
    mass: 40.0             # kg/m = rho B D: floats at draft 0.1 m
    inertia: 0.6667        # kg m^2/m
    center_of_mass: [0, 0]
    position: [4.0, 0.0]
