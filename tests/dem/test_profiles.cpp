// The profiles' partition of each sphere among the bins (triaxial/profiles.h): by planes
// exactly, by cylinders by a quadrature along the axis, checked against closed forms.
#include "triaxial/profiles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {
constexpr double pi = 3.14159265358979323846;
}

// A plane through a sphere leaves the cap pi h^2 (3r - h) / 3 below it: half at the centre,
// none below the sphere, all above it.
TEST(Profiles, PlaneCutsTheSphereIntoCaps) {
  const double r = 2e-3, V = 4.0 / 3.0 * pi * r * r * r;
  EXPECT_DOUBLE_EQ(triaxial::sphere_volume_below(0.01, r, 0.01), 0.5 * V);
  EXPECT_EQ(triaxial::sphere_volume_below(0.01, r, 0.01 - r), 0.0);
  EXPECT_DOUBLE_EQ(triaxial::sphere_volume_below(0.01, r, 0.02), V);
  const double h = 0.5 * r;
  EXPECT_NEAR(triaxial::sphere_volume_below(0.01, r, 0.01 - r + h), pi * h * h * (3 * r - h) / 3, 1e-15 * V);
}

// A cylinder of radius R about the axis through a sphere centred on it holds
// 4 pi / 3 (r^3 - (r^2 - R^2)^(3/2)).  Tolerance 1e-6 of the sphere's volume: the quadrature's
// error (measured at most 4.9e-8; one 16-point rule across the height where a disc touches the
// circle read 2.3e-3); a disc counted whole or not at all would be off by percent.  A cylinder
// far wider than the sphere (R = 1000 r) cuts it as its tangent plane does, to the curvature's
// share r / R.
TEST(Profiles, CylinderCutsTheSphereByItsDiscs) {
  const double r = 1e-3, V = 4.0 / 3.0 * pi * r * r * r;
  double worst = 0.0;
  for (double R = 0.05 * r; R < r; R += 0.05 * r) {
    const double exact = 4.0 * pi / 3.0 * (r * r * r - std::pow(r * r - R * R, 1.5));
    worst = std::max(worst, std::abs(triaxial::sphere_volume_within(0.0, r, R) - exact) / V);
  }
  std::printf("largest error of the cylinder's part on the axis: %.2e of the sphere's volume\n", worst);
  EXPECT_LT(worst, 1e-6);
  const double far = 1000.0 * r; // a sphere at rho = far + c: the part within R = far is the cap below -c
  for (double c = -0.95 * r; c < r; c += 0.05 * r)
    EXPECT_NEAR(triaxial::sphere_volume_within(far + c, r, far), triaxial::sphere_volume_below(c, r, 0.0),
                r / far * V);
  EXPECT_DOUBLE_EQ(triaxial::sphere_volume_within(0.01, r, 0.02), V);
  EXPECT_EQ(triaxial::sphere_volume_within(0.01, r, 0.005), 0.0);
}
