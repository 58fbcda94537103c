// Scene definition: what a scene file says, before it is compiled into a plan.
// Plain structs with units and defaults on every field (CONTRACT.md, "Scene files").
// An optional table that is empty is an effect the scene does not simulate.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace eulerlab {

struct Vec2d {
    double x = 0.0;
    double y = 0.0;
};

enum class IntegratorKind {
    book,        // the chapter's whole step: contacts, loads, semi-implicit Euler, wrap
    euler,       // explicit (forward) Euler: position advanced with the old velocity
    symplectic,  // semi-implicit Euler without the book's quirks
    heun,        // improved Euler (chapter 7)
    rk4,         // classical Runge-Kutta (chapter 7)
    adaptive,    // chapter 7's step doubling around semi-implicit Euler
    implicit,    // semi-implicit Euler with the drag term solved implicitly: stable at any dt
    substep,     // semi-implicit Euler in substeps below the drag time scale m/(k|v|)
};
enum class CollisionMode { discrete, swept, split };
enum class ResponseMode { force, impulse };
// listing: float state with the published program's own mixed float/double expressions
// (sim/listing.h), bit for bit; f32 and f64: the suite's clean arithmetics, one type throughout.
enum class ScalarKind { listing, f32, f64 };
// The type the state is stored in: float for listing and f32.
inline bool stored_as_float(ScalarKind k) { return k != ScalarKind::f64; }
// Random placements: the suite's seeded generator, or glibc's rand() after srand(seed)
// with the listing's draws (sim/libc_rand.h).
enum class GeneratorKind { suite, libc };
enum class WindModel { book, relative };

// What the other loads do on a step whose contact acts as the one-step force J/dt
// (response "force"): the book drops them (only the impact force acts), "keep" adds the
// impact force to them. A study switch for the error budget; the book's step is "drop".
enum class ContactLoads { drop, keep };

struct WorldDef {
    double width = 1024.0;   // m
    double height = 768.0;   // m
    bool wrap_x = true;      // x wraps at the window edges, as in the book
    bool wrap_y = false;
};

struct RunDef {
    IntegratorKind integrator = IntegratorKind::book;
    double dt = 0.1;                          // s
    double t_end = 30.0;                      // s
    ScalarKind scalar = ScalarKind::listing;  // the book's program computes in float, with double parts
    CollisionMode collisions = CollisionMode::discrete;
    std::optional<ResponseMode> response;     // unset: force for book, impulse otherwise
    std::uint64_t seed = 1;                   // the generator behind every random placement
    double adaptive_tolerance = 1e-3;         // m and m/s: step-doubling absolute tolerance (adaptive_atol)
    double adaptive_rtol = 0.0;               // step-doubling relative tolerance (adaptive)
    double substep_safety = 0.5;              // substep: h <= safety * m/(k|v|) (1 = linear limit/2)
    ContactLoads contact_loads = ContactLoads::drop;  // loads on a one-step-force contact step
    int threads = 0;                          // worker threads; 0: the machine's cores (sim/blocked_world.h)
};

struct ParticleGroupDef {
    int count = 1000;
    double mass = 1.0;                        // kg
    double radius = 0.1;                      // m
    Vec2d spawn_min{412.0, 718.0};            // m
    Vec2d spawn_max{612.0, 768.0};            // m
    bool integer_spawn = false;               // true: integer coordinates, as the book's generator
    GeneratorKind generator = GeneratorKind::suite;  // libc: integers drawn as the listing draws them
    Vec2d velocity{0.0, 0.0};                 // m/s
};

struct ParticleDef {
    Vec2d position{512.0, 500.0};             // m
    Vec2d velocity{0.0, 0.0};                 // m/s
    double mass = 1.0;                        // kg
    double radius = 0.1;                      // m
};

struct GravityDef {
    Vec2d acceleration{0.0, -9.8};            // m/s²
};

struct DragDef {
    double air_density = 1.23;                // kg/m³
    double coefficient = 0.6;                 // dimensionless Cd
};

struct WindDef {
    double speed = 10.0;                      // m/s
    Vec2d direction{1.0, 0.0};                // normalised when the plan is built
    WindModel model = WindModel::book;
    // Air density and Cd come from [drag] when present, else these defaults (the book's values).
};

struct GroundDef {
    double y = 100.0;                         // m
    double restitution = 0.6;
};

struct ObstacleGroupDef {
    int count = 15;
    double radius = 20.0;                     // m
    double mass = 100.0;                      // kg; +inf: immovable in the impulse too
    double restitution = 0.6;
    double overlap_tolerance = 0.0;           // m; the book's code uses 1.0
    Vec2d region_min{312.0, 120.0};           // m
    Vec2d region_max{712.0, 304.0};           // m
    bool integer_spawn = true;                // the book's generator gives integers
    GeneratorKind generator = GeneratorKind::suite;  // libc: integers drawn as the listing draws them
};

struct ObstacleDef {
    Vec2d center{512.0, 200.0};               // m
    double radius = 20.0;                     // m
    double mass = 100.0;                      // kg
    double restitution = 0.6;
    double overlap_tolerance = 0.0;           // m
};

struct Scene {
    std::string source;                       // file the scene came from (for messages)
    WorldDef world;
    RunDef run;
    std::optional<ParticleGroupDef> particles;
    std::vector<ParticleDef> particle;        // explicit particles: ids 0..n-1
    std::optional<GravityDef> gravity;
    std::optional<DragDef> drag;
    std::optional<WindDef> wind;
    std::optional<GroundDef> ground;
    std::optional<ObstacleGroupDef> obstacles;
    std::vector<ObstacleDef> obstacle;        // explicit obstacles: ids 0..n-1
};

// A scene built in code rather than read from a file (tests, studies): nothing in it,
// no wrap-around, double arithmetic. (A scene file's defaults are the book's window,
// with x wrapping and float arithmetic.)
inline Scene bare_scene(std::string source) {
    Scene s;
    s.source = std::move(source);
    s.world.wrap_x = false;
    s.world.wrap_y = false;
    s.run.scalar = ScalarKind::f64;
    return s;
}

// Adds one explicit particle; returns its id.
inline std::size_t add_particle(Scene& s, Vec2d position, Vec2d velocity, double mass = 1.0, double radius = 0.1) {
    ParticleDef p;
    p.position = position;
    p.velocity = velocity;
    p.mass = mass;
    p.radius = radius;
    s.particle.push_back(p);
    return s.particle.size() - 1;
}

// The response a run uses: the scene's, or the integrator's default.
inline ResponseMode effective_response(const RunDef& run) {
    if (run.response) return *run.response;
    return run.integrator == IntegratorKind::book ? ResponseMode::force : ResponseMode::impulse;
}

const char* to_string(IntegratorKind k);
const char* to_string(CollisionMode k);
const char* to_string(ResponseMode k);
const char* to_string(ScalarKind k);
const char* to_string(WindModel k);
const char* to_string(GeneratorKind k);
std::optional<IntegratorKind> parse_integrator(const std::string& s);
std::optional<CollisionMode> parse_collisions(const std::string& s);
std::optional<ResponseMode> parse_response(const std::string& s);
std::optional<ScalarKind> parse_scalar(const std::string& s);
std::optional<WindModel> parse_wind_model(const std::string& s);
std::optional<GeneratorKind> parse_generator(const std::string& s);
const char* to_string(ContactLoads k);
std::optional<ContactLoads> parse_contact_loads(const std::string& s);

}  // namespace eulerlab
