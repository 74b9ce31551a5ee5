# The seed's frequency sweep (its Figs. 7-10): the elastic catamaran of
# data/catamaran.yaml at the flap frequencies 0.6, 0.8, 1.0 and 1.2 Hz, wave height
# 50 mm (the flap stroke from Biesel), the flap stopped after 10 s, 20 s each.
#   nwt sweep data/catamaran_sweep.yaml            # -> runs/catamaran_frequency/
# docs/sweep.md: the file format, the manifest, a Slurm job array.
scenario: catamaran.yaml
name: catamaran_frequency
grid:
  wavemaker.frequency: [0.6, 0.8, 1.0, 1.2]   # Hz
set:
  time.end: 20.0                              # s
