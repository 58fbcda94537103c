// A literal port of the chapter's classes: an array of Particle objects, each with its
// own CalcLoads and UpdateBodyEuler, and the free function CheckForCollisions, called in
// the order of UpdateSimulation. It is the oracle for the fast path (sim/step.h), which
// must give the same numbers in the same arithmetic, and the speed baseline.
//
// It follows the plan's arithmetic. With scalar = "listing" it writes the published
// program's expressions as the program writes them (float state; drag, wind and J/_TIMESTEP
// in double; dt passed as a float; Normalize's 1e-15f rule; the previous position
// starting at the origin), independently of the fast path's sim/listing.h. With "float"
// or "double" every expression is in that one type and pi is pi.
//
// Departures from the listing that cannot be avoided, with the reason:
// - constants come from the plan, not #defines, and an effect the scene leaves out is
//   skipped: the scene, not the program, says which effects exist (with every effect
//   present, as in both presets, nothing differs);
// - the wind may point along any direction; along +x, as in the listing, the force is
//   f·1 and f·0, the listing's numbers exactly;
// - fSpeed starts at |v0|: the listing's units start at rest, where both are 0, and it
//   has no initial velocities to take a speed from;
// - the ground "interpolation" divides 0 by 0 when the previous y is exactly on the
//   contact line; the listing would then set x to NaN, here the ratio is taken as 1,
//   because a NaN position ends a run (exit 3). The published program's runs of both
//   seeds the tests pin never reach that case.
#pragma once

#include <vector>

#include "sim/plan.h"

namespace eulerlab::book {

template <class T>
struct Vector {
    T x = T(0), y = T(0), z = T(0);
    T Magnitude() const;
    void Normalize(T tolerance);
    Vector& operator+=(const Vector& u) { x += u.x; y += u.y; z += u.z; return *this; }
    Vector& operator-=(const Vector& u) { x -= u.x; y -= u.y; z -= u.z; return *this; }
    Vector& operator*=(T s) { x *= s; y *= s; z *= s; return *this; }
};

template <class T>
struct Particle {
    T fMass = T(1);
    Vector<T> vPosition;
    Vector<T> vVelocity;
    T fSpeed = T(0);
    Vector<T> vForces;
    T fRadius = T(0.1);
    Vector<T> vGravity;
    Vector<T> vPreviousPosition;
    Vector<T> vImpactForces;
    bool bCollision = false;
};

// The chapter's globals (#defines and arrays), gathered in one object.
template <class T>
struct Simulation {
    const Plan<T>* plan = nullptr;
    std::vector<Particle<T>> Units;
    std::vector<Particle<T>> Obstacles;
    T timestep = T(0.1);        // dt as the step's arithmetic holds it (the listing: 0.1f)
    double timestep_wide = 0.1; // _TIMESTEP as a double (the listing's J/_TIMESTEP)
    bool listing = false;       // the published program's mixed arithmetic
    T rho_f = T(0), cd_f = T(0);  // listing: _AIRDENSITY and _DRAGCOEFFICIENT
    T tolerance = T(0);         // Normalize's tolerance: the listing's 1e-15f, else 0

    T impact_scale(T J) const;
    void CalcLoads(Particle<T>& p) const;
    static void UpdateBodyEuler(Particle<T>& p, T dt);
    bool CheckForCollisions(Particle<T>* p) const;
    void UpdateSimulation();
};

template <class T>
Simulation<T> make_simulation(const Plan<T>& plan);

// Positions and velocities of all units, for comparison with the fast path.
template <class T>
State<T> units_state(const Simulation<T>& sim);

extern template struct Simulation<float>;
extern template struct Simulation<double>;
extern template Simulation<float> make_simulation(const Plan<float>&);
extern template Simulation<double> make_simulation(const Plan<double>&);
extern template State<float> units_state(const Simulation<float>&);
extern template State<double> units_state(const Simulation<double>&);

}  // namespace eulerlab::book
