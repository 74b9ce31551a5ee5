# Regular waves over a submerged trapezoidal bar: the Beji & Battjes (1993) bar at
# twice its size, as run at Delft Hydraulics by Luth, Klopman & Kitou (1994) and
# reported by Dingemans (1994, case A; 1997): 0.8 m of water, a 1:20 slope from
# x = 11.01 m up to a crest 0.2 m deep (x = 23.04-27.04 m), a 1:10 slope down to
# 0.8 m at x = 33.07 m; T = 2.857 s (2.02 s x sqrt 2, the experiment's, and the measured
# series' period by least squares and by zero crossings), H = 4 cm (kh = 0.67).
# The gauges are those of the measured series (docs/validation.md, "Waves over a bar").
# The shortest resolved wave, the free third harmonic on the crest (0.2 m deep),
# is 1.14 m long: 15 free-surface nodes per wavelength (20 for the third harmonic
# in 0.8 m).
name: bar_tank
tank:
  length: 54.0        # m
  depth: 0.8          # m (at the wavemaker, = the first point's)
  bottom: [[0, 0.8], [11.01, 0.8], [23.04, 0.2], [27.04, 0.2], [33.07, 0.8], [54.0, 0.8]]
wavemaker:
  type: piston
  hinge_height: 0.0   # m (unused by a piston)
  frequency: 0.35     # Hz (T = 2.857 s): the nominal 1 / (2.02 s x sqrt 2) = 0.35005 Hz; the measured series' least-squares
                      # frequency is 0.3498-0.3505 Hz at gauges 1-3, its zero up-crossing period 2.854 s (docs/validation.md, B3)
  amplitude: 0        # m (0: derived from wave_height)
  wave_height: 0.04   # m (linear, at the paddle's depth 0.8 m): the run's incident first harmonic at gauges 1-2
                      # is then 20.41 mm, the measured one 20.56 mm (both split from their reflection,
                      # nwt_harmonics.py --separate 3.04 9.44 --depth 0.8; docs/validation.md, B3)
  order: 2            # Schaeffer (1996) second-order generation: no spurious free second harmonic
  ramp: 5.7           # s (2 periods)
  stop: .inf          # s
beach:
  enabled: true
  length: 15.0        # m (2 wavelengths of the fundamental, 7.47 m)
  strength: 1.0
mesh:
  free_surface_spacing: 0.075  # m
  wall_spacing: 0.05           # m
  bottom_spacing: 0.15         # m
time:
  dt: 0.02857         # s (100 steps per period; Courant c dt / dx = 1.0)
  end: 70.0           # s: the window of the measured series, its last 4 periods (58.5-69.9 s)
  integrator: abm4
gauges:
  - {name: g1, x: 3.04}
  - {name: g2, x: 9.44}
  - {name: g3, x: 20.04}
  - {name: g4, x: 26.04}
  - {name: g5, x: 30.44}
  - {name: g6, x: 37.04}
output:
  snapshot_every: 0
  plots: false
