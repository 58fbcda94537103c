#include "cli/cli_common.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <unistd.h>

#include "sim/run.h"
#include "sim/scene_toml.h"

namespace eulerlab::cli {

void add_scene_options(CLI::App& cmd, SceneOptions& o, bool simulator_options) {
    cmd.add_option("SCENE", o.scene_path, "scene file (TOML)")->required();
    cmd.add_option("--set", o.sets, "override one scene key, KEY=VALUE (repeatable)");
    cmd.add_option("--dt", o.dt, "step in s (run.dt)");
    cmd.add_option("--t-end", o.t_end, "end time in s (run.t_end)");
    cmd.add_option("--sample-dt", o.sample_dt, "output sampling interval in s (a multiple of dt)");
    if (simulator_options) {
        cmd.add_option("--integrator", o.integrator,
                       "book, euler, symplectic, heun, rk4, adaptive, implicit, substep");
        cmd.add_option("--collisions", o.collisions, "discrete or swept");
        cmd.add_option("--response", o.response, "force or impulse");
    }
    cmd.add_option("--scalar", o.scalar, "float or double");
    cmd.add_option("--threads", o.threads, "worker threads (run.threads; default the machine's cores)")
        ->check(CLI::PositiveNumber);
}

Scene load_scene(const SceneOptions& o) {
    // The typed options are scene keys too: applied after --set, validated alike.
    std::vector<std::string> overrides = o.sets;
    auto num = [](double v) { char b[40]; std::snprintf(b, sizeof b, "%.17g", v); return std::string(b); };
    if (o.dt != 0.0) overrides.push_back("run.dt=" + num(o.dt));
    if (o.t_end != 0.0) overrides.push_back("run.t_end=" + num(o.t_end));
    if (!o.integrator.empty()) overrides.push_back("run.integrator=\"" + o.integrator + "\"");
    if (!o.collisions.empty()) overrides.push_back("run.collisions=\"" + o.collisions + "\"");
    if (!o.response.empty()) overrides.push_back("run.response=\"" + o.response + "\"");
    if (o.threads != 0) overrides.push_back("run.threads=" + std::to_string(o.threads));
    if (!o.scalar.empty()) overrides.push_back("run.scalar=\"" + o.scalar + "\"");
    Scene scene;
    try {
        scene = load_scene_file(o.scene_path, overrides);
    } catch (const SceneError& e) {
        throw CommandError(exit_usage, e.what());
    }
    // Checks across keys.
    if (scene.run.collisions == CollisionMode::swept && effective_response(scene.run) == ResponseMode::force)
        throw CommandError(exit_usage, scene.source + ": swept collisions apply the impulse at the contact "
                                                      "time; use --response impulse (or run.response = \"impulse\")");
    if (!step_count(scene.run.t_end, scene.run.dt)) {
        char b[256];
        std::snprintf(b, sizeof b, ": run.t_end = %g s is not a whole number of steps of run.dt = %g s",
                      scene.run.t_end, scene.run.dt);
        throw CommandError(exit_usage, scene.source + b);
    }
    return scene;
}

CommandError unstable_run(const Scene& scene, const Instability& u) {
    char b[1024];
    std::snprintf(b, sizeof b,
                  "unstable: particle %zu at t = %.6g s: x = %.6g m, y = %.6g m, vx = %.6g m/s, vy = %.6g m/s "
                  "(non-finite or beyond %g m, %g m/s); likely cause: %s; nothing was written",
                  u.id, u.t, u.x, u.y, u.vx, u.vy, unstable_position, unstable_speed, u.cause.c_str());
    return CommandError(exit_unstable, scene.source + ": " + b);
}

long long steps_per_sample(const Scene& scene, double sample_dt) {
    if (sample_dt == 0.0) return 1;
    const std::optional<long long> k = step_count(sample_dt, scene.run.dt);
    if (!k) {
        char b[256];
        std::snprintf(b, sizeof b, "--sample-dt %g: must be a positive whole multiple of dt = %g s", sample_dt,
                      scene.run.dt);
        throw CommandError(exit_usage, b);
    }
    return *k;
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
    if (path_ == "-") {
        f_ = stdout;
        return;
    }
    tmp_ = path_ + ".tmp." + std::to_string(::getpid());
    f_ = std::fopen(tmp_.c_str(), "w");
    if (!f_) throw CommandError(exit_failure, path_ + ": cannot write: " + std::strerror(errno));
}

OutputFile::~OutputFile() {
    if (f_ && f_ != stdout) {
        std::fclose(f_);
        if (!committed_) std::remove(tmp_.c_str());
    }
}

void OutputFile::commit() {
    if (f_ == stdout) {
        std::fflush(stdout);
        committed_ = true;
        return;
    }
    const bool write_error = std::ferror(f_) != 0;
    const bool close_error = std::fclose(f_) != 0;
    f_ = nullptr;
    if (write_error || close_error || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
        std::remove(tmp_.c_str());
        throw CommandError(exit_failure, path_ + ": write failed");
    }
    committed_ = true;
}

}  // namespace eulerlab::cli
