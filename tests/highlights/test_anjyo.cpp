// The Anjyo & Hiramitsu operators against values worked out by hand in the frame N = z,
// du = x, dv = y, where H = (hx, hy, hz) reads off directly.

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/anjyo.hpp"

namespace glint {
namespace {

const glm::vec3 N(0, 0, 1);
const TangentFrame frame{{1, 0, 0}, {0, 1, 0}};

void expect_vec(const glm::vec3& got, const glm::vec3& want) {
  EXPECT_NEAR(got.x, want.x, 1e-6);
  EXPECT_NEAR(got.y, want.y, 1e-6);
  EXPECT_NEAR(got.z, want.z, 1e-6);
}

TEST(Anjyo, NoParametersLeaveHAlone) {
  const glm::vec3 h = glm::normalize(glm::vec3(0.1f, -0.2f, 1));
  expect_vec(anjyo_halfway(h, N, frame, {}), h);
}

TEST(Anjyo, TranslationShiftsTheHighlightCentre) {
  // H = normalize(0.3, 0, 1); α = −0.3 cancels x: H' = normalize(0.3/√1.09 − 0.3, 0, 1/√1.09).
  const glm::vec3 h = glm::normalize(glm::vec3(0.3f, 0, 1));
  AnjyoParams p;
  p.translate_u = -0.3f;
  const float k = 1 / std::sqrt(1.09f);
  expect_vec(anjyo_halfway(h, N, frame, p), glm::normalize(glm::vec3(0.3f * k - 0.3f, 0, k)));
  // Where N·H' peaks moved: H = N now gives a highlight edge, H = (0.3,0,1) the centre.
  p.translate_u = 0.3f;
  EXPECT_GT(glm::dot(N, anjyo_halfway(glm::normalize(glm::vec3(-0.3f, 0, 1)), N, frame, p)),
            0.999f);
}

TEST(Anjyo, DirectionalScalingShrinksTheTangentComponent) {
  // δu = 0.5: H − 0.5 (H·du) du halves x before normalising; δv untouched.
  const glm::vec3 h = glm::normalize(glm::vec3(0.2f, 0.2f, 1));
  AnjyoParams p;
  p.scale_u = 0.5f;
  expect_vec(anjyo_halfway(h, N, frame, p), glm::normalize(glm::vec3(0.1f, 0.2f, 1)));
  // δ > 0 grows the highlight along du: a point further out along x still passes 0.99.
  const glm::vec3 far = glm::normalize(glm::vec3(0.17f, 0, 1));
  EXPECT_LT(glm::dot(N, far), 0.99f);
  EXPECT_GT(glm::dot(N, anjyo_halfway(far, N, frame, p)), 0.99f);
}

TEST(Anjyo, SplitPushesEachQuadrantApart) {
  // γ = (0.05, 0.05): H − 0.05 sgn(hx) du − 0.05 sgn(hy) dv.
  const glm::vec3 h(0.1f, -0.2f, 1);
  AnjyoParams p;
  p.split_u = 0.05f;
  p.split_v = 0.05f;
  const glm::vec3 unit = glm::normalize(h);
  expect_vec(anjyo_halfway(unit, N, frame, p), glm::normalize(unit - glm::vec3(0.05f, -0.05f, 0)));
  // The centre itself (H = N): sgn(0) = +1 as the paper defines it, so it moves by −γ.
  expect_vec(anjyo_halfway(N, N, frame, p), glm::normalize(N - glm::vec3(0.05f, 0.05f, 0)));
}

TEST(Anjyo, RotationTurnsTheFrameForLaterOperators) {
  // A quarter turn makes du' = y: scaling along du' now halves the y component.
  const glm::vec3 h = glm::normalize(glm::vec3(0.2f, 0.2f, 1));
  AnjyoParams p;
  p.rotation = float(std::numbers::pi / 2);
  p.scale_u = 0.5f;
  expect_vec(anjyo_halfway(h, N, frame, p), glm::normalize(glm::vec3(0.2f, 0.1f, 1)));
}

TEST(Anjyo, SquaringPullsDiagonalsInAndLeavesAxes) {
  AnjyoParams p;
  p.square_sigma = 0.5f;
  p.square_n = 1;
  // On an axis θ = 0, sin 2θ = 0: unchanged.
  const glm::vec3 axis = glm::normalize(glm::vec3(0.3f, 0, 1));
  expect_vec(anjyo_halfway(axis, N, frame, p), axis);
  // On a diagonal θ = π/4, sin 2θ = 1: the tangent part shrinks by σ.
  const glm::vec3 diagonal = glm::normalize(glm::vec3(0.2f, -0.2f, 1));
  expect_vec(anjyo_halfway(diagonal, N, frame, p),
             glm::normalize(diagonal - 0.5f * glm::vec3(diagonal.x, diagonal.y, 0)));
  // At θ = π/8 with n = 2 the weight is sin(π/4)² = ½.
  p.square_n = 2;
  const float c = std::cos(float(std::numbers::pi / 8)), s = std::sin(float(std::numbers::pi / 8));
  const glm::vec3 eighth = glm::normalize(glm::vec3(0.3f * c, 0.3f * s, 1));
  expect_vec(anjyo_halfway(eighth, N, frame, p),
             glm::normalize(eighth - 0.25f * glm::vec3(eighth.x, eighth.y, 0)));
}

TEST(Anjyo, OperatorsApplyInTheDocumentedOrder) {
  // Translation first (in the unrotated frame), then the rotated frame for scaling.
  const glm::vec3 h = glm::normalize(glm::vec3(0.1f, 0.1f, 1));
  AnjyoParams p;
  p.translate_u = 0.1f;
  p.rotation = float(std::numbers::pi / 2);
  p.scale_u = 0.5f;
  glm::vec3 expected = glm::normalize(h + glm::vec3(0.1f, 0, 0));
  expected = glm::normalize(expected - 0.5f * glm::vec3(0, expected.y, 0));
  expect_vec(anjyo_halfway(h, N, frame, p), expected);
}

TEST(Anjyo, CoverageIsAStepOrASmoothBand) {
  const glm::vec3 inside = glm::normalize(glm::vec3(0.1f, 0, 1));  // N·H ≈ 0.995
  EXPECT_EQ(anjyo_coverage(N, inside, 0.99f), 1.f);
  EXPECT_EQ(anjyo_coverage(N, inside, 0.999f), 0.f);
  EXPECT_NEAR(anjyo_coverage(N, glm::normalize(glm::vec3(std::sqrt(1 - 0.98f * 0.98f), 0, 0.98f)),
                             0.98f, 0.01f),
              0.5f, 1e-3);
}

TEST(Anjyo, TangentFrameIsMadeOrthonormal) {
  const TangentFrame f = orthonormal_tangent_frame({0, 0, 2}, {1, 0, 1});
  expect_vec(f.du, {1, 0, 0});
  expect_vec(f.dv, {0, 1, 0});
}

}  // namespace
}  // namespace glint
