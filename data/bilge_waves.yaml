# The rounded-bilge section of data/bilge_roll_decay.yaml (beam 0.4 m, draft 0.2 m:
# beam/draft 2; bilge radius 0.05 m), free in sway, heave and roll on a soft sway spring
# through G, in regular waves of 1 % steepness (H = lambda / 100) at its natural roll
# frequency, 0.845 Hz (that file's free decay), 60 s. A generating-absorbing zone in front
# of the flap takes the waves the section reflects, a beach behind it those it transmits.
# Around the resonance (docs/validation.md, "The waterline under large motions"):
#   nwt run data/bilge_waves.yaml --set wavemaker.frequency=0.76 --set wavemaker.wave_height=0.02656
#   nwt run data/bilge_waves.yaml --set wavemaker.frequency=0.93 --set wavemaker.wave_height=0.01802
name: bilge_waves
tank:
  length: 12.0         # m: zone 1-3.2 m, the section at 6 m, beach 8.5-12 m
  depth: 1.0           # m
wavemaker:
  type: flap
  hinge_height: 0.0
  frequency: 0.845     # Hz: the section's roll frequency (lambda = 2.173 m, kh = 2.89)
  amplitude: 0
  wave_height: 0.02173 # m: H / lambda = 0.01
  ramp: 5.0            # s
  stop: .inf
  absorption: zone    # the zone alone, as its validated figures were measured (docs/validation.md)
beach:
  enabled: true
  length: 3.5          # m: 1.6 wavelengths
absorber:
  start: 1.0           # m
  length: 2.2          # m: one wavelength
  strength: 1.0        # as measured (the default is 0.3 since issue 31's absorption)
mesh:
  free_surface_spacing: 0.07   # m (31 nodes per wavelength)
  body_spacing: 0.02           # m at the waterlines, like the hull's waterline elements
  body_transition: 0.5         # m
  wall_spacing: 0.1            # m
  bottom_spacing: 0.3          # m
  regrid_every: 5              # steps: check the spacing every 0.05 s, and
  regrid_ratio: 1.5            # regrid a segment whose spacing drifted by 1.5 (docs/validation.md, "Regridding")
time:
  dt: 0.01             # s: omega_N dt = 0.39 for the 0.02 m waterline spacing (ABM4 limit 0.8), c dt / dx = 0.92
  end: 60.0            # s
  integrator: abm4
gauges:
  - {name: g06, x: 0.6}   # m: the incident wave, between the flap and the zone
  - {name: g45, x: 4.5}   # m: in front of the section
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
    mooring: {stiffness: 20.0, damping: 10.0, point: [0.0, -0.1]}   # N/m, N s/m: a soft sway spring through G (period 16 s)
