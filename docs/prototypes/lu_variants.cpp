// The dense LU variants tried for issue 17 (session 15; docs/benchmarks.md), not built:
// Eigen's PartialPivLU in double (the benchmarks' unit), in float with iterative
// refinement in double, and, with -DNWT_OPENBLAS, OpenBLAS's dgetrf. Each time is the
// minimum over repetitions of a random, diagonally shifted n x n matrix.
//   g++ -O2 -march=native -DNDEBUG -I/usr/include/eigen3 lu_variants.cpp -o lu && ./lu
//   g++ -O2 -march=native -DNDEBUG -fopenmp -I/usr/include/eigen3 lu_variants.cpp -o lu \
//     && OMP_NUM_THREADS=2 ./lu                    # Eigen's LU on two threads
//   apt-get install libopenblas-dev; g++ ... -DNWT_OPENBLAS lu_variants.cpp -lopenblas
//   (installing OpenBLAS switches the system's liblapack.so.3, which Simbody uses:
//    remove it again after the measurement)
#include <Eigen/Dense>

#include <chrono>
#include <cstdio>
#include <vector>

#ifdef NWT_OPENBLAS
extern "C" void dgetrf_(const int*, const int*, double*, const int*, int*, int*);
extern "C" void openblas_set_num_threads(int);
#endif

template <class F>
double minMs(F f, int reps) {
  double best = 1e9;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return 1e3 * best;
}

int main() {
#ifdef NWT_OPENBLAS
  openblas_set_num_threads(1);
#endif
  for (int n : {293, 600, 1000}) {
    const int reps = n > 600 ? 50 : 300;
    Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
    A.diagonal().array() += 2.0;
    Eigen::MatrixXf Af(n, n);
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(n);
    Eigen::PartialPivLU<Eigen::MatrixXf> luf(n);
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 4);
    Eigen::MatrixXd X(n, 4), R(n, 4);
    const double td = minMs([&] { lu.compute(A); }, reps);
    const double tf = minMs([&] { Af = A.cast<float>(); luf.compute(Af); }, reps);
    // Refinement X += LU_f^-1 (B - A X): the relative residual after each step.
    X = luf.solve(B.cast<float>()).cast<double>();
    std::printf("n = %d: float LU + refinement, residuals", n);
    for (int k = 0; k < 4; ++k) {
      R = B;
      R.noalias() -= A * X;
      std::printf(" %.1e", R.norm() / B.norm());
      X += luf.solve(R.cast<float>()).cast<double>();
    }
    std::printf("\n  LU double %.3f ms, float (with the cast) %.3f ms\n", td, tf);
#ifdef NWT_OPENBLAS
    Eigen::MatrixXd W(n, n);
    std::vector<int> ipiv(n);
    int info = 0;
    const double tb = minMs([&] { W = A; dgetrf_(&n, &n, W.data(), &n, ipiv.data(), &info); }, reps);
    std::printf("  OpenBLAS dgetrf (with the copy) %.3f ms\n", tb);
#endif
  }
}
