#include "io/case_reader.hpp"

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/json_fields.hpp"
#include "io/presets.hpp"
#include "probes/probe_kinds.hpp"
#include "model/errors.hpp"
#include "stepping/catalogue.hpp"

namespace mps {

namespace {

constexpr double kHuge = std::numeric_limits<double>::max();

// Hostile input: a case file is small text. Bigger files, deeper nesting (the JSON printer
// recurses) and bytes that are not printable are refused with the place, not parsed.
constexpr std::size_t kMaxCaseBytes = 16u << 20;
constexpr int kMaxNesting = 64;

// Parser messages quote the bytes read; a binary file must not put them raw on the terminal.
std::string printable(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  return out;
}

}  // namespace

nlohmann::json parse_case_text(const std::string& text, const std::string& source) {
  if (text.size() > kMaxCaseBytes) {
    throw InputError(source + ": " + std::to_string(text.size()) + " bytes, more than a case file may hold (" +
                     std::to_string(kMaxCaseBytes) + ")");
  }
  const auto limit_depth = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
    if (depth > kMaxNesting && (event == nlohmann::json::parse_event_t::object_start ||
                                event == nlohmann::json::parse_event_t::array_start)) {
      throw InputError(source + ": nested deeper than " + std::to_string(kMaxNesting) +
                       " levels (not a case file)");
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit_depth);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source + ": not valid JSON at byte " + std::to_string(e.byte) + " (" +
                     printable(std::string(e.what()).substr(0, 120)) + ")");
  } catch (const nlohmann::json::exception& e) {  // a number beyond double's range (1e999)
    throw InputError(source + ": not a valid case (" + printable(std::string(e.what()).substr(0, 120)) + ")");
  }
}

nlohmann::json load_case_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the case file (missing or unreadable)");
  std::stringstream text;
  text << in.rdbuf();
  return parse_case_text(text.str(), path);
}

namespace {

std::vector<std::string> split_path(const std::string& dotted) {
  std::vector<std::string> parts;
  std::stringstream in(dotted);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos && s.size() < 9;
}

// --set dotted.key=value: the value is JSON when it parses as JSON, else a string.
void apply_override(nlohmann::json& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + assignment + ": expected dotted.key=value");
  }
  const std::string dotted = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
  if (value.is_discarded()) value = text;
  nlohmann::json* node = &root;
  const auto parts = split_path(dotted);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    if (part.empty()) throw InputError("--set " + dotted + ": empty component in the dotted path");
    const bool last = k + 1 == parts.size();
    if (node->is_array()) {
      if (!is_index(part) || std::stoul(part) >= node->size()) {
        throw InputError("--set " + dotted + ": '" + part + "' is not an index of a list of " +
                         std::to_string(node->size()));
      }
      node = &(*node)[std::stoul(part)];
    } else if (node->is_object()) {
      if (!last && !node->contains(part)) (*node)[part] = nlohmann::json::object();
      if (last && value.is_null()) {  // key=null removes the key, as in a merge patch (presets)
        node->erase(part);
        return;
      }
      node = &(*node)[part];
    } else {
      throw InputError("--set " + dotted + ": '" + part + "' is inside a value that is not an object");
    }
  }
  *node = value;
}

// Length units a shape file may be drawn in, as factors to metres.
double unit_factor(JsonFields& entry) {
  const std::string unit = entry.name("units", "m", {"m", "cm", "mm", "in", "ft"});
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  if (unit == "in") return 0.0254;
  if (unit == "ft") return 0.3048;
  return 1.0;
}

