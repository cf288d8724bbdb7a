// Shape files the geometry tests read, made on the spot: the real readers
// (CGAL for STL, gmsh's OpenCASCADE for STEP) then see real files.
#pragma once
#include <string>

#include "model/particles.hpp"

namespace mps::test {

// A folder of its own for one test's files.
std::string scratch_folder(const std::string& name);
// The 12 triangles of the box [lo, hi] as ASCII STL.
void write_box_stl(const std::string& path, const Vec3& lo, const Vec3& hi);
// A sphere drawn with gmsh's OpenCASCADE kernel, written as STEP.
void write_sphere_step(const std::string& path, const Vec3& centre, double radius);
// An open-top tank: the box [lo - wall, hi + wall] minus [lo, hi] (open at z = hi.z), meshed by gmsh, as STL.
void write_tank_stl(const std::string& path, const Vec3& lo, const Vec3& hi, double wall);

}  // namespace mps::test
