# data/catamaran_sweep.yaml with the hulls' viscous roll damping (data/catamaran_ikeda.yaml):
# the flap at 0.6, 0.8, 1.0 and 1.2 Hz, 50 mm, stopped after 10 s, 20 s each.
#   nwt sweep data/catamaran_ikeda_sweep.yaml      # -> runs/catamaran_ikeda_frequency/
# docs/catamaran.md, "Viscous roll damping": the change against data/catamaran_sweep.yaml.
# docs/sweep.md: the file format, the manifest, a Slurm job array.
scenario: catamaran_ikeda.yaml
name: catamaran_ikeda_frequency
grid:
  wavemaker.frequency: [0.6, 0.8, 1.0, 1.2]   # Hz
set:
  time.end: 20.0                              # s