// The fields every shape entry shares: a file (or a 2D polygon) and its placement.
ShapeSource read_shape_source(JsonFields& entry, int dimension, const std::string& case_file) {
  ShapeSource shape;
  shape.file = entry.text("file", "");
  shape.polygon = entry.vectors("polygon", 2);
  if (shape.file.empty() == shape.polygon.empty()) entry.fail("file", "give either a file or a polygon");
  if (!shape.polygon.empty() && dimension != 2) entry.fail("polygon", "polygons are for 2D cases (use a file)");
  if (!shape.polygon.empty() && shape.polygon.size() < 3) entry.fail("polygon", "needs at least 3 corners");
  shape.where = entry.where(shape.file.empty() ? "polygon" : "file");
  if (!shape.file.empty() && std::filesystem::path(shape.file).is_relative()) {
    shape.file = (std::filesystem::path(case_file).parent_path() / shape.file).lexically_normal().string();
  }
  shape.scale = entry.number("scale", 1.0, 0.0, 1e6, true) * unit_factor(entry);
  shape.translate = entry.vector("translate", dimension, Vec3::Zero());
  if (dimension == 3) {
    shape.rotate_deg = entry.vector("rotate_deg", 3, Vec3::Zero());
  } else {
    shape.rotate_deg.z() = entry.number("rotate_deg", 0.0, -360.0, 360.0);
  }
  shape.repair = entry.boolean("repair", false);
  return shape;
}

// A box's "min" and "max" corners, max above min in every component.
void read_box(JsonFields& box, int dimension, Vec3& min, Vec3& max) {
  min = box.required_vector("min", dimension);
  max = box.required_vector("max", dimension);
  for (int a = 0; a < dimension; ++a) {
    if (!(max[a] > min[a])) box.fail("max", "must exceed min in every component");
  }
}

void read_region_of_interest(JsonFields& geometry, CaseSpec& spec) {
  if (!geometry.has("region_of_interest")) return;
  auto box = geometry.object("region_of_interest");
  spec.has_region_of_interest = true;
  read_box(box, spec.dimension, spec.region_min, spec.region_max);
  box.finish();
}

// A shape's wall_layers (1-8, default 2) and dummy_layers (0-8, default 2).
void read_layers(JsonFields& shape, int& wall_layers, int& dummy_layers) {
  constexpr int kMaxLayers = 8;
  wall_layers = shape.integer("wall_layers", 2, 1, kMaxLayers);
  dummy_layers = shape.integer("dummy_layers", 2, 0, kMaxLayers);
}

void read_mesh_shapes(JsonFields& geometry, CaseSpec& spec, const std::string& case_file) {
  for (auto& s : geometry.objects("solids")) {
    MeshSolidSpec solid;
    solid.shape = read_shape_source(s, spec.dimension, case_file);
    read_layers(s, solid.wall_layers, solid.dummy_layers);
    s.finish();
    spec.mesh_solids.push_back(solid);
  }
  for (auto& f : geometry.objects("fluid_meshes")) {
    MeshFluidSpec fluid;
    fluid.shape = read_shape_source(f, spec.dimension, case_file);
    fluid.velocity = f.vector("velocity", spec.dimension, Vec3::Zero());
    f.finish();
    spec.mesh_fluids.push_back(fluid);
  }
}

void read_geometry(JsonFields geometry, CaseSpec& spec, const std::string& case_file) {
  const int d = spec.dimension;
  for (auto& t : geometry.objects("tanks")) {
    TankSpec tank;
    read_box(t, d, tank.min, tank.max);
    read_layers(t, tank.wall_layers, tank.dummy_layers);
    tank.open_top = t.boolean("open_top", true);
    t.finish();
    spec.tanks.push_back(tank);
  }
  for (auto& s : geometry.objects("solid_boxes")) {
    SolidBoxSpec box;
    read_box(s, d, box.min, box.max);
    read_layers(s, box.wall_layers, box.dummy_layers);
    s.finish();
    spec.solid_boxes.push_back(box);
  }
  for (auto& f : geometry.objects("fluid_boxes")) {
    FluidBoxSpec box;
    read_box(f, d, box.min, box.max);
    box.velocity = f.vector("velocity", d, Vec3::Zero());
    f.finish();
    spec.fluid_boxes.push_back(box);
  }
  if (geometry.has("domain")) {
    auto domain = geometry.object("domain");
    spec.has_domain = true;
    read_box(domain, d, spec.domain_min, spec.domain_max);
    domain.finish();
  }
  read_mesh_shapes(geometry, spec, case_file);
  read_region_of_interest(geometry, spec);
  if (spec.fluid_boxes.empty() && spec.mesh_fluids.empty()) {
    geometry.fail("fluid_boxes", "missing (a case needs at least one fluid box or fluid mesh)");
  }
  geometry.finish();
}

