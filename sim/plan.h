// A scene compiled into a plan: the particles and obstacles laid out (from the seeded
// generator), and only the effects the scene asked for. The step loop runs the plan's
// stages and nothing else, so an absent effect is never computed or tested per particle.
// The same plan (in double) drives the reference solver.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sim/listing.h"
#include "sim/scene.h"

namespace eulerlab {

// Hot state, structure of arrays so that the stages vectorise. Index = particle id.
template <class T>
struct State {
    std::vector<T> x, y;     // m
    std::vector<T> vx, vy;   // m/s
    std::size_t size() const { return x.size(); }
    void resize(std::size_t n) { x.resize(n); y.resize(n); vx.resize(n); vy.resize(n); }
};

// Per-particle properties, beside the state and never written by a step.
template <class T>
struct Properties {
    std::vector<T> mass;      // kg
    std::vector<T> inv_mass;  // 1/kg
    std::vector<T> radius;    // m
    std::vector<T> area;      // m², pi r² as the book forms it
    // Every mass and its inverse a normal power of two (the presets' 1 kg): then f/m and
    // f·(1/m) are the same real number, rounded once, so the kick multiplies (same bits).
    bool masses_powers_of_two = false;
    // Every particle has the same bits in each of these arrays, in the book wind's force
    // and in the listing's area (as the presets' particles do): a loop may then read the
    // first particle's once (sim/fused_kick.cpp). Set by compile_plan and slice_plan;
    // code that edits the arrays of a compiled plan must clear it.
    bool uniform = false;
    std::size_t size() const { return mass.size(); }
};

// Static circular obstacles (they never move; their mass enters only the impulse).
template <class T>
struct Obstacles {
    std::vector<T> cx, cy;        // m
    std::vector<T> radius;        // m
    std::vector<T> inv_mass;      // 1/kg (0 for mass = inf)
    std::vector<T> restitution;
    std::vector<T> tolerance;     // m: overlap test is s <= tolerance
    std::size_t size() const { return cx.size(); }
};

template <class T>
struct GravityEffect { T gx, gy; };            // m/s²

template <class T>
struct DragEffect { T half_rho, cd; };          // ½ρ (kg/m³), Cd

template <class T>
struct WindEffect {
    WindModel model;
    T speed;                                    // m/s
    T dir_x, dir_y;                             // unit vector
    T half_rho, cd;
    std::vector<T> force;                       // book model: ½ρW²ACd per particle (N)
};

template <class T>
struct GroundEffect { T y, restitution; };      // m, -

template <class T>
struct Plan {
    WorldDef world;
    RunDef run;
    ResponseMode response = ResponseMode::force;
    Properties<T> props;
    State<T> initial;
    std::optional<GravityEffect<T>> gravity;
    std::optional<DragEffect<T>> drag;
    std::optional<WindEffect<T>> wind;
    std::optional<GroundEffect<T>> ground;
    Obstacles<T> obstacles;
    // Set for scalar = "listing" (float plans only): the constants the published program
    // holds in double; the force and contact stages then use its expressions.
    std::optional<listing::Constants> listing;

    std::size_t particle_count() const { return props.size(); }
    bool has_contacts() const { return ground.has_value() || obstacles.size() > 0; }
    // Aerodynamic drag acts (still air, or relative wind which is drag on v - w).
    bool has_aero_drag() const {
        return drag.has_value() || (wind && wind->model == WindModel::relative);
    }
};

// Positions drawn from the seeded generator, in double, so that the float and double
// plans of one scene hold the same layout.
struct Layout {
    std::vector<Vec2d> particle_position, particle_velocity;
    std::vector<double> particle_mass, particle_radius;
    std::vector<Vec2d> obstacle_center;
    std::vector<double> obstacle_radius, obstacle_mass, obstacle_restitution, obstacle_tolerance;
};

Layout make_layout(const Scene& scene);

template <class T>
Plan<T> compile_plan(const Scene& scene);

// The plan of particles [begin, end) alone: the same effects, obstacles and constants,
// every per-particle array cut to that range (a block of threads, one adaptive particle).
template <class T>
Plan<T> slice_plan(const Plan<T>& plan, std::size_t begin, std::size_t end);

extern template Plan<float> slice_plan(const Plan<float>&, std::size_t, std::size_t);
extern template Plan<double> slice_plan(const Plan<double>&, std::size_t, std::size_t);
extern template Plan<float> compile_plan<float>(const Scene&);
extern template Plan<double> compile_plan<double>(const Scene&);

}  // namespace eulerlab
