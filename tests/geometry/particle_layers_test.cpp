// Shapes from files give the particles the box builder would give, at the
// depths the layer counts ask for; bad meshes are refused saying what and where.
#include <gtest/gtest.h>

#include <map>

#include "build_scene.hpp"
#include "model/errors.hpp"
#include "shape_files.hpp"

namespace {

using mps::Vec3;

mps::CaseSpec empty_case(int dimension, double l0) {
  mps::CaseSpec spec;
  spec.dimension = dimension;
  spec.l0 = l0;
  return spec;
}

mps::MeshSolidSpec solid_from(const std::string& file, int wall, int dummy) {
  mps::MeshSolidSpec solid;
  solid.shape.file = file;
  solid.shape.where = file;
  solid.wall_layers = wall;
  solid.dummy_layers = dummy;
  return solid;
}

// Position (rounded to the lattice) -> type: two scenes are equal when these are.
std::map<std::array<long, 3>, mps::ParticleType> by_lattice_point(const mps::Particles& p, double l0) {
  std::map<std::array<long, 3>, mps::ParticleType> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    out[{std::lround(x.x() / l0 - 0.5), std::lround(x.y() / l0 - 0.5), std::lround(x.z() / l0 - 0.5)}] = p.type[i];
  }
  return out;
}

TEST(ParticleLayers, BoxStlGivesTheParticlesOfTheSameBoxDrawnInTheCase) {
  const double l0 = 0.05;
  const Vec3 lo(0.0, 0.0, 0.0), hi(0.4, 0.3, 0.25);
  const std::string stl = mps::test::scratch_folder("box") + "/box.stl";
  mps::test::write_box_stl(stl, lo, hi);
  mps::FluidBoxSpec fluid;
  fluid.min = Vec3(-0.2, -0.15, -0.1);
  fluid.max = Vec3(0.6, 0.45, 0.4);

  mps::CaseSpec drawn = empty_case(3, l0);
  drawn.solid_boxes.push_back({lo, hi, 2, 1});
  drawn.fluid_boxes.push_back(fluid);
  mps::CaseSpec from_file = empty_case(3, l0);
  from_file.mesh_solids.push_back(solid_from(stl, 2, 1));
  from_file.fluid_boxes.push_back(fluid);

  const auto a = mps::geometry::build_scene(drawn);
  const auto b = mps::geometry::build_scene(from_file);
  EXPECT_GT(a.particles.count(mps::ParticleType::wall), 100u);
  EXPECT_GT(a.particles.count(mps::ParticleType::fluid), 100u);
  EXPECT_EQ(b.particles.count(mps::ParticleType::wall), a.particles.count(mps::ParticleType::wall));
  EXPECT_EQ(b.particles.count(mps::ParticleType::dummy), a.particles.count(mps::ParticleType::dummy));
  EXPECT_EQ(b.particles.count(mps::ParticleType::fluid), a.particles.count(mps::ParticleType::fluid));
  EXPECT_TRUE(by_lattice_point(a.particles, l0) == by_lattice_point(b.particles, l0));
  // The fluid box overlaps the solid, and says so.
  ASSERT_EQ(b.warnings.size(), 1u);
  EXPECT_NE(b.warnings[0].find("overlaps a solid"), std::string::npos) << b.warnings[0];
}

TEST(ParticleLayers, PolygonIn2DGivesTheParticlesOfTheSameBoxDrawnInTheCase) {
  const double l0 = 0.02;
  mps::CaseSpec drawn = empty_case(2, l0);
  drawn.solid_boxes.push_back({Vec3(0.1, 0.0, 0.0), Vec3(0.3, 0.2, 0.0), 2, 2});
  mps::CaseSpec outlined = empty_case(2, l0);
  mps::MeshSolidSpec solid;
  solid.shape.polygon = {Vec3(0.1, 0.0, 0.0), Vec3(0.3, 0.0, 0.0), Vec3(0.3, 0.2, 0.0), Vec3(0.1, 0.2, 0.0)};
  solid.shape.where = "polygon";
  outlined.mesh_solids.push_back(solid);
  const auto a = mps::geometry::build_scene(drawn);
  const auto b = mps::geometry::build_scene(outlined);
  EXPECT_GT(a.particles.size(), 50u);
  EXPECT_TRUE(by_lattice_point(a.particles, l0) == by_lattice_point(b.particles, l0));
}

