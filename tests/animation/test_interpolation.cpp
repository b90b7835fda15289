// Scalar tracks against values computed by hand from the definitions in interpolation.hpp and
// track.hpp: constant, linear, ease (3t² − 2t³) and smooth (cubic Hermite with automatic clamped
// slopes), and the promises a smooth curve keeps: no overshoot between two keys, flat at extremes.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "glint/animation/track.hpp"

namespace glint {
namespace {

Track<double> two_keys(Interpolation how) {
  return {{1, 0.0, how}, {11, 10.0, how}};
}

TEST(Interpolation, NamesRoundTrip) {
  for (Interpolation i :
       {Interpolation::Constant, Interpolation::Linear, Interpolation::Smooth, Interpolation::Ease})
    EXPECT_EQ(parse_interpolation(to_string(i)), i);
  EXPECT_FALSE(parse_interpolation("bezier"));
}

TEST(Track, WithoutKeysKeepsTheStaticValue) {
  EXPECT_EQ(evaluate_scalar({}, 12.0, 0.75), 0.75);
}

TEST(Track, HoldsTheEndValuesOutsideItsKeys) {
  const Track<double> t = two_keys(Interpolation::Linear);
  EXPECT_EQ(evaluate_scalar(t, -5.0, 99.0), 0.0);
  EXPECT_EQ(evaluate_scalar(t, 1.0, 99.0), 0.0);
  EXPECT_EQ(evaluate_scalar(t, 11.0, 99.0), 10.0);
  EXPECT_EQ(evaluate_scalar(t, 400.0, 99.0), 10.0);
}

TEST(Track, ConstantHoldsUntilTheNextKey) {
  const Track<double> t = two_keys(Interpolation::Constant);
  EXPECT_EQ(evaluate_scalar(t, 10.99, 0), 0.0);
  EXPECT_EQ(evaluate_scalar(t, 11.0, 0), 10.0);
}

TEST(Track, LinearAtWholeAndFractionalFrames) {
  const Track<double> t = two_keys(Interpolation::Linear);
  EXPECT_DOUBLE_EQ(evaluate_scalar(t, 6.0, 0), 5.0);
  EXPECT_DOUBLE_EQ(evaluate_scalar(t, 3.5, 0), 2.5);
}

TEST(Track, EaseIsSmoothstep) {
  const Track<double> t = two_keys(Interpolation::Ease);
  EXPECT_DOUBLE_EQ(evaluate_scalar(t, 6.0, 0), 5.0);
  // t = 0.25: 3/16 − 2/64 = 0.15625.
  EXPECT_DOUBLE_EQ(evaluate_scalar(t, 3.5, 0), 1.5625);
  // Flat at both keys: a tenth of a frame moves by far less than a linear tenth (0.1).
  EXPECT_LT(evaluate_scalar(t, 1.1, 0), 0.01);
  EXPECT_GT(evaluate_scalar(t, 10.9, 0), 9.99);
}

TEST(Track, SmoothBetweenTwoKeysIsFlatAtBoth) {
  EXPECT_DOUBLE_EQ(evaluate_scalar(two_keys(Interpolation::Smooth), 3.5, 0), 1.5625);
}

TEST(Track, SmoothSlopeThroughAMonotoneKeyIsTheNeighboursChord) {
  // Keys 0, 10, 30 at frames 1, 11, 21: the slope at the middle key is the chord 30/20 = 1.5 per
  // frame (within 3 × the smaller side slope, 3). Segment 1 at t = ½ is the Hermite
  //   ½·0 + ⅛·0 + ½·10 − ⅛·(1.5·10) = 3.125.
  const Track<double> t = {{1, 0.0}, {11, 10.0}, {21, 30.0}};
  EXPECT_DOUBLE_EQ(evaluate_scalar(t, 6.0, 0), 3.125);
  // Segment 2 at t = ½: ½·10 + ⅛·15 + ½·30 − ⅛·0 = 21.875.
  EXPECT_DOUBLE_EQ(evaluate_scalar(t, 16.0, 0), 21.875);
  // The slope is continuous through the key: one-sided differences agree.
  const double h = 1e-4;
  const double left = (evaluate_scalar(t, 11.0, 0) - evaluate_scalar(t, 11.0 - h, 0)) / h;
  const double right = (evaluate_scalar(t, 11.0 + h, 0) - evaluate_scalar(t, 11.0, 0)) / h;
  EXPECT_NEAR(left, 1.5, 1e-3);
  EXPECT_NEAR(right, 1.5, 1e-3);
}

TEST(Track, SmoothIsFlatAtAnExtremumAndNeverPassesIt) {
  const Track<double> t = {{1, 0.0}, {11, 10.0}, {21, 0.0}};
  EXPECT_DOUBLE_EQ(evaluate_scalar(t, 6.0, 0), 5.0);
  for (double f = 1; f <= 21; f += 0.05)
    EXPECT_LE(evaluate_scalar(t, f, 0), 10.0) << f;
  EXPECT_NEAR(evaluate_scalar(t, 11.0 + 1e-3, 0), 10.0, 1e-5);
}

TEST(Track, SmoothClampsTheSlopeSoNoSegmentOvershoots) {
  // The chord slope at the middle key (5 per frame) is capped at 3 × 0.1: segment 1 stays in
  // [0, 1] although its neighbour climbs to 100.
  const Track<double> t = {{1, 0.0}, {11, 1.0}, {21, 100.0}};
  for (double f = 1; f <= 11; f += 0.01) {
    const double v = evaluate_scalar(t, f, 0);
    EXPECT_GE(v, -1e-12) << f;
    EXPECT_LE(v, 1.0 + 1e-12) << f;
  }
}

TEST(Track, SmoothStaysMonotoneBetweenEveryPairOfKeys) {
  // Random keys (fixed seed): every segment moves one way only, from its first value to its
  // second, whatever its neighbours do.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-5, 5);
  std::uniform_int_distribution<int> gap(1, 9);
  Track<double> t;
  int frame = 1;
  for (int i = 0; i < 40; ++i, frame += gap(random))
    t.push_back({frame, value(random)});
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double a = t[i].value, b = t[i + 1].value;
    double previous = a;
    for (int step = 1; step <= 100; ++step) {
      const double f = t[i].frame + (t[i + 1].frame - t[i].frame) * step / 100.0;
      const double v = evaluate_scalar(t, f, 0);
      EXPECT_GE(v, std::min(a, b) - 1e-9);
      EXPECT_LE(v, std::max(a, b) + 1e-9);
      EXPECT_GE((v - previous) * (b - a), -1e-9) << "segment " << i << " turns back";
      previous = v;
    }
  }
}

TEST(Track, EachKeyChoosesItsOwnSegment) {
  const Track<double> t = {
      {1, 0.0, Interpolation::Constant}, {11, 10.0, Interpolation::Linear}, {21, 20.0}};
  EXPECT_EQ(evaluate_scalar(t, 6.0, 0), 0.0);
  EXPECT_DOUBLE_EQ(evaluate_scalar(t, 16.0, 0), 15.0);
}

TEST(Track, AnglesTakeTheShorterWayRound) {
  const Track<double> t = {{1, 350.0, Interpolation::Linear}, {11, 10.0, Interpolation::Linear}};
  EXPECT_DOUBLE_EQ(evaluate_scalar(t, 3.5, 0, 360), 355.0);
  EXPECT_NEAR(std::remainder(evaluate_scalar(t, 6.0, 0, 360), 360.0), 0.0, 1e-9);
  // Not periodic: the long way.
  EXPECT_DOUBLE_EQ(evaluate_scalar(t, 6.0, 0), 180.0);
  const Track<double> across = {{1, -170.0, Interpolation::Linear}, {11, 170.0}};
  EXPECT_NEAR(std::abs(std::remainder(evaluate_scalar(across, 6.0, 0, 360), 360.0)), 180.0, 1e-9);
  EXPECT_DOUBLE_EQ(evaluate_scalar(across, 3.5, 0, 360), -175.0);
}

TEST(Track, SetKeyInsertsInOrderAndReplacesOnItsFrame) {
  Track<double> t;
  set_key(t, {10, 1.0});
  set_key(t, {2, 2.0});
  set_key(t, {30, 3.0});
  set_key(t, {10, 4.0, Interpolation::Linear});
  ASSERT_EQ(t.size(), 3u);
  EXPECT_TRUE(frames_increase(t));
  EXPECT_EQ(t[1].value, 4.0);
  EXPECT_EQ(t[1].interpolation, Interpolation::Linear);
}

TEST(Track, LocateFindsTheSegment) {
  const Track<double> t = {{1, 0.0}, {5, 1.0}, {9, 2.0}};
  const TrackPosition on_key = locate(t, 5.0);
  EXPECT_EQ(on_key.key, 1u);
  EXPECT_FALSE(on_key.between);
  const TrackPosition between = locate(t, 6.0);
  EXPECT_EQ(between.key, 1u);
  EXPECT_TRUE(between.between);
  EXPECT_DOUBLE_EQ(between.t, 0.25);
}

}  // namespace
}  // namespace glint
