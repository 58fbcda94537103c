// A literal port of the chapter's classes: an array of Particle objects, each with its
// own CalcLoads and UpdateBodyEuler, and the free function CheckForCollisions, called in
// the order of UpdateSimulation. It is the oracle for the fast path (sim/step.h), which
// must give the same numbers in the same arithmetic, and the speed baseline.
//
// Where this port departs from the listing, on purpose:
// - every expression is evaluated in the scalar type T (the listing mixes in double
//   literals such as 0.5 and _TIMESTEP); pi is pi, not 3.14159;
// - constants come from the plan instead of #defines, and an effect the scene leaves
//   out is skipped (the listing always has all of them);
// - the wind may point along any direction (the listing's is +x);
// - fSpeed starts at |v0| (the listing's particles start at rest, where both are 0);
// - vPreviousPosition starts at the initial position, and the 0/0 of the ground
//   "interpolation" (previous y exactly on the contact line) takes the ratio as 1.
#pragma once

#include <vector>

#include "sim/plan.h"

namespace eulerlab::book {

template <class T>
struct Vector {
    T x = T(0), y = T(0), z = T(0);
    T Magnitude() const;
    void Normalize();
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
    T timestep = T(0.1);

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
