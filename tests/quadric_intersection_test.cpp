// The cylinder and ring intersection maths (cylinder_intersection.h, ring_intersection.h)
// against exact answers, without Embree.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/render/cylinder_intersection.h"
#include "common/render/ring_intersection.h"

namespace fastrt {
namespace {

using glm::dvec3;
constexpr double kFar = std::numeric_limits<double>::infinity();

// The unit cylinder of height 2 standing on the origin along +y.
double unit_cylinder(dvec3 o, dvec3 d, double t_max = kFar) {
    return intersect_cylinder(o, glm::normalize(d), dvec3(0), dvec3(0, 1, 0), 2.0, 1.0, 0.0, t_max);
}

TEST(CylinderIntersection, FromOutsideHitsTheNearSide) {
    EXPECT_NEAR(unit_cylinder(dvec3(0, 1, -5), dvec3(0, 0, 1)), 4.0, 1e-15);
    // Off-centre: z = -sqrt(1 - 0.6^2) = -0.8.
    EXPECT_NEAR(unit_cylinder(dvec3(0.6, 1, -5), dvec3(0, 0, 1)), 4.2, 1e-14);
    // Oblique (45 degrees down) reaches the shell at x = -1, y = 1.
    EXPECT_NEAR(unit_cylinder(dvec3(-2, 2, 0), dvec3(1, -1, 0)), std::sqrt(2.0), 1e-15);
}

TEST(CylinderIntersection, FromInsideHitsTheFarSide) {
    EXPECT_NEAR(unit_cylinder(dvec3(0, 1, 0), dvec3(1, 0, 0)), 1.0, 1e-15);
    EXPECT_NEAR(unit_cylinder(dvec3(0.5, 1, 0), dvec3(-1, 0, 0)), 1.5, 1e-15);
}

TEST(CylinderIntersection, MissesBesideBehindAndGrazing) {
    EXPECT_LT(unit_cylinder(dvec3(1.0 + 1e-9, 1, -5), dvec3(0, 0, 1)), 0.0);
    EXPECT_LT(unit_cylinder(dvec3(0, 1, -5), dvec3(0, 0, -1)), 0.0);  // behind the origin
    // Tangent: either outcome is legal, but a hit lies at the touching point.
    const double t = unit_cylinder(dvec3(1, 1, -5), dvec3(0, 0, 1));
    if (t >= 0.0) {
        EXPECT_NEAR(t, 5.0, 1e-6);
    }
    EXPECT_LT(unit_cylinder(dvec3(0, 1, -5), dvec3(0, 0, 1), 3.9), 0.0);  // t_max
}

TEST(CylinderIntersection, RayParallelToTheAxisMisses) {
    EXPECT_LT(unit_cylinder(dvec3(0.5, -1, 0), dvec3(0, 1, 0)), 0.0);  // through the inside
    EXPECT_LT(unit_cylinder(dvec3(2, -1, 0), dvec3(0, 1, 0)), 0.0);    // outside
    EXPECT_LT(unit_cylinder(dvec3(1, -1, 0), dvec3(0, 1, 0)), 0.0);    // along the shell
    EXPECT_LT(unit_cylinder(dvec3(0.5, 3, 0), dvec3(0, -1, 0)), 0.0);
    // Nearly parallel from inside still reaches the shell, far away (infinite cylinder).
    const dvec3 d = glm::normalize(dvec3(1e-6, 1, 0));
    const double t =
        intersect_cylinder(dvec3(0), d, dvec3(0), dvec3(0, 1, 0), kFar, 1.0, 0.0, kFar);
    EXPECT_NEAR(t * d.x, 1.0, 1e-9);
}

TEST(CylinderIntersection, FiniteEndsAreRespected) {
    // Beyond the top: the infinite cylinder would be hit at t = 4.
    EXPECT_LT(unit_cylinder(dvec3(0, 2.5, -5), dvec3(0, 0, 1)), 0.0);
    EXPECT_NEAR(intersect_cylinder(dvec3(0, 2.5, -5), dvec3(0, 0, 1), dvec3(0), dvec3(0, 1, 0),
                                   kFar, 1.0, 0.0, kFar),
                4.0, 1e-15);
    EXPECT_LT(unit_cylinder(dvec3(0, -0.5, -5), dvec3(0, 0, 1)), 0.0);
    // An infinite cylinder extends below its point too.
    EXPECT_NEAR(intersect_cylinder(dvec3(0, -1e3, -5), dvec3(0, 0, 1), dvec3(0), dvec3(0, 1, 0),
                                   kFar, 1.0, 0.0, kFar),
                4.0, 1e-15);
    // In through the open top: the near crossing (x = -1, y = 2.5) is beyond the end, so the
    // hit is the inside of the far wall (x = 1, y = 0.5).
    EXPECT_NEAR(unit_cylinder(dvec3(-2, 3.5, 0), dvec3(1, -1, 0)), 3.0 * std::sqrt(2.0), 1e-14);
    // No caps: straight down the middle, out through the open bottom.
    EXPECT_LT(unit_cylinder(dvec3(0, 5, 0), dvec3(0.01, -1, 0)), 0.0);
}

TEST(CylinderIntersection, AccurateForHugeTinyAndFarCylinders) {
    // Radius 1e6 along z, its top line 1e-3 below the origin's ray: down from y = 1e-3.
    EXPECT_NEAR(intersect_cylinder(dvec3(0, 1e-3, 0), dvec3(0, -1, 0), dvec3(0, -1e6, -5e6),
                                   dvec3(0, 0, 1), 1e7, 1e6, 0.0, kFar),
                1e-3, 1e-9);
    // Straight up from just above it: no hit.
    EXPECT_LT(intersect_cylinder(dvec3(0, 1e-6, 0), dvec3(0, 1, 0), dvec3(0, -1e6, -5e6),
                                 dvec3(0, 0, 1), 1e7, 1e6, 0.0, kFar),
              0.0);
    // Radius 1e-5 from 5e-5 away.
    EXPECT_NEAR(intersect_cylinder(dvec3(0, 0, -5e-5), dvec3(0, 0, 1), dvec3(0, -1e-5, 0),
                                   dvec3(0, 1, 0), 2e-5, 1e-5, 0.0, kFar),
                4e-5, 1e-18);
    // A unit cylinder 1e7 away.
    EXPECT_NEAR(intersect_cylinder(dvec3(0), dvec3(0, 0, 1), dvec3(0, -1, 1e7), dvec3(0, 1, 0), 2.0,
                                   1.0, 0.0, kFar),
                1e7 - 1.0, 1e-7);
}

TEST(CylinderIntersection, ProjectionLandsOnTheSurface) {
    const CylinderPoint p = project_onto_cylinder(dvec3(1.001, 0.5, 0.002), dvec3(0),
                                                  dvec3(0, 1, 0), 1.0, dvec3(1, 0, 0));
    EXPECT_NEAR(std::hypot(p.position.x, p.position.z), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(p.position.y, 0.5);
    EXPECT_NEAR(glm::length(p.normal), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(p.normal.y, 0.0);
}

// The ring of radii [0.5, 1] in the y = 0 plane.
double unit_ring(dvec3 o, dvec3 d) {
    return intersect_ring(o, glm::normalize(d), dvec3(0), dvec3(0, 1, 0), 0.5, 1.0, 0.0, kFar);
}

TEST(RingIntersection, HitsFromBothSides) {
    EXPECT_DOUBLE_EQ(unit_ring(dvec3(0.75, 1, 0), dvec3(0, -1, 0)), 1.0);
    EXPECT_DOUBLE_EQ(unit_ring(dvec3(0, -2, 0.75), dvec3(0, 1, 0)), 2.0);
    EXPECT_NEAR(unit_ring(dvec3(0, 0.75, 0), dvec3(1, -1, 0)), 0.75 * std::sqrt(2.0), 1e-15);
}

TEST(RingIntersection, InnerHoleOuterEdgeAndPlane) {
    EXPECT_LT(unit_ring(dvec3(0.25, 1, 0), dvec3(0, -1, 0)), 0.0);        // through the hole
    EXPECT_LT(unit_ring(dvec3(0, 1, 1.25), dvec3(0, -1, 0)), 0.0);        // outside
    EXPECT_DOUBLE_EQ(unit_ring(dvec3(0.5, 1, 0), dvec3(0, -1, 0)), 1.0);  // edges inclusive
    EXPECT_DOUBLE_EQ(unit_ring(dvec3(1, 1, 0), dvec3(0, -1, 0)), 1.0);
    EXPECT_LT(unit_ring(dvec3(-5, 0, 0.75), dvec3(1, 0, 0)), 0.0);  // in the plane
    EXPECT_LT(unit_ring(dvec3(-5, 1, 0.75), dvec3(1, 0, 0)), 0.0);  // parallel above
    EXPECT_LT(unit_ring(dvec3(0.75, 1, 0), dvec3(0, 1, 0)), 0.0);   // behind
    EXPECT_LT(intersect_ring(dvec3(0.75, 1, 0), dvec3(0, -1, 0), dvec3(0), dvec3(0, 1, 0), 0.5, 1.0,
                             0.0, 0.9),
              0.0);  // t_max
}

TEST(RingIntersection, AccurateForHugeTinyAndFarRings) {
    EXPECT_DOUBLE_EQ(intersect_ring(dvec3(0), dvec3(0, 0, 1), dvec3(0, 0, 1e7), dvec3(0, 0, 1), 0.0,
                                    1.0, 0.0, kFar),
                     1e7);
    EXPECT_NEAR(intersect_ring(dvec3(7e-7, 1e-6, 0), dvec3(0, -1, 0), dvec3(0), dvec3(0, 1, 0),
                               5e-7, 1e-6, 0.0, kFar),
                1e-6, 1e-21);
    EXPECT_LT(intersect_ring(dvec3(4e-7, 1e-6, 0), dvec3(0, -1, 0), dvec3(0), dvec3(0, 1, 0), 5e-7,
                             1e-6, 0.0, kFar),
              0.0);
    // A ring of radius 1e6 seen from 1e-3 above, 9e5 from its centre.
    EXPECT_NEAR(intersect_ring(dvec3(9e5, 1e-3, 0), dvec3(0, -1, 0), dvec3(0), dvec3(0, 1, 0), 0.0,
                               1e6, 0.0, kFar),
                1e-3, 1e-12);
    const dvec3 p = project_onto_ring_plane(dvec3(3, 1e-4, 2), dvec3(0), dvec3(0, 1, 0));
    EXPECT_EQ(p, dvec3(3, 0, 2));
}

}  // namespace
}  // namespace fastrt
