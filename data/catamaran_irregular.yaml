# The seed's elastic catamaran of data/catamaran.yaml in an irregular beam sea
# (issue 15): JONSWAP Hs = 50 mm, Tp = 1.4 s (model scale; kp Hs / 2 = 0.05,
# lambda_p = 2.97 m), 650 components from 0.5 fp to 2 fp (95% of m0, Hm0 = 0.975 Hs;
# 11.8 free-surface nodes per wavelength at f_max; the sea repeats after 607 s),
# seed 1, for 600 s, with a 3 m beach behind the hulls (the seed's tank has a
# reflecting wall), a generating-absorbing zone from 1 m to 4 m in front of the flap
# (absorber.*: without it the waves the hulls reflect bounce off the flap, Hm0 at
# x = 2 m grew to 2.7 hs by 40 s and the water reached the deck at 46.7 s), and soft
# moorings against the wave-drift force (bodies.N.mooring). The hulls sit 2.5 m further
# from the flap than in data/catamaran.yaml, behind the zone. docs/waves.md.
#   nwt run data/catamaran_irregular.yaml
#   nwt sweep data/catamaran_seeds_sweep.yaml      # seeds 1 to 4
name: catamaran_irregular
tank:
  length: 12.0         # m: zone 1-4 m, hulls 5.85-8.225 m, beach 9-12 m
  depth: 1.0           # m
wavemaker:
  type: flap
  absorption: zone     # the absorbing zone alone (the default with a zone and bodies is both; docs/waves.md)
  hinge_height: 0.0    # m
  frequency: 0.7142857142857143  # Hz = 1 / tp: the beach's damping scale
  amplitude: 0         # m (regular signal only)
  wave_height: 0       # m (regular signal only)
  ramp: 5.0            # s (3.6 peak periods)
  stop: .inf           # s
  signal: irregular
  spectrum: jonswap
  hs: 0.05             # m
  tp: 1.4              # s
  gamma: 3.3
  components: 650      # 1 / df = 607 s > time.end: no repetition
  f_min: 0.35714285714285715  # Hz = 0.5 / tp
  f_max: 1.4285714285714286   # Hz = 2 / tp (lambda = 0.77 m); 3 / tp needs a 0.035 m spacing
  seed: 1
  random_amplitudes: false
beach:
  enabled: true
  length: 3.0          # m: from x = 9 m (the hulls end at 8.225 m) to the far wall
  strength: 1.0
absorber:              # generating-absorbing zone (docs/waves.md): relaxes the surface towards the
  start: 1.0           # m   paddle's linear wave, so the hulls' reflection is absorbed, not re-reflected
  length: 3.0          # m   one peak wavelength (2.97 m)
  strength: 1.0        # -   the strength of these cases (the default was 1 until 2026-12, now 0.3)
mesh:
  free_surface_spacing: 0.065  # m (24 nodes per wavelength at 1 Hz)
  body_spacing: 0.02           # m at the hulls' waterlines, like their waterline elements (docs/validation.md, check 2)
  body_transition: 0.5         # m over which it grows to free_surface_spacing
  wall_spacing: 0.1            # m
  bottom_spacing: 0.3          # m
  regrid_every: 2              # steps: check the spacing every 0.01 s, and
  regrid_ratio: 1.5            # regrid a free-surface segment whose spacing drifted by 1.5 (docs/validation.md, "Regridding")
time:
  dt: 0.005            # s: c dt / dx = 0.53 at the 0.02 m waterline spacing (at the seed's 0.01 s, 1.06, the
                       # weather waterline of hull 1 tangled at 158 s; at 0.005 s the run passed 180 s, docs/waves.md)
  end: 600.0           # s
  integrator: abm4     # 2 BEM solves a step (the seed's scheme)
  structure_substeps: 3  # RK4 sub-steps of the beam: its 40 Hz mode has w dt = 1.26, beyond ABM4's limit of about 0.84
gauges:
  - {name: g1, x: 0.8}   # the incident wave, between the flap and the zone (the transfer functions' reference)
  - {name: g5, x: 5.0}   # between the zone and the hulls (incident and reflected)
output:
  snapshot_every: 1.0  # s
  output_every: 0.05   # s (CSV rows at 20 Hz; paddle.csv every step)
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
    position: [6.075, 0.0]           # m
    mooring:                         # soft horizontal line at the waterline (docs/scenario.md): it holds the
      stiffness: 20.0                # N/m   model against the wave-drift force, which pushes the free catamaran
      damping: 15.0                  # N s/m 0.6 m down-wave in 44 s (into the beach); sway period 2 pi sqrt(m / 2k) = 31 s
  - name: hull2
    shape: polygon
    vertices: [[0.0, -0.492], [0.3, -0.432], [0.225, -0.1], [0.225, 0.2], [-0.225, 0.2], [-0.225, -0.1], [-0.3, -0.432]]
    nodes_per_segment: 9
    node_grading: 1.5
    mass: 237.3
    inertia: 20.0
    center_of_mass: [0.006, -0.304]
    position: [7.925, 0.0]
    mooring: {stiffness: 20.0, damping: 15.0}   # N/m, N s/m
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
    rigid: false
