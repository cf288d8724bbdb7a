// mps particles GEOMETRY --l0 X --layers W,D --out FILE.vtp: the wall and dummy
// layers that a geometry file gives on the case lattice, with their outward
// normals, written as VTK XML for a look in ParaView before a case uses them.
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <iostream>

#include "build_scene.hpp"
#include "commands.h"
#include "io/run_limits.hpp"
#include "model/errors.hpp"
#include "mpsParticlePolyData.h"
#include "shape_bounds.hpp"

namespace {

struct ParticlesArguments {
  mps::CaseSpec spec;
  std::string out;
};

double positive_number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
  }
  if (used != text.size() || !(x > 0.0)) throw mps::InputError("mps particles: " + option + " " + text + ": not a positive number");
  return x;
}

void parse_layers(const std::string& text, mps::MeshSolidSpec& solid) {
  const auto comma = text.find(',');
  int wall = 0, dummy = -1;
  try {
    if (comma != std::string::npos) {
      std::size_t a = 0, b = 0;
      wall = std::stoi(text.substr(0, comma), &a);
      dummy = std::stoi(text.substr(comma + 1), &b);
      if (a != comma || b != text.size() - comma - 1) wall = 0;
    }
  } catch (const std::exception&) {
    wall = 0;
  }
  if (wall < 1 || wall > 8 || dummy < 0 || dummy > 8) {
    throw mps::InputError("mps particles: --layers " + text + ": expected W,D (wall layers 1-8, dummy layers 0-8)");
  }
  solid.wall_layers = wall;
  solid.dummy_layers = dummy;
}

ParticlesArguments parse_arguments(const std::vector<std::string>& args) {
  ParticlesArguments a;
  mps::MeshSolidSpec solid;
  bool has_l0 = false, has_layers = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    const auto value = [&]() -> const std::string& {
      if (k + 1 >= args.size()) throw mps::InputError("mps particles: " + arg + " needs a value");
      return args[++k];
    };
    if (arg == "--l0") {
      a.spec.l0 = positive_number(arg, value());
      has_l0 = true;
    } else if (arg == "--layers") {
      parse_layers(value(), solid);
      has_layers = true;
    } else if (arg == "--scale") {
      solid.shape.scale = positive_number(arg, value());
    } else if (arg == "--out") {
      a.out = value();
    } else if (arg == "--repair") {
      solid.shape.repair = true;
    } else if (!arg.empty() && arg[0] == '-') {
      throw mps::InputError("mps particles: unknown option '" + arg + "' (valid: --l0, --layers, --out, --scale, --repair)");
    } else if (solid.shape.file.empty()) {
      solid.shape.file = arg;
    } else {
      throw mps::InputError("mps particles: a second geometry file '" + arg + "' (give one)");
    }
  }
  if (solid.shape.file.empty() || !has_l0 || !has_layers || a.out.empty()) {
    throw mps::InputError("mps particles: expected GEOMETRY --l0 X --layers W,D --out FILE.vtp");
  }
  solid.shape.where = solid.shape.file;
  // A gmsh .geo is a 2D outline; every other format is a 3D surface.
  a.spec.dimension = std::filesystem::path(solid.shape.file).extension() == ".geo" ? 2 : 3;
  a.spec.mesh_solids.push_back(solid);
  return a;
}

}  // namespace

int mps_particles(const std::vector<std::string>& args) {
  ParticlesArguments arguments;
  mps::geometry::Scene scene;
  try {
    arguments = parse_arguments(args);
    // The limits of `mps run` (the default ones: a tiny --l0 would otherwise fill the memory).
    const std::string& file = arguments.spec.mesh_solids.front().shape.file;
    mps::check_run_limits(arguments.spec, file, mps::geometry::shape_bounds(arguments.spec));
    scene = mps::geometry::build_scene(arguments.spec);
  } catch (const mps::InputError& e) {
    std::cerr << "mps: " << e.what() << "\n";
    return 2;
  }
  for (const auto& w : scene.warnings) std::cerr << "mps: warning: " << w << "\n";
  auto data = mpsParticlePolyData(scene.particles, scene.normal);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(arguments.out.c_str());
  writer->SetInputData(data);
  if (writer->Write() != 1) {
    std::cerr << "mps: " << arguments.out << ": cannot write the file\n";
    return 1;
  }
  std::cerr << "mps: " << scene.particles.count(mps::ParticleType::wall) << " wall and "
            << scene.particles.count(mps::ParticleType::dummy) << " dummy particles in " << arguments.out << "\n";
  return 0;
}