// Settings that only some pressure formulations use: setting one for another formulation
// is a mistake in the case (a linear-solver tolerance for the explicit eos, say), not a no-op.
struct PressureOnlyOption {
  const char* key;
  std::vector<std::string> used_by;
};

void refuse_options_the_pressure_ignores(const JsonFields& solver, const std::string& pressure) {
  static const std::vector<std::string> poisson = {"pnd", "pnd_highorder", "divergence", "mixed"};
  static const std::vector<PressureOnlyOption> options = {{"linear_solver", poisson},
                                                          {"compressibility", poisson},
                                                          {"poisson_moment", poisson},
                                                          {"relaxation", {"pnd"}},
                                                          {"gamma", {"divergence", "mixed"}},
                                                          {"sound_speed", {"eos"}}};
  for (const auto& option : options) {
    if (!solver.has(option.key)) continue;
    if (std::find(option.used_by.begin(), option.used_by.end(), pressure) != option.used_by.end()) continue;
    std::string users;
    for (const auto& u : option.used_by) users += (users.empty() ? "" : ", ") + u;
    solver.fail(option.key, "is set, but pressure '" + pressure + "' does not use it (only " + users + " do)");
  }
}

void read_solver(JsonFields solver, SolverSpec& s) {
  for (const auto& category : catalogue()) {
    if (category.key != "solver." + category.name) continue;  // in an object of its own: below
    std::string& choice = category.choice(s);
    choice = solver.name(category.name, choice, catalogue_names(category.name));
  }
  s.collision_distance = solver.number("collision_distance", s.collision_distance, 0.0, 1.0, true);
  s.restitution = solver.number("restitution", s.restitution, 0.0, 1.0);
  s.beta = solver.number("beta", s.beta, 0.0, 1.0, true);
  s.relaxation = solver.number("relaxation", s.relaxation, 0.0, 1.0, true);
  s.compressibility = solver.number("compressibility", s.compressibility, 0.0, 1e-3);
  s.poisson_moment = solver.name("poisson_moment", s.poisson_moment, {"none", "hydrostatic"});
  s.reorder_interval = solver.integer("reorder_interval", s.reorder_interval, 0, 1000000000);
  refuse_options_the_pressure_ignores(solver, s.pressure);
  s.gamma = solver.number("gamma", s.gamma, 0.0, 1.0);
  // Eq. 28 weighs the divergence by 1 - gamma: gamma = 1 would leave the density term alone.
  if (s.pressure == "mixed" && s.gamma >= 1.0) solver.fail("gamma", "must be below 1 for pressure 'mixed' (eq. 28 weighs div u* by 1 - gamma)");
  s.sound_speed = solver.number("sound_speed", s.sound_speed, 0.0, 1e5, true);
  auto radii = solver.object("radii");
  s.radii.number_density = radii.number("number_density", s.radii.number_density, 1.0, 8.0, true);
  s.radii.gradient = radii.number("gradient", s.radii.gradient, 1.0, 8.0, true);
  s.radii.laplacian = radii.number("laplacian", s.radii.laplacian, 1.0, 8.0, true);
  radii.finish();
  auto ls = solver.object("linear_solver");
  s.linear_solver.name = ls.name("name", s.linear_solver.name, catalogue_names("linear_solver"));
  s.linear_solver.preconditioner =
      ls.name("preconditioner", s.linear_solver.preconditioner, {"jacobi", "incomplete_cholesky", "two_level_aggregation"});
  s.linear_solver.coarse_cell = ls.number("coarse_cell", s.linear_solver.coarse_cell, 1.0, 100.0);
  s.linear_solver.tolerance = ls.number("tolerance", s.linear_solver.tolerance, 0.0, 0.1, true);
  s.linear_solver.max_iterations = ls.integer("max_iterations", s.linear_solver.max_iterations, 1, 1000000);
  s.linear_solver.warm_start = ls.boolean("warm_start", s.linear_solver.warm_start);
  s.linear_solver.on_unconverged = ls.name("on_unconverged", s.linear_solver.on_unconverged, {"stop", "warn"});
  ls.finish();
  solver.finish();
}

