#pragma once
// Meshes of shapes whose curvature, normals and maximal-intensity points have closed forms.
// Vertices lie exactly on the surface; triangles wind counter-clockwise seen from outside.

#include "glint/mesh/triangle_mesh.hpp"

namespace glint::test {

// Subdivided icosahedron projected onto the sphere: 20·4^level faces.
TriangleMesh make_icosphere(int level, double radius = 1.0);
// The icosphere scaled to the ellipsoid x²/a² + y²/b² + z²/c² = 1.
TriangleMesh make_ellipsoid(int level, double a, double b, double c);
// Torus around z: centre radius R, tube radius r, n_major × n_minor quads split in two.
// Point (u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v).
TriangleMesh make_torus(double R, double r, int n_major, int n_minor);
// Open cylinder of radius R around z from z = 0 to `height`.
TriangleMesh make_cylinder(double R, double height, int n_around, int n_along);

}  // namespace glint::test
