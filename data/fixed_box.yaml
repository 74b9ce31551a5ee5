# A box section (beam 0.4 m, draft 0.1 m) held fixed in regular waves of 1 Hz and 20 mm
# from a flap, 12 m away, with a beach behind it: the model test for exciting forces
# (issue 31). Its first-harmonic sway force must not depend on how the paddle side absorbs
# the box's reflection: the absorbing zone of the defaults (absorber: {}: from one depth,
# 3 wavelengths long, strength 0.3), twice as long, active absorption at the paddle, or
# both (docs/validation.md, "Absorption at the paddle"). Three gauges between the zone and
# the box split the wave into the incident one and the box's reflection (summary.json
# incident_wave, Mansard & Funke).
#   nwt run data/fixed_box.yaml                                      # the zone
#   nwt run data/fixed_box.yaml --set absorber.length=9.36           # twice as long
#   nwt run data/fixed_box.yaml --set wavemaker.absorption=both      # with active absorption
name: fixed_box
tank:
  length: 17.0        # m: zone up to 5.68 m (9.36 m doubled), box at 12 m, beach 14-17 m
  depth: 1.0          # m
wavemaker:
  type: flap
  absorption: zone    # the zone alone
  hinge_height: 0.0   # m
  frequency: 1.0      # Hz
  amplitude: 0        # m (from wave_height)
  wave_height: 0.02   # m
  ramp: 2.0           # s
  stop: .inf          # s
beach:
  enabled: true
  length: 3.0         # m
absorber: {}          # the defaults: start 1 m (tank.depth), length 4.68 m (3 wavelengths), strength 0.3
mesh:
  free_surface_spacing: 0.06   # m
  wall_spacing: 0.1            # m
  bottom_spacing: 0.25         # m
time:
  dt: 0.02            # s
  end: 60.0           # s
  integrator: abm4
gauges:
  - {name: a, x: 10.6}     # m: between the zone (up to 10.36 m when doubled) and the box (from 11.8 m)
  - {name: b, x: 10.756}   # L/10 from a
  - {name: c, x: 10.99}    # L/4 from a (Mansard & Funke's spacings)
output:
  snapshot_every: 0
  plots: false
bodies:
  - name: box
    shape: polygon
    vertices: [[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.2, 0.1]]   # m, body frame at the waterline centre
    nodes_per_segment: 9
    mass: 40.0             # kg/m (not used: the box is held fixed)
    inertia: 0.6667        # kg m^2/m
    center_of_mass: [0, 0]
    position: [12.0, 0.0]
    motion: {type: fixed}
