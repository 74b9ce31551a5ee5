# A breaking wave packet of the kind of Rapp & Melville (1990, "Laboratory measurements
# of deep-water breaking waves", Phil. Trans. R. Soc. Lond. A 331, 735-800): 32
# components of equal amplitude over 0.56-1.20 Hz (centre frequency f_c = 0.88 Hz,
# bandwidth 0.73 f_c), phased to focus at x = 6 m, t = 15 s (linear), in 0.6 m of water
# (their channel's depth). The linear steepness S = sum a_n k_n = 3.412 crest [-]:
# crest 0.0879 m is S = 0.30. Gauges before (2 m) and after (10 m) the break give the
# energy flux it lost (docs/validation.md, "Breaking crests").
#   nwt run data/rapp_melville_group.yaml
#   nwt run data/rapp_melville_group.yaml --set wavemaker.crest=0.0586   # S = 0.20
# The nodes crowd at a breaking crest's front face until two cross: the free surface is
# regridded where its spacing drifted by more than 1.3 (mesh.regrid_*).
name: rapp_melville_group
tank:
  length: 15.0        # m
  depth: 0.6          # m
wavemaker:
  type: flap
  hinge_height: 0.0   # m above the bottom
  frequency: 0.88     # Hz = f_c: the beach's damping scale
  amplitude: 0        # m (regular signal only)
  wave_height: 0      # m (regular signal only)
  ramp: 3.0           # s
  stop: .inf          # s
  signal: focused
  spectrum: file
  spectrum_file: rapp_melville_spectrum.csv
  tp: 1.1363636363636365  # s = 1 / f_c
  components: 32
  f_min: 0.56         # Hz
  f_max: 1.20         # Hz
  focus_x: 6.0        # m
  focus_t: 15.0       # s
  crest: 0.0879       # m, linear crest amplitude (S = 0.30)
waves:
  breaking: model
beach:
  enabled: true
  length: 4.0         # m
  strength: 1.0
mesh:
  free_surface_spacing: 0.04  # m
  wall_spacing: 0.06          # m
  bottom_spacing: 0.2         # m
  regrid_every: 1             # steps
  regrid_ratio: 1.3
time:
  dt: 0.0125          # s
  end: 26.0           # s
  integrator: rk4
gauges:
  - {name: up, x: 2.0}
  - {name: x500, x: 5.0}
  - {name: x600, x: 6.0}
  - {name: x700, x: 7.0}
  - {name: down, x: 10.0}
output:
  snapshot_every: 0.5 # s
