// Node and point arrays (core/fields.cpp): resize sizes every array and gives the undeformed
// state (F = I, J = 1, b^e = I, dF = I, R0 = I, all else 0); arrays() lists every array once, in
// declaration order (what a checkpoint writes); dof_arrays() pairs the per-dof arrays in dof
// order; point_label names a point and its position.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/fields.hpp"

using namespace otm;

TEST(Fields, NodesResizeEveryArrayToZero) {
  Nodes n;
  n.resize(7);
  EXPECT_EQ(n.count, 7u);
  const std::vector<Array*> arrays = n.arrays();
  // 24 arrays and the 3 x 4 per-dof forces.
  EXPECT_EQ(arrays.size(), 24u + 12u);
  std::set<const Array*> distinct(arrays.begin(), arrays.end());
  EXPECT_EQ(distinct.size(), arrays.size());
  for (const Array* a : arrays) {
    ASSERT_EQ(a->size(), 7u);
    for (const double v : *a) EXPECT_EQ(v, 0.0);
  }
  EXPECT_EQ(arrays.front(), &n.x);
  EXPECT_EQ(arrays[23], &n.drag);
  EXPECT_EQ(arrays[24], &n.force[0]);
  EXPECT_EQ(arrays.back(), &n.reaction[3]);
  // Every member array is listed: one that is not would not be resized.
  for (const Array* member : {&n.x0, &n.wvy, &n.dwy, &n.mass_water_over_n, &n.external_force[2]})
    EXPECT_EQ(distinct.count(member), 1u);
}

TEST(Fields, PointsResizeToTheUndeformedState) {
  Points p;
  p.resize(5);
  EXPECT_EQ(p.count, 5u);
  const std::vector<Array*> arrays = p.arrays();
  EXPECT_EQ(arrays.size(), 48u);
  std::set<const Array*> distinct(arrays.begin(), arrays.end());
  EXPECT_EQ(distinct.size(), arrays.size());
  const std::set<const Array*> ones = {&p.Fxx,
                                       &p.Fyy,
                                       &p.J,
                                       &p.be_xx,
                                       &p.be_yy,
                                       &p.be_zz,
                                       &p.dFxx,
                                       &p.dFyy,
                                       &p.reference_stretch_xx,
                                       &p.reference_stretch_yy};
  for (const Array* a : arrays) {
    ASSERT_EQ(a->size(), 5u);
    // reuse_age -1: the point solves at its first reconnect (LME reuse).
    const double expected = a == &p.reuse_age ? -1.0 : ones.count(a) ? 1.0 : 0.0;
    for (const double v : *a) EXPECT_EQ(v, expected);
  }
  for (const Array* a : ones) EXPECT_EQ(distinct.count(a), 1u);
  EXPECT_EQ(distinct.count(&p.reuse_age), 1u);
  EXPECT_EQ(p.return_mode, std::vector<std::int8_t>(5, 0));
  EXPECT_EQ(arrays.front(), &p.x);
  EXPECT_EQ(arrays.back(), &p.dFyy);
  // The const listing is the same.
  const Points& constant = p;
  const std::vector<const Array*> same = constant.arrays();
  ASSERT_EQ(same.size(), arrays.size());
  for (std::size_t k = 0; k < same.size(); ++k) EXPECT_EQ(same[k], arrays[k]);
}

TEST(Fields, DofArraysAreInDofOrder) {
  Nodes n;
  n.resize(2);
  const DofArrays d = dof_arrays(n);
  EXPECT_EQ(d.disp[kUx], &n.ux);
  EXPECT_EQ(d.disp[kUy], &n.uy);
  EXPECT_EQ(d.disp[kWx], &n.wx);
  EXPECT_EQ(d.disp[kWy], &n.wy);
  EXPECT_EQ(d.inc[kUy], &n.duy);
  EXPECT_EQ(d.inc[kWx], &n.dwx);
  EXPECT_EQ(d.vel[kUx], &n.vx);
  EXPECT_EQ(d.vel[kWy], &n.wvy);
  EXPECT_EQ(d.acc[kUy], &n.ay);
  EXPECT_EQ(d.acc[kWx], &n.wax);
}

TEST(Fields, PointLabelNamesThePointAtItsPosition) {
  Points p;
  p.resize(3);
  p.x[2] = 1.25;
  p.y[2] = -3.5e-7;
  EXPECT_EQ(point_label(p, 2), "material point 2 at (1.25, -3.5e-07)");
}
