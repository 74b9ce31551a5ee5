# The irregular catamaran of data/catamaran_irregular.yaml over four seeds of the
# random phases (the same JONSWAP sea, Hs = 50 mm, Tp = 1.4 s, four realisations),
# 600 s each: statistics over seeds rather than one record (docs/waves.md).
#   nwt sweep data/catamaran_seeds_sweep.yaml      # -> runs/catamaran_seeds/
scenario: catamaran_irregular.yaml
name: catamaran_seeds
grid:
  wavemaker.seed: [1, 2, 3, 4]