// A probe's name is its column of probes.csv, beside "time" and the NAME_sensor column of a probe
// with a sensor radius: a name that repeats one of those would make two columns of one name.
std::string read_probe_name(JsonFields& probe, const std::vector<ProbeSpec>& earlier) {
  const std::string name = probe.text("name", "");
  if (name.empty() || name.find_first_of(",\"\n") != std::string::npos) {
    probe.fail("name", "missing or not a plain name (no commas or quotes)");
  }
  const std::string suffix = "_sensor";
  const bool sensor_like = name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  if (name == "time" || sensor_like) {
    probe.fail("name", "'" + name + "' is taken by a column of probes.csv (time, NAME_sensor): choose another");
  }
  for (const auto& other : earlier) {
    if (other.name == name) probe.fail("name", "'" + name + "' is the name of an earlier probe (names must be unique)");
  }
  return name;
}

// One entry of "probes": its kind (probes/probe_kinds.hpp) decides which fields it may have; a field
// of another kind is refused by finish() as a key nobody asked for.
ProbeSpec read_probe(JsonFields& p, const CaseSpec& spec) {
  ProbeSpec probe;
  probe.name = read_probe_name(p, spec.probes);
  probe.kind = find_probe_kind(p.name("kind", "wall_pressure", probe_kind_names()))->kind;
  probe.position = p.required_vector("position", spec.dimension);
  if (probe.kind == ProbeKind::wall_pressure) {
    probe.sensor_radius = p.number("sensor_radius", 0.0, 0.0, kHuge);
    probe.normal = p.vector("normal", spec.dimension, Vec3::Zero());
    if (probe.sensor_radius > 0.0 && !(probe.normal.norm() > 0.0)) {
      p.fail("normal", "missing or zero (a probe with a sensor_radius needs the wall's normal)");
    }
  } else {
    for (const char* key : {"sensor_radius", "normal"}) {
      if (p.has(key)) p.fail(key, "is a wall_pressure probe's field; a water_height probe takes name, kind and position");
    }
    // A gauge reads against gravity (water_height.hpp): it needs one.
    if (!(spec.physics.gravity.norm() > 0.0)) p.fail("kind", "water_height needs a nonzero physics.gravity (its vertical)");
    probe.up = -spec.physics.gravity.normalized();
    probe.spacing = spec.l0;
  }
  p.finish();
  return probe;
}

// Step and frame counts must fit the counters (and a frame list in memory): a dt of 1e-300 is
// a mistake in the case, not hours of computing.
void check_time_counts(const JsonFields& time, const TimeSpec& t) {
  constexpr double kMaxSteps = 1e12;
  constexpr double kMaxFrames = 1e6;
  const auto count = [](double x) {
    std::ostringstream text;
    text.precision(3);
    text << x;
    return text.str();
  };
  if (t.end / t.dt > kMaxSteps) time.fail("dt", "gives " + count(t.end / t.dt) + " steps to time.end, more than 1e12");
  if (t.end / t.output_interval > kMaxFrames) {
    time.fail("output_interval", "gives " + count(t.end / t.output_interval) + " frames to time.end, more than 1e6");
  }
}

