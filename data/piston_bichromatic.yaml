# Second-order generation (issue 15, check 4): a bichromatic sea from a piston with the
# second-order stroke correction of Schaffer (1996) (wavemaker.order: 2; docs/waves.md).
# 0.5 Hz + 0.8 Hz, 15 mm each, in 0.5 m of water: the case of
# tests/bem/test_second_order_validation.cpp (docs/validation.md), with fewer gauges.
# Set order: 1 to see the spurious free waves at 1.3 Hz and 0.3 Hz.
name: piston_bichromatic
tank:
  length: 16.5        # m
  depth: 0.5          # m
wavemaker:
  type: piston
  hinge_height: 0.0   # m (not used by a piston)
  frequency: 0.5      # Hz: the beach's damping scale
  amplitude: 0        # m (regular only)
  wave_height: 0      # m (regular only)
  ramp: 4.0           # s
  stop: .inf          # s
  signal: bichromatic
  frequencies: [0.5, 0.8]     # Hz
  amplitudes: [0.015, 0.015]  # m, linear wave amplitudes
  order: 2
beach:
  enabled: true
  length: 7.0         # m, from x = 9.5 m to the far wall
mesh:
  free_surface_spacing: 0.05  # m (18 nodes per 1.3 Hz wavelength)
  wall_spacing: 0.05          # m
  bottom_spacing: 0.25        # m
time:
  dt: 0.024           # s (32 steps per 1.3 Hz period)
  end: 44.0           # s
  integrator: abm4
gauges:
  - {name: g3, x: 3.0}
  - {name: g5, x: 5.0}
  - {name: g7, x: 7.0}
  - {name: g9, x: 9.0}
