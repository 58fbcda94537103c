// The reference's cost-cutting internals against what they replace: the project's serial
// vector operations against the library's (bit for bit), and the merged root functions
// the SUNDIALS backends see against the per-function layout the driver and GSL use.
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "reference/geometry.h"
#include "reference/merged_roots.h"
#include "reference/particle_problem.h"
#include "reference/serial_ops.h"
#include "reference/sundials_common.h"
#include "test_reference_scenes.h"

namespace eulerlab {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Two vector families, the library's serial vector and the same with the project's
// operations, filled with the same values.
struct VectorPair {
    sundials::Context ctx;
    N_Vector lib[3], own[3];
    VectorPair() {
        for (int k = 0; k < 3; ++k) {
            lib[k] = N_VNew_Serial(4, ctx.ctx);
            own[k] = N_VNew_Serial(4, ctx.ctx);
            sundials::install_serial_ops(own[k]);
        }
    }
    ~VectorPair() {
        for (int k = 0; k < 3; ++k) {
            N_VDestroy(lib[k]);
            N_VDestroy(own[k]);
        }
    }
    void fill(std::mt19937_64& rng) {
        std::uniform_real_distribution<double> u(-10.0, 10.0);
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < 4; ++i) NV_Ith_S(lib[k], i) = NV_Ith_S(own[k], i) = u(rng);
    }
    // As fill, then sums that are exactly zero in the first three elements: x = -y, both
    // -0, and +0 with -0 (the sign of a zero result depends on how a sum is formed).
    void fill_with_zeros(std::mt19937_64& rng) {
        fill(rng);
        for (N_Vector* w : {lib, own}) {
            NV_Ith_S(w[1], 0) = -NV_Ith_S(w[0], 0);
            NV_Ith_S(w[0], 1) = NV_Ith_S(w[1], 1) = -0.0;
            NV_Ith_S(w[0], 2) = 0.0;
            NV_Ith_S(w[1], 2) = -0.0;
        }
    }
    void expect_same(const char* what) const {
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < 4; ++i)
                ASSERT_EQ(bits(NV_Ith_S(lib[k], i)), bits(NV_Ith_S(own[k], i))) << what << " vector " << k << " [" << i << "]";
    }
};

// Every coefficient case of N_VLinearSum (the library branches on a, b = ±1, a = ±b and
// on aliasing), the fused operations CVODE calls against the library's fallbacks, and the
// norms.
TEST(ReferenceSerialOps, SameBitsAsTheLibrary) {
    VectorPair v;
    std::mt19937_64 rng(20261217);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int trial = 0; trial < 200; ++trial) {
        const double r1 = u(rng), r2 = u(rng);
        const double cases[][2] = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}, {1, r2}, {r1, 1}, {-1, r2}, {r1, -1},
                                   {r1, r1}, {r1, -r1}, {r1, r2}, {0, r2}};
        for (const auto& c : cases) {
            for (int alias = 0; alias < 6; ++alias) {  // z separate, z = x, z = y; then with zeros
                if (alias < 3) v.fill(rng);
                else v.fill_with_zeros(rng);
                const int z = alias % 3;
                auto sum = [&](N_Vector* w) { N_VLinearSum(c[0], w[0], c[1], w[1], z == 0 ? w[2] : w[z - 1]); };
                sum(v.lib);
                sum(v.own);
                v.expect_same("N_VLinearSum");
            }
        }
        v.fill(rng);
        double coef[3] = {u(rng), 1.0, -1.0};
        N_VLinearCombination(3, coef, v.lib, v.lib[2]);  // z aliases the last input, as it may
        N_VLinearCombination(3, coef, v.own, v.own[2]);
        v.expect_same("N_VLinearCombination");
        N_Vector ylib[2] = {v.lib[1], v.lib[2]}, yown[2] = {v.own[1], v.own[2]};
        N_VScaleAddMulti(2, coef, v.lib[0], ylib, ylib);
        N_VScaleAddMulti(2, coef, v.own[0], yown, yown);
        v.expect_same("N_VScaleAddMulti");
        v.fill_with_zeros(rng);  // outputs apart from the sums' inputs (crossed), and zeros
        N_Vector zlib[2] = {v.lib[2], v.lib[1]}, zown[2] = {v.own[2], v.own[1]};
        N_VScaleAddMulti(2, coef, v.lib[0], ylib, zlib);
        N_VScaleAddMulti(2, coef, v.own[0], yown, zown);
        v.expect_same("N_VScaleAddMulti, crossed");
        N_VLinearCombination(3, coef, v.lib, v.lib[2]);
        N_VLinearCombination(3, coef, v.own, v.own[2]);
        v.expect_same("N_VLinearCombination, zeros");
        N_VScaleVectorArray(2, coef, ylib, ylib);
        N_VScaleVectorArray(2, coef, yown, yown);
        v.expect_same("N_VScaleVectorArray");
        N_VInv(v.lib[0], v.lib[1]);
        N_VInv(v.own[0], v.own[1]);
        N_VAbs(v.lib[1], v.lib[2]);
        N_VAbs(v.own[1], v.own[2]);
        N_VAddConst(v.lib[2], r1, v.lib[0]);
        N_VAddConst(v.own[2], r1, v.own[0]);
        v.expect_same("N_VInv, N_VAbs, N_VAddConst");
        v.fill(rng);
        EXPECT_EQ(bits(N_VWrmsNorm(v.lib[0], v.lib[1])), bits(N_VWrmsNorm(v.own[0], v.own[1])));
        EXPECT_EQ(bits(N_VMaxNorm(v.lib[0])), bits(N_VMaxNorm(v.own[0])));
        EXPECT_EQ(bits(N_VMin(v.lib[0])), bits(N_VMin(v.own[0])));
        EXPECT_EQ(bits(N_VDotProd(v.lib[0], v.lib[1])), bits(N_VDotProd(v.own[0], v.own[1])));
    }
}