// How the run protects itself: checkpoints (mps run --resume) and the size it may reach.
void read_run_control(JsonFields& root, CaseSpec& spec) {
  auto checkpoint = root.object("checkpoint");
  spec.checkpoint.every_steps = checkpoint.integer("every_steps", 0, 0, 1000000000);
  spec.checkpoint.every_minutes = checkpoint.number("every_minutes", spec.checkpoint.every_minutes, 0.0, 1e6);
  checkpoint.finish();
  auto limits = root.object("limits");
  spec.limits.max_particles = limits.number("max_particles", spec.limits.max_particles, 1.0, 1e12);
  spec.limits.max_memory_mb = limits.number("max_memory_mb", spec.limits.max_memory_mb, 0.0, 1e9);
  spec.limits.max_steps = limits.number("max_steps", spec.limits.max_steps, 1.0, 1e12);
  spec.limits.max_wall_minutes = limits.number("max_wall_minutes", spec.limits.max_wall_minutes, 0.0, 1e9);
  limits.finish();
  auto output = root.object("output");
  spec.output.fields = output.names("fields", OutputSpec::all_fields(), OutputSpec::all_fields());
  output.finish();
}

}  // namespace

nlohmann::json resolve_case_json(const CaseRequest& request) {
  nlohmann::json root = load_case_json(request.path);
  if (!root.is_object()) throw InputError(request.path + ": the case must be a JSON object");
  std::string preset = request.preset;
  if (preset.empty() && root.contains("preset") && root["preset"].is_string()) preset = root["preset"];
  if (!preset.empty()) {
    const Preset* p = find_preset(preset);
    if (!p) {
      std::string names;
      for (const auto& q : presets()) names += (names.empty() ? "" : ", ") + q.name;
      throw InputError("preset: unknown name '" + preset + "' (valid: " + names + ")");
    }
    root.merge_patch(p->patch);
    root["preset"] = preset;
  }
  for (const auto& assignment : request.overrides) apply_override(root, assignment);
  return root;
}

CaseSpec parse_case(const nlohmann::json& document, const std::string& source) {
  JsonFields root(document, "", source);
  CaseSpec spec;
  spec.name = root.text("name", "case");
  spec.preset = root.text("preset", "");
  if (const Preset* preset = find_preset(spec.preset)) spec.preset_stable_courant = preset->largest_stable_courant;
  root.text("description", "");
  spec.dimension = root.integer("dimension", 2, 2, 3);
  spec.l0 = root.required_number("l0", 0.0, 100.0, true);

  auto physics = root.object("physics");
  spec.physics.density = physics.number("density", spec.physics.density, 0.0, 1e5, true);
  spec.physics.viscosity = physics.number("viscosity", spec.physics.viscosity, 0.0, 1e3);
  const Vec3 default_gravity = spec.dimension == 3 ? Vec3(0, 0, -9.81) : Vec3(0, -9.81, 0);
  spec.physics.gravity = physics.vector("gravity", spec.dimension, default_gravity);
  spec.physics.gravity_ramp_time = physics.number("gravity_ramp_time", 0.0, 0.0, 1e6);
  physics.finish();

  auto time = root.object("time");
  spec.time.dt = time.required_number("dt", 0.0, 10.0, true);
  spec.time.end = time.required_number("end", 0.0, 1e6, true);
  spec.time.output_interval = time.number("output_interval", spec.time.end / 10.0, 0.0, kHuge, true);
  spec.time.probe_interval = time.number("probe_interval", 0.0, 0.0, kHuge);
  if (time.has("adaptive")) {
    auto adaptive = time.object("adaptive");
    spec.time.adaptive = true;
    spec.time.courant = adaptive.number("courant", spec.time.courant, 0.0, 1.0, true);
    spec.time.max_dt = adaptive.number("max_dt", spec.time.dt, 0.0, 10.0, true);
    adaptive.finish();
    // Probes at fixed intervals count steps, which an adaptive run does not have in advance.
    if (spec.time.probe_interval > 0.0) time.fail("probe_interval", "must be 0 (every step) with time.adaptive");
  }
  check_time_counts(time, spec.time);
  time.finish();

  read_geometry(root.object("geometry"), spec, source);
  read_solver(root.object("solver"), spec.solver);

  for (auto& p : root.objects("probes")) spec.probes.push_back(read_probe(p, spec));
  read_run_control(root, spec);
  root.finish();
  return spec;
}

CaseSpec read_case(const CaseRequest& request) { return parse_case(resolve_case_json(request), request.path); }

}  // namespace mps
