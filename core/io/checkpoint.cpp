#include "io/checkpoint.hpp"

#include "io/binary_record.hpp"

namespace mps {

namespace {

constexpr char kMagic[8] = {'M', 'P', 'S', 'C', 'K', 'P', 'T', '\0'};
// Bump when the layout below changes: an older file is then refused, not misread.
// 2: the statistics carry the adaptive time, dt and speed; 3: and the unconverged solves; 4: and
// the unsettled collision steps; 5: the particles' ids (their order, reordered by cell, is the run's)
constexpr std::uint32_t kVersion = 5;

void put_particles(BinaryRecordWriter& out, const Particles& p) {
  out.put<std::int32_t>(p.dimension);
  out.put_array(p.position);
  out.put_array(p.velocity);
  out.put_array(p.pressure);
  out.put_array(p.number_density);
  out.put_array(p.type);
  out.put_array(p.free_surface);
  out.put_array(p.id);
}

// The ids must be 0 .. n-1, each once: the output and the probes look particles up by id.
bool is_permutation_of_indices(const std::vector<std::int32_t>& id) {
  std::vector<std::uint8_t> seen(id.size(), 0);
  for (const std::int32_t i : id) {
    if (i < 0 || static_cast<std::size_t>(i) >= id.size() || seen[static_cast<std::size_t>(i)]) return false;
    seen[static_cast<std::size_t>(i)] = 1;
  }
  return true;
}

Particles get_particles(BinaryRecordReader& in) {
  Particles p;
  p.dimension = in.get<std::int32_t>();
  p.position = in.get_array<Vec3>();
  p.velocity = in.get_array<Vec3>();
  p.pressure = in.get_array<double>();
  p.number_density = in.get_array<double>();
  p.type = in.get_array<ParticleType>();
  p.free_surface = in.get_array<std::uint8_t>();
  p.id = in.get_array<std::int32_t>();
  const std::size_t n = p.position.size();
  if (p.velocity.size() != n || p.pressure.size() != n || p.number_density.size() != n || p.type.size() != n ||
      p.free_surface.size() != n || p.id.size() != n) {
    in.fail("the particle arrays differ in length");
  }
  if (!is_permutation_of_indices(p.id)) in.fail("the particle ids are not 0 to n-1, each once");
  for (const ParticleType t : p.type) {
    if (static_cast<int>(t) > static_cast<int>(ParticleType::lost)) in.fail("a particle has an unknown type");
  }
  return p;
}

void put_statistics(BinaryRecordWriter& out, const RunStatistics& s) {
  out.put<std::int64_t>(s.steps);
  out.put(s.courant);
  out.put(s.max_courant);
  out.put<std::int64_t>(s.solver_iterations_total);
  out.put<std::int32_t>(s.solver_iterations_max);
  out.put<std::int32_t>(s.solver_iterations_last);
  out.put<std::int64_t>(s.particles_lost);
  out.put(s.time);
  out.put(s.dt);
  out.put(s.max_speed);
  out.put<std::int64_t>(s.unconverged_solves);
  out.put(s.worst_unconverged_residual);
  out.put<std::int64_t>(s.worst_unconverged_step);
  out.put<std::int64_t>(s.unsettled_collision_steps);
  out.put<std::int64_t>(s.first_unsettled_collision_step);
}

RunStatistics get_statistics(BinaryRecordReader& in) {
  RunStatistics s;
  s.steps = in.get<std::int64_t>();
  s.courant = in.get<double>();
  s.max_courant = in.get<double>();
  s.solver_iterations_total = in.get<std::int64_t>();
  s.solver_iterations_max = in.get<std::int32_t>();
  s.solver_iterations_last = in.get<std::int32_t>();
  s.particles_lost = in.get<std::int64_t>();
  s.time = in.get<double>();
  s.dt = in.get<double>();
  s.max_speed = in.get<double>();
  s.unconverged_solves = in.get<std::int64_t>();
  s.worst_unconverged_residual = in.get<double>();
  s.worst_unconverged_step = in.get<std::int64_t>();
  s.unsettled_collision_steps = in.get<std::int64_t>();
  s.first_unsettled_collision_step = in.get<std::int64_t>();
  if (s.steps < 0 || s.unconverged_solves < 0 || s.unsettled_collision_steps < 0)
    in.fail("a negative step, solve or collision count");
  return s;
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& checkpoint) {
  const SimulationState& state = checkpoint.simulation;
  BinaryRecordWriter out;
  put_particles(out, state.particles);
  put_statistics(out, state.statistics);
  out.put<std::uint64_t>(state.phase_seconds.size());
  for (const auto& [phase, seconds] : state.phase_seconds) {
    out.put_text(phase);
    out.put(seconds);
  }
  out.put<std::uint64_t>(state.model_fields.size());
  for (const auto& [model, fields] : state.model_fields) {
    out.put_text(model);
    out.put<std::uint64_t>(fields.size());
    for (const auto& field : fields) out.put_array(field);
  }
  out.put_text(checkpoint.front_end);
  out.save(path, kMagic, kVersion);
}

Checkpoint read_checkpoint(const std::string& path) {
  BinaryRecordReader in(path, kMagic, kVersion);
  Checkpoint checkpoint;
  SimulationState& state = checkpoint.simulation;
  state.particles = get_particles(in);
  state.statistics = get_statistics(in);
  const auto phases = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < phases; ++k) {
    std::string phase = in.get_text();
    state.phase_seconds[phase] = in.get<double>();
  }
  const auto models = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < models; ++k) {
    std::string model = in.get_text();
    const auto count = in.get<std::uint64_t>();
    auto& fields = state.model_fields[model];
    for (std::uint64_t f = 0; f < count; ++f) fields.push_back(in.get_array<double>());
  }
  checkpoint.front_end = in.get_text();
  in.finish();
  return checkpoint;
}

}  // namespace mps
