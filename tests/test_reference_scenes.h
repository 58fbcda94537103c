// Scenes for the reference tests, built as Scene structs and compiled with
// compile_plan<double> (independent of the TOML loader).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/scene.h"

namespace eulerlab::testing {

// A closed world (no wrap) with no effects and no particles.
inline Scene bare_scene() {
    Scene s;
    s.world.wrap_x = false;
    s.world.wrap_y = false;
    s.run.scalar = ScalarKind::f64;
    return s;
}

inline ParticleDef particle_at(double x, double y, double vx = 0.0, double vy = 0.0) {
    ParticleDef p;
    p.position = {x, y};
    p.velocity = {vx, vy};
    return p;
}

inline ObstacleDef obstacle_at(double x, double y, double radius, double mass, double e) {
    ObstacleDef o;
    o.center = {x, y};
    o.radius = radius;
    o.mass = mass;
    o.restitution = e;
    return o;
}

// The book-text preset's physics (DESIGN.md §1): gravity, drag, book wind 10 m/s, ground
// e = 0.6, 15 obstacles of radius 20 and mass 100 in x [312, 712], y [120, 304],
// particles spawned in x [412, 612], y [384, 434], integer coordinates, wrap x and y.
inline Scene book_text_scene(int particles, std::uint64_t seed = 1) {
    Scene s;
    s.world.wrap_x = true;
    s.world.wrap_y = true;
    s.run.seed = seed;
    s.run.scalar = ScalarKind::f64;
    s.run.t_end = 30.0;
    ParticleGroupDef g;
    g.count = particles;
    g.spawn_min = {412.0, 384.0};
    g.spawn_max = {612.0, 434.0};
    g.integer_spawn = true;
    s.particles = g;
    s.gravity = GravityDef{};
    s.drag = DragDef{};
    s.wind = WindDef{};
    s.ground = GroundDef{};
    ObstacleGroupDef o;
    o.count = 15;
    o.integer_spawn = true;
    s.obstacles = o;
    return s;
}

inline ReferenceOptions options_for(ReferenceSolver solver, double rtol = 1e-10, double atol = 1e-12) {
    ReferenceOptions o;
    o.solver = solver;
    o.rtol = rtol;
    o.atol = atol;
    return o;
}

inline std::string solver_name(ReferenceSolver s) { return to_string(s); }

}  // namespace eulerlab::testing
