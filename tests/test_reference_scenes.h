// Scenes for the reference tests, built as Scene structs and compiled with
// compile_plan<double> (independent of the TOML loader).
#pragma once

#include <string>

#include "sim/scene_toml.h"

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

// The book-text preset (scenes/book-text.toml) in double, with its first `particles`
// particles: the shipped scene itself, not a copy of its numbers.
inline Scene book_text_scene(int particles, std::uint64_t seed = 1) {
    return load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-text.toml",
                           {"run.scalar=\"double\"", "particles.count=" + std::to_string(particles),
                            "run.seed=" + std::to_string(seed)});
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
