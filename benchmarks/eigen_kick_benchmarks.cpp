// The fused kick (sim/fused_kick.h) written as Eigen::Array expressions, against the hand
// loop, in one run (issue 11 item 4: keep the faster, say which). Not a test: run by hand,
//   build/benchmarks/eulerlab_eigen_kick_benchmarks
// Each benchmark runs the kick of the code preset mid-fall (its own arithmetic, listing,
// and in double) over one cache block of particles; before timing, the Eigen form is
// checked to give the hand loop's bits from the same state (SkipWithError otherwise).
//
// Eigen evaluates one assignment per pass over the arrays: the new vx needs the old vy
// (the speed), so it goes to a scratch array first, and the speed, its square root and
// the drag's division are formed twice, once per component. "Chunked" runs the same
// expressions on segments of 256 particles so that the passes stay in L1.
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstring>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sim/contacts.h"
#include "sim/fused_kick.h"
#include "sim/plan.h"
#include "sim/scene_toml.h"
#include "sim/step.h"
#include "sim/world.h"

namespace {

using namespace eulerlab;

constexpr long long kWarmSteps = 200;
constexpr long long kBlock = 2048;  // one cache block (sim/blocked_world.h)

template <class T>
using Arr = Eigen::Array<T, Eigen::Dynamic, 1>;
template <class T>
using Map = Eigen::Map<Arr<T>>;
template <class T>
using CMap = Eigen::Map<const Arr<T>>;

template <class T>
const Plan<T>& preset(const std::string& scalar) {
    static std::map<std::string, Plan<T>> plans;
    auto it = plans.find(scalar);
    if (it == plans.end()) {
        const Scene s = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-code.toml",
                                        {"particles.count=" + std::to_string(kBlock), "run.scalar=\"" + scalar + "\""});
        it = plans.emplace(scalar, compile_plan<T>(s)).first;
    }
    return it->second;
}

// The book's step up to its kick, 200 steps in: contacts have filled ix, iy and hit.
template <class T>
World<T> mid_fall(const std::string& scalar) {
    World<T> w = make_world(preset<T>(scalar), false);
    for (long long k = 0; k < kWarmSteps; ++k) step(w);
    discrete_contacts(w, w.t, static_cast<T>(w.plan->run.dt), w.plan->run.dt, true);
    return w;
}

// The kick of particles [b, b + n) as Eigen expressions, term by term in the hand loop's
// order (weight, drag, wind; the impact force where a contact responded).
template <class T>
void eigen_kick(World<T>& w, std::size_t b, std::size_t n, Arr<T>& nvx_scratch) {
    const Plan<T>& p = *w.plan;
    const T h = static_cast<T>(p.run.dt);
    const T gx = p.gravity->gx, gy = p.gravity->gy;
    const T wx = p.wind->dir_x, wy = p.wind->dir_y;
    Map<T> x(w.state.x.data() + b, n), y(w.state.y.data() + b, n);
    Map<T> vx(w.state.vx.data() + b, n), vy(w.state.vy.data() + b, n);
    Map<T> px(w.px.data() + b, n), py(w.py.data() + b, n);
    CMap<T> m(p.props.mass.data() + b, n), inv_m(p.props.inv_mass.data() + b, n);
    CMap<T> wind(p.wind->force.data() + b, n);
    CMap<T> ix(w.scratch.ix.data() + b, n), iy(w.scratch.iy.data() + b, n);
    const Eigen::Map<const Eigen::Array<unsigned char, Eigen::Dynamic, 1>> hit(w.scratch.hit.data() + b, n);
    const auto hitmask = hit != static_cast<unsigned char>(0);
    const auto speed = (vx * vx + vy * vy).sqrt();
    // Acceleration of one component from its drag term (dx: the unit direction's component).
    const auto accel = [&](const auto& drag, T g, T wdir, const auto& impact) {
        const auto load = (m * g + drag) + wind * wdir;
        const auto f = hitmask.select(impact, load);
        if (p.props.masses_powers_of_two) return Arr<T>(f * inv_m);
        return Arr<T>(f / m);
    };
    if constexpr (std::is_same_v<T, float>) {
        const listing::Constants& c = *p.listing;
        const Eigen::Map<const Arr<double>> area(c.area.data() + b, n);
        const auto sd = speed.template cast<double>();
        const auto mag = (c.half_rho * sd * sd * area * c.cd).template cast<float>();
        const auto len = (speed <= listing::tolerance).select(1.0f, speed);
        const auto ux = (0.0f - vx) / len, uy = (0.0f - vy) / len;
        const auto dx = (ux.abs() < listing::tolerance).select(0.0f, ux) * mag;
        const auto dy = (uy.abs() < listing::tolerance).select(0.0f, uy) * mag;
        nvx_scratch.head(n) = vx + accel(dx, gx, wx, ix) * h;
        vy = vy + accel(dy, gy, wy, iy) * h;
    } else {
        const T half_rho = p.drag->half_rho, cd = p.drag->cd;
        const auto mag = half_rho * speed * speed * CMap<T>(p.props.area.data() + b, n) * cd;
        const auto norm = (speed > T(0)).select(speed, T(1));
        nvx_scratch.head(n) = vx + accel((-vx / norm) * mag, gx, wx, ix) * h;
        vy = vy + accel((-vy / norm) * mag, gy, wy, iy) * h;
    }
    vx = nvx_scratch.head(n);
    px = x;
    py = y;
    x = x + vx * h;
    y = y + vy * h;
}

