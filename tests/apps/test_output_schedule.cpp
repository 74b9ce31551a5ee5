// The output times apart from the step (nwt/output/output_schedule.h): which intervals
// are whole steps, the rows interpolated at k * every (cubics exactly, a smooth signal
// at fourth order in dt), a checkpoint's state continued bit for bit, and snapshots at
// the nearest steps.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "nwt/bem/error.h"
#include "nwt/output/output_schedule.h"

using nwt::app::isWholeSteps;
using nwt::app::RowSampler;
using nwt::app::SnapshotSchedule;
using Rows = std::vector<std::pair<double, std::vector<double>>>;

namespace {
double cubic(double t) { return 1.0 + 2.0 * t - t * t + 0.5 * t * t * t; }

/// Steps of `dt` from 0 to `end` with rows (cubic(t), sin(w t)), all rows out.
Rows sample(double every, double dt, double end, double w) {
  RowSampler r(every, dt);
  Rows out;
  const long n = std::lround(end / dt);
  for (long i = 0; i <= n; ++i) {
    const double t = i * dt;
    r.offer(t, {cubic(t), std::sin(w * t)}, out);
  }
  r.flush(out);
  return out;
}
}  // namespace

TEST(OutputSchedule, WholeSteps) {
  EXPECT_TRUE(isWholeSteps(0.05, 0.005));
  EXPECT_TRUE(isWholeSteps(0.5, 0.5 / 17));
  EXPECT_TRUE(isWholeSteps(0.01, 0.01));
  EXPECT_FALSE(isWholeSteps(0.05, 0.0174));
  EXPECT_FALSE(isWholeSteps(0.5, 0.04));   // 12.5 steps
  EXPECT_FALSE(isWholeSteps(0.005, 0.01));  // shorter than a step
}

// Every output time once, in order, up to the last step; a cubic exactly (to round-off):
// the Lagrange cubic through four steps reproduces it, at the ends (one-sided) too.
TEST(OutputSchedule, RowsAtTheOutputTimesReproduceACubic) {
  const double dt = 0.0174, every = 0.05, end = 3.0;
  const Rows out = sample(every, dt, end, 1.0);
  const long last = std::lround(end / dt);  // 172 steps: t = 2.9928 s
  ASSERT_EQ(out.size(), static_cast<size_t>(std::floor(last * dt / every)) + 1);
  for (size_t k = 0; k < out.size(); ++k) {
    EXPECT_EQ(out[k].first, k * every);
    EXPECT_NEAR(out[k].second[0], cubic(k * every), 1e-13) << "t = " << out[k].first;
  }
  EXPECT_EQ(out[0].second[0], cubic(0.0));  // at a step: that step's row as it is
}

// A wave sampled between steps: the error is within the Lagrange cubic's bound
// max|f''''| / 24 max|prod (T - t_i)| <= (w dt)^4 / 24 (one-sided at the ends; 9/384
// (w dt)^4 at mid-interval in the run): 1.04e-5 of the amplitude at dt = T/50; and it
// falls at fourth order (a ratio near 16 when dt halves; more than 12 required).
TEST(OutputSchedule, InterpolationIsFourthOrder) {
  const double w = 2.0 * M_PI;  // 1 Hz
  auto worst = [&](double dt) {
    double e = 0.0;
    for (const auto& [t, v] : sample(0.013, dt, 4.0, w)) e = std::max(e, std::abs(v[1] - std::sin(w * t)));
    return e;
  };
  const double e1 = worst(0.02), e2 = worst(0.01);
  EXPECT_LT(e1, std::pow(w * 0.02, 4) / 24.0);
  EXPECT_GT(e1 / e2, 12.0) << e1 << " " << e2;
}

// A checkpoint in the middle (save, then restore into a fresh sampler): the rows after
// it are those of the uninterrupted run, bit for bit.
TEST(OutputSchedule, RestoredSamplerContinuesBitForBit) {
  const double dt = 0.0174, every = 0.05;
  RowSampler a(every, dt), b(every, dt);
  Rows outA, outB, skip;
  for (int i = 0; i <= 100; ++i) {
    a.offer(i * dt, {cubic(i * dt), std::sin(3.0 * i * dt)}, outA);
    if (i <= 57) b.offer(i * dt, {cubic(i * dt), std::sin(3.0 * i * dt)}, skip);
    if (i == 57) {
      RowSampler c(every, dt);
      c.restore(b.save());
      b = c;
      outB = outA;  // the rows written before the checkpoint
    }
    if (i > 57) b.offer(i * dt, {cubic(i * dt), std::sin(3.0 * i * dt)}, outB);
  }
  ASSERT_EQ(outA.size(), outB.size());
  for (size_t k = 0; k < outA.size(); ++k) EXPECT_EQ(outA[k].second, outB[k].second) << k;
  RowSampler d(every, dt);
  EXPECT_THROW(d.restore({1.0, 5.0, 2.0}), nwt::InputError);
}

// Snapshots every 0.5 s at dt = 0.03 s (16.7 steps): at the steps nearest 0.5 k, within
// half a step, one a step; every 0.01 s (a third of a step): one each step.
TEST(OutputSchedule, SnapshotsAtTheNearestSteps) {
  SnapshotSchedule s(0.5, 0.03);
  std::vector<int> steps;
  for (int i = 0; i <= 100; ++i)
    if (s.due(i * 0.03)) steps.push_back(i);
  EXPECT_EQ(steps, (std::vector<int>{0, 17, 33, 50, 67, 83, 100}));
  for (size_t k = 0; k < steps.size(); ++k) EXPECT_LE(std::abs(steps[k] * 0.03 - 0.5 * k), 0.015);
  SnapshotSchedule f(0.01, 0.03);
  int n = 0;
  for (int i = 0; i <= 10; ++i) n += f.due(i * 0.03);
  EXPECT_EQ(n, 11);
}
