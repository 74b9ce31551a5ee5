# A flap wave tank: the peer benchmark case of shared/notes/peers.md.
# 15 m x 1 m tank, bottom-hinged flap, 0.9 Hz (kh = 3.27, lambda = 1.92 m),
# linear wave height 10 mm, reflecting far wall, gauge 3 m from the flap.
name: flap_tank
tank:
  length: 15.0        # m
  depth: 1.0          # m
wavemaker:
  type: flap
  hinge_height: 0.0   # m above the bottom
  frequency: 0.9      # Hz
  amplitude: 0        # m (0: derived from wave_height by Biesel)
  wave_height: 0.010  # m, linear target height
  ramp: 3.3           # s (about 3 periods)
  stop: .inf          # s
mesh:
  free_surface_spacing: 0.08  # m (24 nodes per wavelength)
  wall_spacing: 0.1           # m
  bottom_spacing: 0.3         # m
time:
  dt: auto            # s: 0.0302 (37 steps per period), the phase error 1e-4 rad a period at 0.9 Hz
                      # (docs/scenario.md); H at 3 m -0.08 % as with RK4 at 0.025 s, 4 times faster
  end: 20.0           # s
  integrator: abm4    # 2 BEM solves a step (tests that check RK4 pin --set time.integrator=rk4 --set time.dt=0.025)
gauges:
  - {name: g3, x: 3.0}
  - {name: g6, x: 6.0}
output:
  snapshot_every: 0.5 # s
