// The case model: everything a run needs, as plain values, after the case file
// was read and checked (case_reader.hpp). Vectors of 2D cases have z = 0.
#pragma once
#include <string>
#include <vector>

#include "model/particles.hpp"

namespace mps {

// A closed-bottom box whose inside holds the fluid; its walls are lattice
// points outside the inner box, wall_layers deep, then dummy_layers more.
struct TankSpec {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  int wall_layers = 2;
  int dummy_layers = 2;
  bool open_top = true;
};

// A solid block: its outer wall_layers of lattice points are wall particles,
// the next dummy_layers are dummies, the core is empty.
struct SolidBoxSpec {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  int wall_layers = 2;
  int dummy_layers = 2;
};

struct FluidBoxSpec {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
};

// A shape from a file (STL, OBJ, PLY, STEP, IGES, BREP; a gmsh .geo in 2D) or a
// 2D polygon, placed in the case: x_case = R(rotate_deg) (scale x_file) + translate,
// R rotating about x, then y, then z (2D: about z only). geometry/ reads it;
// core only carries it (build_particles refuses cases that have such shapes).
struct ShapeSource {
  std::string file;            // absolute, or made so from the case file's folder
  std::vector<Vec3> polygon;   // 2D outline, when there is no file
  double scale = 1.0;          // units included (mm: 0.001)
  Vec3 translate = Vec3::Zero();
  Vec3 rotate_deg = Vec3::Zero();
  bool repair = false;         // mend holes and self-intersections instead of refusing them
  std::string where;           // "case.json: geometry.solids.0", for messages
};

// A solid shape: lattice points inside it at depth [0, wall_layers l0) from its
// surface are wall particles, the next dummy_layers l0 dummies.
struct MeshSolidSpec {
  ShapeSource shape;
  int wall_layers = 2;
  int dummy_layers = 2;
};

// A closed shape filled with fluid (minus the solids).
struct MeshFluidSpec {
  ShapeSource shape;
  Vec3 velocity = Vec3::Zero();
};

// What a probe reads (the one list of kinds with their names: probes/probe_kinds.hpp).
enum class ProbeKind { wall_pressure, water_height };

// A wall_pressure probe reads the pressure of the wall particle nearest its point; with a sensor
// radius > 0 it also reports what a sensor face of that radius, lying in the wall with the given
// normal, sees (probes.hpp). A water_height probe reads the free-surface height above its point
// (probes/water_height.hpp).
struct ProbeSpec {
  std::string name;
  ProbeKind kind = ProbeKind::wall_pressure;
  Vec3 position = Vec3::Zero();
  double sensor_radius = 0.0;
  Vec3 normal = Vec3::Zero();  // the wall's normal at the sensor; needed with a sensor radius
  // water_height: the unit vector against gravity and the case's l0 (the gauge's column and gap).
  Vec3 up = Vec3::Zero();
  double spacing = 0.0;
};

struct LinearSolverSpec {
  std::string name = "cg";
  std::string preconditioner = "jacobi";
  double coarse_cell = 3.0;  // two_level_aggregation: side of an aggregate's cell [l0]
  double tolerance = 1e-8;
  int max_iterations = 2000;
  bool warm_start = true;
  // A solve that misses its tolerance: "stop" the run there (exit 1), or "warn": count it and go on.
  std::string on_unconverged = "stop";
};

// Interaction radii in units of l0 (EQUATIONS.md section A).
struct RadiiSpec {
  double number_density = 2.1;
  double gradient = 2.1;
  double laplacian = 4.0;
};

struct SolverSpec {
  std::string kernel = "koshizuka";
  std::string gradient = "pmin";
  std::string laplacian = "standard";
  std::string pressure = "pnd";
  std::string lambda = "standard";
  std::string free_surface = "pnd_beta";
  double beta = 0.97;              // eq. 31
  std::string turbulence = "none";
  std::string collision = "none";
  std::string wall_pressure = "solved";
  // The Poisson equation's first-moment term (poisson_pressure.hpp): "none" (eq. 14 as printed) or
  // "hydrostatic".
  std::string poisson_moment = "none";
  double collision_distance = 0.5;  // in l0 ([mps.c])
  double restitution = 0.2;         // [mps.c]
  // gamma of the PND source. Eq. 25 as printed has 1; measured here, gamma = 1 lets a still
  // 2D tank (l0 = 0.02 m, dt = 2 ms) blow up within 1.5 s, gamma = 0.2 ([mps.c]) keeps it still.
  double relaxation = 0.2;
  double compressibility = 0.45e-9;  // alpha [1/Pa], water's; keeps clusters without a free surface solvable
  // gamma of the number-density term of the divergence sources (eqs. 27-28; 0.01-0.05 in Lee 2011).
  double gamma = 0.01;
  // c0 [m/s] of the equation of state (eq. 29); 10 sqrt(g H) of a 0.6 m column is 24 m/s.
  double sound_speed = 20.0;
  RadiiSpec radii;
  LinearSolverSpec linear_solver;
  // Every this many steps the particles are sorted by cell for locality (cell_order.hpp): the scene
  // as built, then before steps K, 2K, ...; 0: never. Results change by round-off only. Off by
  // default: on the 2D dam break, which fits in the cache, 50 gained nothing measurable
  // (docs/performance.md, "Particles reordered by cell").
  int reorder_interval = 0;
};

struct PhysicsSpec {
  double density = 1000.0;
  double viscosity = 1.0e-6;
  Vec3 gravity = Vec3(0.0, -9.81, 0.0);
  double gravity_ramp_time = 0.0;  // [s]; gravity reaches its full value smoothly over it (gravity_ramp.hpp)
};

struct TimeSpec {
  double dt = 1e-3;
  double end = 1.0;
  double output_interval = 0.1;
  double probe_interval = 0.0;  // 0: every step
  // time.adaptive: dt = min(max_dt, courant l0 / u_max, the viscous and acoustic bounds) each
  // step, the step before an output time shortened to land on it; dt is then the first step.
  bool adaptive = false;
  double courant = 0.2;
  double max_dt = 0.0;  // 0: time.dt
};

// When `mps run` writes a checkpoint (besides on SIGINT / SIGTERM); 0 turns a rule off.
struct CheckpointSpec {
  long every_steps = 0;
  double every_minutes = 10.0;  // an hour-long run loses at most ten minutes to a crash
};

// A case above these is refused before its particles are built (run_limits.hpp).
struct LimitsSpec {
  double max_particles = 50e6;
  double max_memory_mb = 0.0;  // 0: 80 % of the machine's memory
  double max_steps = 1e9;      // time.end / dt (with time.adaptive, end / max_dt: the fewest it can take)
  // Wall time one `mps run` (or one --resume) may take before it checkpoints and stops, as a
  // batch job's time slot asks; 0: none.
  double max_wall_minutes = 0.0;
};

// What a frame holds: the point arrays of DESIGN.md, all of them unless the case names fewer.
struct OutputSpec {
  static const std::vector<std::string>& all_fields() {
    static const std::vector<std::string> fields = {"pressure", "velocity", "type", "number_density",
                                                    "free_surface"};
    return fields;
  }
  std::vector<std::string> fields = all_fields();
};

struct CaseSpec {
  std::string name;
  std::string preset;                   // "" when the case's own solver choices are run
  double preset_stable_courant = 0.0;   // the preset's largest stable C (io/presets.hpp); 0: none
  int dimension = 2;
  double l0 = 0.01;
  PhysicsSpec physics;
  TimeSpec time;
  std::vector<TankSpec> tanks;
  std::vector<SolidBoxSpec> solid_boxes;
  std::vector<FluidBoxSpec> fluid_boxes;
  std::vector<MeshSolidSpec> mesh_solids;   // geometry.solids
  std::vector<MeshFluidSpec> mesh_fluids;   // geometry.fluid_meshes
  // Wall and dummy particles are kept only inside this box (where the fluid can reach).
  bool has_region_of_interest = false;
  Vec3 region_min = Vec3::Zero();
  Vec3 region_max = Vec3::Zero();
  std::vector<ProbeSpec> probes;
  SolverSpec solver;
  bool has_domain = false;
  Vec3 domain_min = Vec3::Zero();
  Vec3 domain_max = Vec3::Zero();
  CheckpointSpec checkpoint;
  LimitsSpec limits;
  OutputSpec output;
};

}  // namespace mps
