# The seed's Fig. 11: the elastic catamaran against the same catamaran with a rigid
# coupling (every beam joint welded, beams.0.rigid), at 0.6 Hz with the wave height
# reduced to 30 mm (0.6 Hz is close to the rigid catamaran's heave frequency).
#   nwt sweep data/catamaran_rigid_sweep.yaml      # -> runs/catamaran_rigid_elastic/
scenario: catamaran.yaml
name: catamaran_rigid_elastic
grid:
  beams.0.rigid: [false, true]
set:
  wavemaker.frequency: 0.6     # Hz
  wavemaker.wave_height: 0.03  # m
  time.end: 20.0               # s
