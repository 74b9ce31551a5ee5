#!/bin/bash
# Builds HOS-NWT (https://github.com/LHEEA/HOS-NWT) for the peer case of
# shared/notes/peers.md: n1 = 257 modes (or $2), M = 3, 2D (n2 = 1).
#   apps/bench/peers/hos_nwt_build.sh HOS_NWT_CHECKOUT [N1]
# needs: apt-get install -y gfortran libfftw3-dev liblapack-dev
# Writes HOS_NWT_CHECKOUT/bin/HOS-NWT. It edits the checkout in two places:
#   - sources/variabledef/common_vars.f90: n1;
#   - sources/main/dealiasing.f90: MOD(order-1, p2-1) becomes MOD(order-1, MAX(1, p2-1)),
#     and the same for p1. gfortran 12 rejects MOD with a divisor that is a constant 0,
#     which p2 - 1 is in 2D; each such MOD sits behind a test of p2 /= 1 (or p1 /= 1), so
#     the program computes the same.
# The flags are the makefile's gfortran flags with -march=native for -march=corei7.
# Measured in session 15 with the sources of commit 1d278f49 (docs/benchmarks.md).
set -euo pipefail
src=$(cd "$1" && pwd)
n1=${2:-257}
cd "$src"
sed -i "s/^INTEGER, PARAMETER :: n1 = .*/INTEGER, PARAMETER :: n1 = $n1/" sources/variabledef/common_vars.f90
sed -i 's/MOD(order-1,p2-1)/MOD(order-1,MAX(1,p2-1))/g; s/MOD(order-1,p1-1)/MOD(order-1,MAX(1,p1-1))/g' \
  sources/main/dealiasing.f90
mkdir -p obj bin
flags="-O3 -march=native -funroll-loops -fno-protect-parens -ffast-math -J obj -I obj -I/usr/include"
todo=$(ls sources/variabledef/*.f90 sources/wave/*.f90 sources/fourier/*.f90 sources/timeintegration/*.f90 \
  sources/IO/*.f90 sources/main/*.f90 | grep -v 'HOS-NWT.f90$')
# The modules in dependency order without makedepf90: compile what compiles, again.
for pass in $(seq 1 12); do
  left=""
  for f in $todo; do
    gfortran $flags -c "$f" -o "obj/$(basename "$f" .f90).o" 2> "obj/$(basename "$f").log" || left="$left $f"
  done
  todo=$left
  [ -z "$todo" ] && break
done
if [ -n "$todo" ]; then
  for f in $todo; do echo "hos_nwt_build: $f does not compile:"; head -20 "obj/$(basename "$f").log"; done
  exit 1
fi
gfortran $flags -o bin/HOS-NWT sources/main/HOS-NWT.f90 obj/*.o -lfftw3 -llapack -lblas
echo "$src/bin/HOS-NWT"
