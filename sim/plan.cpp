#include "sim/plan.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "sim/forces.h"
#include "sim/libc_rand.h"
#include "sim/listing.h"
#include "sim/rng.h"

namespace eulerlab {

namespace {

// Whether every element has the first one's bits (true for none or one).
template <class V>
bool all_same_bits(const V& v) {
    return std::all_of(v.begin(), v.end(), [&v](const auto& e) { return std::memcmp(&e, &v.front(), sizeof e) == 0; });
}

template <class T>
bool uniform_properties(const Plan<T>& plan) {
    return all_same_bits(plan.props.mass) && all_same_bits(plan.props.inv_mass) && all_same_bits(plan.props.radius) &&
           all_same_bits(plan.props.area) && (!plan.wind || all_same_bits(plan.wind->force)) &&
           (!plan.listing || all_same_bits(plan.listing->area));
}

// The book's GetRandomNumber(min, max) gives integers in [min, max]; the real-valued
// variant is uniform in [min, max).
double spawn_coordinate(Rng& rng, double lo, double hi, bool integer) {
    if (integer) {
        return static_cast<double>(rng.uniform_int(static_cast<std::int64_t>(std::ceil(lo)),
                                                   static_cast<std::int64_t>(std::floor(hi))));
    }
    return rng.uniform_real(lo, hi);
}

// The published program's Initialize: srand(seed) inside a first GetRandomNumber call,
// whose own draw is thrown away; then x and y of each unit, then x and y of each
// obstacle. A unit's height is drawn from the top down (_WINHEIGHT - GetRandomNumber(a, b)),
// which is spawn_max.y minus a draw in [0, span]; everything else is min plus a draw.
struct LibcDraws {
    explicit LibcDraws(std::uint64_t seed) : rand(static_cast<std::uint32_t>(seed)) { rand.next(); }
    // GetRandomNumber(lo, hi) on the scene's whole-number bounds (checked by the loader).
    double number(double lo, double hi) {
        return double(rand.listing_number(static_cast<std::int64_t>(lo), static_cast<std::int64_t>(hi)));
    }
    Vec2d particle(const ParticleGroupDef& g) {
        const double x = number(g.spawn_min.x, g.spawn_max.x);
        return {x, g.spawn_max.y - number(0.0, g.spawn_max.y - g.spawn_min.y)};
    }
    Vec2d obstacle(const ObstacleGroupDef& g) {
        const double x = number(g.region_min.x, g.region_max.x);
        return {x, number(g.region_min.y, g.region_max.y)};
    }
    LibcRand rand;
};

}  // namespace

Layout make_layout(const Scene& scene) {
    Layout out;
    const bool libc = (scene.particles && scene.particles->generator == GeneratorKind::libc) ||
                      (scene.obstacles && scene.obstacles->generator == GeneratorKind::libc);
    std::optional<LibcDraws> draws;
    if (libc) draws.emplace(scene.run.seed);
    for (const ParticleDef& p : scene.particle) {
        out.particle_position.push_back(p.position);
        out.particle_velocity.push_back(p.velocity);
        out.particle_mass.push_back(p.mass);
        out.particle_radius.push_back(p.radius);
    }
    if (scene.particles) {
        const ParticleGroupDef& g = *scene.particles;
        Rng rng = make_rng(scene.run.seed, RngStream::particles);
        for (int i = 0; i < g.count; ++i) {
            if (g.generator == GeneratorKind::libc) {
                out.particle_position.push_back(draws->particle(g));
            } else {
                // x first, then y, as the book's Initialize does.
                const double x = spawn_coordinate(rng, g.spawn_min.x, g.spawn_max.x, g.integer_spawn);
                const double y = spawn_coordinate(rng, g.spawn_min.y, g.spawn_max.y, g.integer_spawn);
                out.particle_position.push_back({x, y});
            }
            out.particle_velocity.push_back(g.velocity);
            out.particle_mass.push_back(g.mass);
            out.particle_radius.push_back(g.radius);
        }
    }
    for (const ObstacleDef& o : scene.obstacle) {
        out.obstacle_center.push_back(o.center);
        out.obstacle_radius.push_back(o.radius);
        out.obstacle_mass.push_back(o.mass);
        out.obstacle_restitution.push_back(o.restitution);
        out.obstacle_tolerance.push_back(o.overlap_tolerance);
    }
    if (scene.obstacles) {
        const ObstacleGroupDef& g = *scene.obstacles;
        Rng rng = make_rng(scene.run.seed, RngStream::obstacles);
        for (int i = 0; i < g.count; ++i) {
            if (g.generator == GeneratorKind::libc) {
                out.obstacle_center.push_back(draws->obstacle(g));
            } else {
                const double x = spawn_coordinate(rng, g.region_min.x, g.region_max.x, g.integer_spawn);
                const double y = spawn_coordinate(rng, g.region_min.y, g.region_max.y, g.integer_spawn);
                out.obstacle_center.push_back({x, y});
            }
            out.obstacle_radius.push_back(g.radius);
            out.obstacle_mass.push_back(g.mass);
            out.obstacle_restitution.push_back(g.restitution);
            out.obstacle_tolerance.push_back(g.overlap_tolerance);
        }
    }
    return out;
}

template <class T>
Plan<T> compile_plan(const Scene& scene) {
    const Layout layout = make_layout(scene);
    Plan<T> plan;
    plan.world = scene.world;
    plan.run = scene.run;
    plan.response = effective_response(scene.run);

    const std::size_t n = layout.particle_position.size();
    plan.initial.resize(n);
    plan.props.mass.resize(n);
    plan.props.inv_mass.resize(n);
    plan.props.radius.resize(n);
    plan.props.area.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        plan.initial.x[i] = static_cast<T>(layout.particle_position[i].x);
        plan.initial.y[i] = static_cast<T>(layout.particle_position[i].y);
        plan.initial.vx[i] = static_cast<T>(layout.particle_velocity[i].x);
        plan.initial.vy[i] = static_cast<T>(layout.particle_velocity[i].y);
        const T m = static_cast<T>(layout.particle_mass[i]);
        const T r = static_cast<T>(layout.particle_radius[i]);
        plan.props.mass[i] = m;
        plan.props.inv_mass[i] = T(1) / m;
        plan.props.radius[i] = r;
        plan.props.area[i] = projected_area(r);
    }
    plan.props.masses_powers_of_two = std::all_of(plan.props.mass.begin(), plan.props.mass.end(), [](T m) {
        int e = 0;
        const T mantissa = std::frexp(m, &e);
        return std::isnormal(m) && std::isnormal(T(1) / m) && mantissa == T(0.5);
    });

