#include "cli/cli_common.h"

#include <charconv>
#include <cmath>
#include <filesystem>

#include "sim/run.h"
#include "sim/scene_toml.h"

namespace eulerlab::cli {

namespace {

// The shortest text that reads back as v (also valid TOML, inf and nan included).
std::string number_text(double v) {
    char b[40];
    const auto r = std::to_chars(b, b + sizeof b, v);
    return std::string(b, r.ptr);
}

}  // namespace

void add_scene_options(CLI::App& cmd, SceneOptions& o, bool simulator_options) {
    cmd.add_option("SCENE", o.scene_path, "scene file (TOML)")->required();
    cmd.add_option("--set", o.sets, "override one scene key, KEY=VALUE (repeatable)");
    // Callbacks, not plain variables: a given option is known to be given, whatever its value.
    const auto number = [&cmd](const char* name, std::optional<double>& to, const char* help) {
        cmd.add_option_function<double>(name, [&to](const double& v) { to = v; }, help);
    };
    const auto text = [&cmd](const char* name, std::optional<std::string>& to, const char* help) {
        cmd.add_option_function<std::string>(name, [&to](const std::string& v) { to = v; }, help);
    };
    number("--dt", o.dt, "step in s (run.dt)");
    number("--t-end", o.t_end, "end time in s (run.t_end)");
    number("--sample-dt", o.sample_dt, "output sampling interval in s (a multiple of dt, at most t_end)");
    if (simulator_options) {
        text("--integrator", o.integrator, "book, euler, symplectic, heun, rk4, adaptive, implicit, substep");
        text("--collisions", o.collisions, "discrete, swept or split");
        text("--response", o.response, "force or impulse");
    }
    text("--scalar", o.scalar, "listing, float or double");
    cmd.add_flag("--force", o.force, "run even when the memory or disk estimate exceeds what the machine has");
    cmd.add_option("--threads", o.threads, "worker threads (run.threads; default the machine's cores)")
        ->check(CLI::PositiveNumber);
}

Scene load_scene(const SceneOptions& o) {
    // The typed options are scene keys too: applied after --set, validated alike, and
    // named in messages as the user typed them.
    std::vector<std::string> overrides = o.sets;
    std::vector<std::string> labels(o.sets.size());
    const auto add = [&](const char* option, const char* key, const std::string& toml_value, const std::string& shown) {
        overrides.push_back(std::string(key) + "=" + toml_value);
        labels.push_back(std::string(option) + " " + shown);
    };
    const auto quoted = [](const std::string& v) {
        // A TOML basic string; the loader then names the value, whatever it holds.
        std::string q = "\"";
        for (const char c : v) {
            if (c == '"' || c == '\\') q += '\\';
            if (static_cast<unsigned char>(c) >= 0x20) q += c;
        }
        return q + "\"";
    };
    if (o.dt) add("--dt", "run.dt", number_text(*o.dt), number_text(*o.dt));
    if (o.t_end) add("--t-end", "run.t_end", number_text(*o.t_end), number_text(*o.t_end));
    if (o.integrator) add("--integrator", "run.integrator", quoted(*o.integrator), "'" + *o.integrator + "'");
    if (o.collisions) add("--collisions", "run.collisions", quoted(*o.collisions), "'" + *o.collisions + "'");
    if (o.response) add("--response", "run.response", quoted(*o.response), "'" + *o.response + "'");
    if (o.scalar) add("--scalar", "run.scalar", quoted(*o.scalar), "'" + *o.scalar + "'");
    if (o.threads) add("--threads", "run.threads", std::to_string(*o.threads), std::to_string(*o.threads));
    try {
        return load_scene_file(o.scene_path, overrides, labels);
    } catch (const SceneError& e) {
        throw CommandError(exit_usage, e.what());
    }
}

CommandError unstable_run(const Scene& scene, const Instability& u) {
    // The bounds are named only when the state broke them (a run can also stop with a
    // finite state: the adaptive integrator's substep budget).
    const bool out_of_bounds = !(std::fabs(u.x) <= unstable_position && std::fabs(u.y) <= unstable_position &&
                                 std::hypot(u.vx, u.vy) <= unstable_speed);
    char bounds[96] = "";
    if (out_of_bounds)
        std::snprintf(bounds, sizeof bounds, " (non-finite or beyond %g m, %g m/s)", unstable_position, unstable_speed);
    char b[1024];
    std::snprintf(b, sizeof b,
                  "unstable: particle %zu at t = %.6g s: x = %.6g m, y = %.6g m, vx = %.6g m/s, vy = %.6g m/s%s; "
                  "likely cause: %s; nothing was written",
                  u.id, u.t, u.x, u.y, u.vx, u.vy, bounds, u.cause.c_str());
    return CommandError(exit_unstable, scene.source + ": " + b);
}

CLI::Validator output_directory() {
    return CLI::Validator(
        [](std::string& dir) -> std::string {
            namespace fs = std::filesystem;
            std::error_code ec;
            fs::path p(dir);
            const fs::file_status own = fs::symlink_status(p, ec);
            if (fs::exists(own)) {
                const fs::file_status target = fs::status(p, ec);
                if (fs::is_symlink(own) && !fs::exists(target))
                    return dir + " is a symbolic link to nothing (its target is not created)";
                if (!fs::is_directory(target)) return dir + " exists and is not a directory";
                return {};
            }
            // To be made: its nearest existing ancestor must be a directory.
            for (p = p.parent_path(); !p.empty(); p = p.parent_path()) {
                const fs::file_status up = fs::status(p, ec);
                if (!fs::exists(up)) continue;
                if (!fs::is_directory(up)) return dir + " cannot be made: " + p.string() + " is not a directory";
                break;
            }
            return {};
        },
        "DIR", "output directory");
}

long long steps_per_sample(const Scene& scene, const std::optional<double>& sample_dt) {
    if (!sample_dt) return 1;
    const double s = *sample_dt;
    const auto refuse = [&](const std::string& rule) {
        throw CommandError(exit_usage, "--sample-dt " + number_text(s) + ": " + rule);
    };
    if (!std::isfinite(s) || !(s > 0.0)) refuse("must be a finite number of seconds > 0");
    if (s > scene.run.t_end * (1.0 + 1e-9)) refuse("must be at most t_end = " + number_text(scene.run.t_end) + " s");
    const std::optional<long long> k = step_count(s, scene.run.dt);
    if (!k) refuse("must be a whole multiple of dt = " + number_text(scene.run.dt) + " s");
    return *k;
}

}  // namespace eulerlab::cli
