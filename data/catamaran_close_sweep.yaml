# The seed's frequency sweep (its Figs. 7-10) on data/catamaran_close.yaml, the variant
# with the hulls 1.2 m apart and the beam 0.3 m above the waterline that comes closest
# to the seed's roll phases (docs/validation.md, check 1, "Session 6"). 19 s each: before
# statics, at 0.8 Hz and dt = 0.01 s the free-surface nodes beside hull 2 crossed at
# 19.45 s, after every phase window. Started from its equilibrium the layout now runs
# 35.4 s at 0.8 Hz before they cross (docs/validation.md, "Regridding and long runs").
#   nwt sweep data/catamaran_close_sweep.yaml      # -> runs/catamaran_close_frequency/
#   apps/plots/nwt_phase.py runs/catamaran_close_frequency/00*/ --frequency 0.6 0.8 1.0 1.2 --trend 3
scenario: catamaran_close.yaml
name: catamaran_close_frequency
grid:
  wavemaker.frequency: [0.6, 0.8, 1.0, 1.2]   # Hz
set:
  time.end: 19.0                              # s