    // Air properties are shared by drag and wind (the book uses one _AIRDENSITY and one
    // _DRAGCOEFFICIENT for both); the defaults are the book's when [drag] is absent.
    const DragDef air = scene.drag.value_or(DragDef{});
    const T half_rho = static_cast<T>(0.5) * static_cast<T>(air.air_density);
    const T cd = static_cast<T>(air.coefficient);

    if constexpr (std::is_same_v<T, float>) {
        if (scene.run.scalar == ScalarKind::listing) {
            // The listing's #defines are float (1.23f, 0.6f): promoted, not the decimal values.
            listing::Constants c;
            c.half_rho = 0.5 * double(static_cast<float>(air.air_density));
            c.cd = double(static_cast<float>(air.coefficient));
            c.dt = scene.run.dt;
            for (std::size_t i = 0; i < n; ++i) c.area.push_back(listing::area(plan.props.radius[i]));
            plan.listing = std::move(c);
        }
    }
    if (scene.gravity) {
        plan.gravity = GravityEffect<T>{static_cast<T>(scene.gravity->acceleration.x),
                                        static_cast<T>(scene.gravity->acceleration.y)};
    }
    if (scene.drag) plan.drag = DragEffect<T>{half_rho, cd};
    if (scene.wind) {
        WindEffect<T> w;
        w.model = scene.wind->model;
        w.speed = static_cast<T>(scene.wind->speed);
        const double dl = std::hypot(scene.wind->direction.x, scene.wind->direction.y);
        w.dir_x = static_cast<T>(scene.wind->direction.x / dl);
        w.dir_y = static_cast<T>(scene.wind->direction.y / dl);
        w.half_rho = half_rho;
        w.cd = cd;
        if (w.model == WindModel::book) {
            w.force.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                if constexpr (std::is_same_v<T, float>) {
                    if (plan.listing) {
                        w.force[i] = listing::aero_magnitude(*plan.listing, w.speed, plan.listing->area[i]);
                        continue;
                    }
                }
                w.force[i] = book_wind_magnitude(half_rho, w.speed, plan.props.area[i], cd);
            }
        }
        plan.wind = std::move(w);
    }
    if (scene.ground) {
        plan.ground = GroundEffect<T>{static_cast<T>(scene.ground->y),
                                      static_cast<T>(scene.ground->restitution)};
    }
    plan.props.uniform = uniform_properties(plan);
    const std::size_t no = layout.obstacle_center.size();
    for (std::size_t k = 0; k < no; ++k) {
        plan.obstacles.cx.push_back(static_cast<T>(layout.obstacle_center[k].x));
        plan.obstacles.cy.push_back(static_cast<T>(layout.obstacle_center[k].y));
        plan.obstacles.radius.push_back(static_cast<T>(layout.obstacle_radius[k]));
        // 1/inf = 0: an infinitely heavy obstacle drops out of the impulse denominator.
        plan.obstacles.inv_mass.push_back(T(1) / static_cast<T>(layout.obstacle_mass[k]));
        plan.obstacles.restitution.push_back(static_cast<T>(layout.obstacle_restitution[k]));
        plan.obstacles.tolerance.push_back(static_cast<T>(layout.obstacle_tolerance[k]));
    }
    return plan;
}

namespace {

template <class V>
void keep_range(V& v, std::size_t begin, std::size_t end) {
    v = V(v.begin() + static_cast<std::ptrdiff_t>(begin), v.begin() + static_cast<std::ptrdiff_t>(end));
}

}  // namespace

template <class T>
Plan<T> slice_plan(const Plan<T>& plan, std::size_t begin, std::size_t end) {
    Plan<T> p = plan;
    for (std::vector<T>* v : {&p.props.mass, &p.props.inv_mass, &p.props.radius, &p.props.area, &p.initial.x,
                              &p.initial.y, &p.initial.vx, &p.initial.vy})
        keep_range(*v, begin, end);
    if (p.wind) keep_range(p.wind->force, begin, end);
    if (p.listing) keep_range(p.listing->area, begin, end);
    p.props.uniform = uniform_properties(p);
    return p;
}

template Plan<float> slice_plan(const Plan<float>&, std::size_t, std::size_t);
template Plan<double> slice_plan(const Plan<double>&, std::size_t, std::size_t);
template Plan<float> compile_plan<float>(const Scene&);
template Plan<double> compile_plan<double>(const Scene&);

}  // namespace eulerlab