template <class T>
void eigen_kick_all(World<T>& w, std::size_t chunk, Arr<T>& scratch) {
    const std::size_t n = w.state.size();
    for (std::size_t b = 0; b < n; b += chunk) eigen_kick(w, b, std::min(chunk, n - b), scratch);
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// chunk 0: the hand loop; else the Eigen form on segments of that many particles.
template <class T>
void kick_benchmark(benchmark::State& st, const std::string& scalar, std::size_t chunk) {
    const World<T> start = mid_fall<T>(scalar);
    const T h = static_cast<T>(start.plan->run.dt);
    Arr<T> scratch(start.state.size());
    World<T> hand = start, eig = start;
    fused_kick_then_drift(hand, h, true, true);
    eigen_kick_all(eig, start.state.size(), scratch);
    const bool same = same_bits(hand.state.x, eig.state.x) && same_bits(hand.state.y, eig.state.y) &&
                      same_bits(hand.state.vx, eig.state.vx) && same_bits(hand.state.vy, eig.state.vy) &&
                      same_bits(hand.px, eig.px) && same_bits(hand.py, eig.py);
    if (!same) {
        st.SkipWithError("the Eigen kick does not give the hand loop's bits");
        return;
    }
    World<T> w = start;
    for (auto _ : st) {
        // The kick is the same work from any state: no reset, as in BM_Integrate.
        if (chunk == 0) fused_kick_then_drift(w, h, true, true);
        else eigen_kick_all(w, chunk, scratch);
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(st.iterations() * static_cast<long long>(start.state.size()));
}

void BM_KickHandListing(benchmark::State& st) { kick_benchmark<float>(st, "listing", 0); }
void BM_KickEigenListing(benchmark::State& st) { kick_benchmark<float>(st, "listing", kBlock); }
void BM_KickEigenChunkedListing(benchmark::State& st) { kick_benchmark<float>(st, "listing", 256); }
void BM_KickHandDouble(benchmark::State& st) { kick_benchmark<double>(st, "double", 0); }
void BM_KickEigenDouble(benchmark::State& st) { kick_benchmark<double>(st, "double", kBlock); }
void BM_KickEigenChunkedDouble(benchmark::State& st) { kick_benchmark<double>(st, "double", 256); }

BENCHMARK(BM_KickHandListing);
BENCHMARK(BM_KickEigenListing);
BENCHMARK(BM_KickEigenChunkedListing);
BENCHMARK(BM_KickHandDouble);
BENCHMARK(BM_KickEigenDouble);
BENCHMARK(BM_KickEigenChunkedDouble);

}  // namespace

BENCHMARK_MAIN();