TEST(ParticleLayers, SphereStepGivesWallParticlesWithinTheWallLayersOfItsSurface) {
  const double l0 = 0.01, radius = 0.1;
  const int wall = 2, dummy = 2;
  const Vec3 centre(0.013, -0.021, 0.007);  // off the lattice, so depths are not all alike
  const std::string step = mps::test::scratch_folder("sphere") + "/sphere.step";
  mps::test::write_sphere_step(step, centre, radius);
  mps::CaseSpec spec = empty_case(3, l0);
  spec.mesh_solids.push_back(solid_from(step, wall, dummy));
  const auto scene = mps::geometry::build_scene(spec);
  // gmsh's triangles sit within a small fraction of l0 of the sphere.
  const double chord = 0.05 * l0;
  std::size_t walls = 0;
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const double depth = radius - (scene.particles.position[i] - centre).norm();
    if (scene.particles.type[i] == mps::ParticleType::wall) {
      ++walls;
      EXPECT_GE(depth, -chord);
      EXPECT_LE(depth, wall * l0 + chord);
      // The normal points out of the sphere, along the radius.
      const Vec3 radial = (scene.particles.position[i] - centre).normalized();
      EXPECT_GT(scene.normal[i].dot(radial), 0.9);
    } else {
      EXPECT_GE(depth, wall * l0 - chord);
      EXPECT_LE(depth, (wall + dummy) * l0 + chord);
    }
  }
  // About the shell's volume over l0^3.
  const double shell = 4.0 / 3.0 * M_PI * (std::pow(radius, 3) - std::pow(radius - wall * l0, 3));
  EXPECT_NEAR(static_cast<double>(walls), shell / std::pow(l0, 3), 0.05 * shell / std::pow(l0, 3));
}

TEST(ParticleLayers, OpenStlIsRefusedNamingTheFileTheBorderEdgesAndWhere) {
  const std::string stl = MPS_TEST_DATA "/open_box.stl";  // a 0.2 m cube without its top face
  mps::CaseSpec spec = empty_case(3, 0.02);
  spec.mesh_solids.push_back(solid_from(stl, 2, 2));
  try {
    mps::geometry::build_scene(spec);
    FAIL() << "an open mesh was accepted";
  } catch (const mps::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(stl + ": not closed: 4 border edges, e.g. near (", 0), 0u) << message;
  }
}

TEST(ParticleLayers, RepairFillsTheHoleOfAnOpenStlWithAWarning) {
  const std::string stl = MPS_TEST_DATA "/open_box.stl";  // a 0.2 m cube without its top face
  mps::CaseSpec spec = empty_case(3, 0.02);
  spec.mesh_solids.push_back(solid_from(stl, 2, 2));
  spec.mesh_solids[0].shape.repair = true;
  const auto scene = mps::geometry::build_scene(spec);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("holes filled by repair"), std::string::npos) << scene.warnings[0];
  EXPECT_GT(scene.particles.count(mps::ParticleType::wall), 0u);
}

TEST(ParticleLayers, RegionOfInterestKeepsOnlyTheSolidParticlesInsideIt) {
  const std::string stl = mps::test::scratch_folder("roi") + "/box.stl";
  mps::test::write_box_stl(stl, Vec3(0, 0, 0), Vec3(0.4, 0.4, 0.4));
  mps::CaseSpec spec = empty_case(3, 0.05);
  spec.mesh_solids.push_back(solid_from(stl, 1, 0));
  spec.has_region_of_interest = true;
  spec.region_min = Vec3(-1, -1, 0.2);
  spec.region_max = Vec3(1, 1, 1);
  const auto scene = mps::geometry::build_scene(spec);
  EXPECT_GT(scene.particles.size(), 0u);
  for (const auto& x : scene.particles.position) EXPECT_GE(x.z(), 0.2);
}

}  // namespace