// On book-text's first particles at states along random straight tracks: G is the
// minimum of the eligible per-boundary values, T the minimising boundary's rate (1 beyond
// the gate), H the minimum over those that start inside, the lift-off functions are the
// same, and a flagged G or H expands to exactly its boundaries at or below zero.
TEST(ReferenceMergedRoots, AgreeWithThePerFunctionLayout) {
    const Plan<double> plan = compile_plan<double>(testing::book_text_scene(5));
    const std::vector<Boundary> boundaries = plan_boundaries(plan);
    const int nb = static_cast<int>(boundaries.size());
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ux(300.0, 720.0), uy(100.2, 500.0), uv(-30.0, 30.0);
    int checked_t = 0, checked_g = 0, checked_h = 0;
    for (std::size_t id = 0; id < plan.particle_count(); ++id) {
        ParticleProblem p = make_problem(plan, id, boundaries, automatic_max_step(plan, 30.0), 30.0);
        for (int seg = 0; seg < 40; ++seg) {
            double y0[4];
            begin_segment(p, {ux(rng), uy(rng), uv(rng), uv(rng)}, ActiveSet{}, y0);
            std::vector<double> full(static_cast<std::size_t>(p.root_count()));
            std::vector<double> merged(static_cast<std::size_t>(merged_root_count(nb, p.shells)));
            for (double s : {0.0, 0.5, 1.0, 3.0}) {
                const double y[4] = {y0[2] * s, y0[3] * s, y0[2], y0[3]};
                ASSERT_TRUE(particle_roots(p, 0.0, y, full.data()));
                ASSERT_TRUE(particle_roots_merged(p, 0.0, y, merged.data()));
                double g_min = 1.0;
                int arg = -1;
                for (int b = 0; b < nb; ++b) {
                    if (p.masked[b] || p.merged_out[b]) continue;
                    if (arg < 0 || full[b] < g_min) {
                        g_min = full[b];
                        arg = b;
                    }
                }
                ASSERT_GE(arg, 0);
                EXPECT_EQ(merged[0], g_min);
                const double rate = turning_value(p, arg, y);
                EXPECT_EQ(merged[1], g_min < p.turning_gate ? rate : 1.0);
                if (g_min < p.turning_gate) ++checked_t;
                double h_min = 1.0;
                for (std::size_t k = 0; k < p.merged_inside.size(); ++k)
                    if (k == 0 || full[p.merged_inside[k]] < h_min) h_min = full[p.merged_inside[k]];
                EXPECT_EQ(merged[2], h_min);
                if (!p.merged_inside.empty()) ++checked_h;
                EXPECT_EQ(merged[3], full[2 * nb]);
                EXPECT_EQ(merged[4], full[2 * nb + 1]);
                std::vector<int> flags;
                expand_merged_flags(p, y, {-1, 0, 0, 0, 0}, flags);
                for (int b = 0; b < nb; ++b) {
                    const bool below = !p.masked[b] && !p.merged_out[b] && full[b] <= 0.0;
                    EXPECT_EQ(flags[static_cast<std::size_t>(b)] != 0, below) << "boundary " << b;
                    if (below) ++checked_g;
                }
                expand_merged_flags(p, y, {0, 0, -1, 0, 0}, flags);
                for (int b = 0; b < nb; ++b) {
                    const bool in_h = std::find(p.merged_inside.begin(), p.merged_inside.end(), b) != p.merged_inside.end();
                    EXPECT_EQ(flags[static_cast<std::size_t>(b)] != 0, in_h && full[b] <= 0.0) << "boundary " << b;
                }
            }
        }
    }
    // The random tracks reach into the gate and through surfaces, so both parts are exercised.
    EXPECT_GT(checked_t, 10);
    EXPECT_GT(checked_g, 10);
    EXPECT_GT(checked_h, 10);
}

}  // namespace
}  // namespace eulerlab
