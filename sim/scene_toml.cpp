// Scene files: TOML text -> validated Scene. The only translation unit that sees toml++.
//
// Flow: parse the document, apply the --set overrides to the parsed table, then read and
// validate every table. Overrides are parsed as small TOML documents whose source path is
// their "--set KEY=VALUE" label, so a bad value that came from an override is blamed on
// the override by the same code that blames a file's value on its line and column.
#include "sim/scene_toml.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <span>
#include <sstream>

#include <toml++/toml.h>

#include "sim/closest_name.h"
#include "sim/run.h"
#include "sim/scene_limits.h"

namespace eulerlab {

namespace {

std::string with_position(const std::string& file, int line, int column, const std::string& message) {
    std::ostringstream out;
    out << file;
    if (line > 0) out << ':' << line << ':' << column;
    out << ": " << message;
    return out.str();
}

}  // namespace

SceneError::SceneError(std::string file_, int line_, int column_, std::string message_)
    : std::runtime_error(with_position(file_, line_, column_, message_)),
      file(std::move(file_)),
      line(line_),
      column(column_),
      message(std::move(message_)) {}

namespace {

// ---- the schema: the keys each table may hold ---------------------------------------

using KeyList = std::span<const std::string_view>;

constexpr std::string_view world_keys[] = {"width", "height", "wrap_x", "wrap_y"};
constexpr std::string_view run_keys[] = {"integrator", "dt",   "t_end",
                                         "scalar",     "collisions", "response",
                                         "seed",       "adaptive_tolerance", "adaptive_atol", "adaptive_rtol",
                                         "substep_safety", "contact_loads", "threads"};
constexpr std::string_view particles_keys[] = {"count",     "mass",          "radius",  "spawn_min",
                                               "spawn_max", "integer_spawn", "velocity", "generator"};
constexpr std::string_view particle_keys[] = {"position", "velocity", "mass", "radius"};
constexpr std::string_view gravity_keys[] = {"acceleration"};
constexpr std::string_view drag_keys[] = {"air_density", "coefficient"};
constexpr std::string_view wind_keys[] = {"speed", "direction", "model"};
constexpr std::string_view ground_keys[] = {"y", "restitution"};
constexpr std::string_view obstacles_keys[] = {"count",      "radius",     "mass",
                                               "restitution", "overlap_tolerance", "region_min",
                                               "region_max",  "integer_spawn", "generator"};
constexpr std::string_view obstacle_keys[] = {"center", "radius", "mass", "restitution",
                                              "overlap_tolerance"};

struct TableSpec {
    std::string_view name;
    KeyList keys;
};

constexpr TableSpec table_specs[] = {
    {"world", world_keys},         {"run", run_keys},   {"particles", particles_keys},
    {"particle", particle_keys},   {"gravity", gravity_keys}, {"drag", drag_keys},
    {"wind", wind_keys},           {"ground", ground_keys},   {"obstacles", obstacles_keys},
    {"obstacle", obstacle_keys},
};

bool contains(KeyList keys, std::string_view key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// ---- where messages point -------------------------------------------------------------

struct Ctx {
    std::string file;                    // the scene's source name
    std::set<std::string> override_labels;  // source paths that mean "this came from --set"
    std::optional<ArithmeticRange> arithmetic;  // the scene's, once run.scalar is known
};

bool from_override(const Ctx& ctx, const toml::source_region& where) {
    return where.path && ctx.override_labels.count(*where.path) != 0;
}

[[noreturn]] void fail_at(const Ctx& ctx, const toml::source_region& where, const std::string& message) {
    if (from_override(ctx, where)) throw SceneError(*where.path, 0, 0, message);
    throw SceneError(ctx.file, static_cast<int>(where.begin.line), static_cast<int>(where.begin.column),
                     message);
}

// A table being read, and the dotted name its keys have in messages ("run", "particle.2").
struct Section {
    const Ctx* ctx;
    const toml::table* table;
    std::string name;
};

std::string full_name(const Section& s, std::string_view key) { return s.name + "." + std::string(key); }

[[noreturn]] void fail_node(const Section& s, const toml::node& n, const std::string& message) {
    fail_at(*s.ctx, n.source(), message);
}

std::string describe(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::table: return "a table";
        case toml::node_type::array: return "an array";
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a floating-point number";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::date: return "a date";
        case toml::node_type::time: return "a time";
        case toml::node_type::date_time: return "a date-time";
        default: return "nothing";
    }
}

std::string format_number(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

// ---- values ---------------------------------------------------------------------------

// The accepted range of a floating-point key.
struct Range {
    bool (*ok)(double);
    const char* requirement;  // completes "X must be ...", e.g. "> 0"
    bool allow_infinity;      // +inf is valid (an immovable obstacle's mass)
};

constexpr Range any_number{[](double) { return true; }, "", false};
constexpr Range positive{[](double v) { return v > 0.0; }, "> 0", false};
constexpr Range non_negative{[](double v) { return v >= 0.0; }, ">= 0", false};
constexpr Range unit_interval{[](double v) { return v >= 0.0 && v <= 1.0; }, "in [0, 1]", false};
constexpr Range safety_factor{[](double v) { return v > 0.0 && v <= 1.0; }, "in (0, 1]", false};
constexpr Range mass_or_immovable{[](double v) { return v > 0.0; }, "> 0", true};

// TOML keeps integers and floats apart; a float key accepts both, since "dt = 1" is
// obviously meant as 1.0.
std::optional<double> as_double(const toml::node& n) {
    if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = n.as_floating_point()) return f->get();
    return std::nullopt;
}

double number_value(const Section& s, const toml::node& n, const std::string& name, const Range& range) {
    const std::optional<double> v = as_double(n);
    if (!v) fail_node(s, n, name + " must be a number (got " + describe(n) + ")");
    const bool allowed_infinity = range.allow_infinity && *v == HUGE_VAL;
    if (!std::isfinite(*v) && !allowed_infinity) {
        fail_node(s, n, name + " must be a finite number" + (range.allow_infinity ? " or inf" : "") +
                            " (got " + format_number(*v) + ")");
    }
    if (!range.ok(*v)) fail_node(s, n, name + " must be " + range.requirement + " (got " + format_number(*v) + ")");
    if (const auto& a = s.ctx->arithmetic; a && std::isfinite(*v)) {
        const std::string in = " in the scene's " + std::string(a->name) + " arithmetic (run.scalar)";
        if (std::fabs(*v) > a->largest)
            fail_node(s, n, name + " = " + format_number(*v) + " does not fit" + in + ": the largest is " +
                                format_number(a->largest));
        if (*v != 0.0 && std::fabs(*v) < a->smallest_normal)
            fail_node(s, n, name + " = " + format_number(*v) + " is lost" + in + ": nonzero values must be at least " +
                                format_number(a->smallest_normal));
    }
    return *v;
}

void read_number(const Section& s, std::string_view key, double& out, const Range& range) {
    if (const toml::node* n = s.table->get(key)) out = number_value(s, *n, full_name(s, key), range);
}

void read_bool(const Section& s, std::string_view key, bool& out) {
    const toml::node* n = s.table->get(key);
    if (!n) return;
    const auto* b = n->as_boolean();
    if (!b) fail_node(s, *n, full_name(s, key) + " must be true or false (got " + describe(*n) + ")");
    out = b->get();
}

// A whole number in [lo, hi]. A float is refused even when integral ("count = 10.0"):
// accepting 10.0 but not 10.5 would make the type rule depend on the value.
std::int64_t integer_value(const Section& s, const toml::node& n, const std::string& name, std::int64_t lo,
                           std::int64_t hi) {
    const auto* i = n.as_integer();
    if (!i) {
        std::string hint;
        const auto* f = n.as_floating_point();
        if (f && std::fabs(f->get()) < 1e15 && std::trunc(f->get()) == f->get())
            hint = "; write " + format_number(f->get()) + " without a decimal point";
        fail_node(s, n, name + " must be an integer (got " + describe(n) + hint + ")");
    }
    const std::int64_t v = i->get();
    if (v < lo) fail_node(s, n, name + " must be >= " + std::to_string(lo) + " (got " + std::to_string(v) + ")");
    if (v > hi) fail_node(s, n, name + " must be at most " + std::to_string(hi) + " (got " + std::to_string(v) + ")");
    return v;
}

void read_count(const Section& s, std::string_view key, int& out) {
    if (const toml::node* n = s.table->get(key))
        out = static_cast<int>(integer_value(s, *n, full_name(s, key), 0, INT_MAX));
}

void read_seed(const Section& s, std::string_view key, std::uint64_t& out) {
    if (const toml::node* n = s.table->get(key))
        out = static_cast<std::uint64_t>(integer_value(s, *n, full_name(s, key), 0, INT64_MAX));
}

Vec2d vec2_value(const Section& s, const toml::node& n, const std::string& name) {
    const auto* a = n.as_array();
    if (!a || a->size() != 2) {
        const std::string got = a ? std::to_string(a->size()) + " elements" : describe(n);
        fail_node(s, n, name + " must be an array of 2 numbers [x, y] (got " + got + ")");
    }
    return {number_value(s, *a->get(0), name + "[0]", any_number),
            number_value(s, *a->get(1), name + "[1]", any_number)};
}

void read_vec2(const Section& s, std::string_view key, Vec2d& out) {
    if (const toml::node* n = s.table->get(key)) out = vec2_value(s, *n, full_name(s, key));
}

// Every name an enum's to_string knows. The enums are contiguous from 0 and to_string
// gives "?" past the last one, so a value added to scene.cpp shows up here unasked.
template <class E>
std::string enum_names() {
    std::string out;
    for (int i = 0;; ++i) {
        const std::string name = to_string(static_cast<E>(i));
        if (name == "?") return out;
        out += (i == 0 ? "" : ", ") + name;
    }
}

template <class E>
E enum_value(const Section& s, const toml::node& n, const std::string& name,
             std::optional<E> (*parse)(const std::string&)) {
    const auto* str = n.as_string();
    if (!str) fail_node(s, n, name + " must be a string, one of: " + enum_names<E>() + " (got " + describe(n) + ")");
    if (const std::optional<E> v = parse(str->get())) return *v;
    fail_node(s, n, name + ": unknown value \"" + str->get() + "\" (expected one of: " + enum_names<E>() + ")");
}

template <class E>
void read_enum(const Section& s, std::string_view key, E& out, std::optional<E> (*parse)(const std::string&)) {
    if (const toml::node* n = s.table->get(key)) out = enum_value(s, *n, full_name(s, key), parse);
}

template <class E>
void read_enum(const Section& s, std::string_view key, std::optional<E>& out,
               std::optional<E> (*parse)(const std::string&)) {
    if (const toml::node* n = s.table->get(key)) out = enum_value(s, *n, full_name(s, key), parse);
}

// ---- relations between keys -----------------------------------------------------------

// Where to point for a relation between two keys: an override that set one of them (the
// file was consistent before it), else the first key the scene wrote, else the second,
// else the table (a relation between two defaults never fails).
const toml::source_region& blame(const Section& s, std::string_view first, std::string_view second) {
    const toml::node* a = s.table->get(first);
    const toml::node* b = s.table->get(second);
    const auto overridden = [&](const toml::node* n) { return n && from_override(*s.ctx, n->source()); };
    if (!overridden(a) && overridden(b)) return b->source();
    if (a) return a->source();
    if (b) return b->source();
    return s.table->source();
}

void check_box(const Section& s, std::string_view lo_key, std::string_view hi_key, const Vec2d& lo,
               const Vec2d& hi) {
    const bool bad_x = lo.x > hi.x;
    if (!bad_x && lo.y <= hi.y) return;
    const std::string detail = bad_x ? "x: " + format_number(lo.x) + " > " + format_number(hi.x)
                                     : "y: " + format_number(lo.y) + " > " + format_number(hi.y);
    fail_at(*s.ctx, blame(s, lo_key, hi_key),
            full_name(s, lo_key) + " must not exceed " + full_name(s, hi_key) + " (" + detail + ")");
}

// The integer generator draws from [ceil(lo), floor(hi)] in 64-bit integers: that range
// must hold a value, and the bounds must be exact integers as doubles.
void check_integer_axis(const Section& s, std::string_view lo_key, std::string_view hi_key, const char* axis,
                        double lo, double hi) {
    constexpr double exact_limit = 0x1p53;
    const std::string where = full_name(s, lo_key) + " .. " + full_name(s, hi_key);
    if (std::fabs(lo) > exact_limit || std::fabs(hi) > exact_limit)
        fail_at(*s.ctx, blame(s, lo_key, hi_key),
                "with integer_spawn, " + where + " must lie within +-2^53 (" + axis + ")");
    if (std::ceil(lo) > std::floor(hi))
        fail_at(*s.ctx, blame(s, lo_key, hi_key),
                "with integer_spawn, " + where + " holds no integer " + axis + " coordinate (" +
                    format_number(lo) + " .. " + format_number(hi) + ")");
}

void check_integer_box(const Section& s, std::string_view lo_key, std::string_view hi_key, const Vec2d& lo,
                       const Vec2d& hi) {
    check_integer_axis(s, lo_key, hi_key, "x", lo.x, hi.x);
    check_integer_axis(s, lo_key, hi_key, "y", lo.y, hi.y);
}

// The listing's GetRandomNumber(min, max) works in int: abs(rand()) % (max - min + 1) + min.
// Its bounds must be whole numbers and the span must fit an int, as they do in the listing.
void check_libc_axis(const Section& s, std::string_view lo_key, std::string_view hi_key, const char* axis,
                     double lo, double hi) {
    const std::string where = full_name(s, lo_key) + " .. " + full_name(s, hi_key);
    const auto whole_int = [](double v) { return v == std::floor(v) && std::fabs(v) <= double(INT_MAX); };
    if (!whole_int(lo) || !whole_int(hi))
        fail_at(*s.ctx, blame(s, lo_key, hi_key),
                "with generator = \"libc\", " + where + " must be whole numbers within an int (" + axis + ": " +
                    format_number(lo) + " .. " + format_number(hi) + ")");
    if (hi - lo + 1.0 > double(INT_MAX))
        fail_at(*s.ctx, blame(s, lo_key, hi_key),
                "with generator = \"libc\", " + where + " spans more than an int holds (" + axis + ")");
}

void check_libc_box(const Section& s, std::string_view lo_key, std::string_view hi_key, const Vec2d& lo,
                    const Vec2d& hi) {
    check_libc_axis(s, lo_key, hi_key, "x", lo.x, hi.x);
    check_libc_axis(s, lo_key, hi_key, "y", lo.y, hi.y);
}

// ---- tables ---------------------------------------------------------------------------

void check_keys(const Section& s, KeyList allowed) {
    for (auto&& [key, node] : *s.table) {
        if (contains(allowed, key.str())) continue;
        std::string message = "unknown key '" + full_name(s, key.str()) + "'";
        if (const auto near = closest(key.str(), allowed)) message += " (did you mean '" + full_name(s, *near) + "'?)";
        fail_at(*s.ctx, key.source(), message);
    }
}

void read_world(const Section& s, WorldDef& w) {
    check_keys(s, world_keys);
    read_number(s, "width", w.width, positive);
    read_number(s, "height", w.height, positive);
    read_bool(s, "wrap_x", w.wrap_x);
    read_bool(s, "wrap_y", w.wrap_y);
}

void read_run(const Section& s, RunDef& r) {
    check_keys(s, run_keys);
    read_enum(s, "integrator", r.integrator, parse_integrator);
    read_number(s, "dt", r.dt, positive);
    read_number(s, "t_end", r.t_end, positive);
    read_enum(s, "scalar", r.scalar, parse_scalar);
    read_enum(s, "collisions", r.collisions, parse_collisions);
    read_enum(s, "response", r.response, parse_response);
    read_seed(s, "seed", r.seed);
    read_number(s, "adaptive_tolerance", r.adaptive_tolerance, positive);
    if (s.table->get("adaptive_tolerance") && s.table->get("adaptive_atol"))
        fail_at(*s.ctx, s.table->get("adaptive_atol")->source(),
                "run.adaptive_atol and run.adaptive_tolerance are one setting (the older name); give one");
    read_number(s, "adaptive_atol", r.adaptive_tolerance, positive);
    read_number(s, "adaptive_rtol", r.adaptive_rtol, non_negative);
    read_number(s, "substep_safety", r.substep_safety, safety_factor);
    // More threads than this is a typo, not a machine.
    if (const toml::node* n = s.table->get("threads"))
        r.threads = static_cast<int>(integer_value(s, *n, full_name(s, "threads"), 1, 4096));
    read_enum(s, "contact_loads", r.contact_loads, parse_contact_loads);
    const double steps = r.t_end / r.dt;
    if (!(steps <= max_steps + 0.5))
        fail_at(*s.ctx, blame(s, "t_end", "dt"),
                "run.t_end / run.dt = " + format_number(r.t_end) + " s / " + format_number(r.dt) + " s = " +
                    format_number(steps) + " steps: more than the limit of " + format_number(max_steps) + " steps");
    if (!step_count(r.t_end, r.dt))
        fail_at(*s.ctx, blame(s, "t_end", "dt"),
                "run.t_end = " + format_number(r.t_end) + " s is not a whole number of steps of run.dt = " +
                    format_number(r.dt) + " s");
    if (r.collisions != CollisionMode::discrete && effective_response(r) == ResponseMode::force)
        fail_at(*s.ctx, blame(s, "collisions", "response"),
                std::string(to_string(r.collisions)) +
                    " collisions apply the impulse at the contact time: they need run.response = \"impulse\" "
                    "(--response impulse)");
}

// A float particle's area pi r² must fit too: the drag and wind forces are built from it.
void check_area(const Section& s, double radius) {
    const auto& a = s.ctx->arithmetic;
    if (!a || 3.14159265358979 * radius * radius <= a->largest) return;
    fail_at(*s.ctx, blame(s, "radius", "radius"),
            full_name(s, "radius") + " = " + format_number(radius) + ": its area pi r^2 does not fit in the scene's " +
                a->name + " arithmetic (run.scalar)");
}

void check_adaptive_tolerance(const Section& run, const Scene& scene) {
    const double floor = min_adaptive_tolerance(scene);
    if (scene.run.integrator != IntegratorKind::adaptive || scene.run.adaptive_tolerance >= floor) return;
    fail_at(*run.ctx, blame(run, "adaptive_tolerance", "scalar"),
            "run.adaptive_tolerance = " + format_number(scene.run.adaptive_tolerance) +
                " m/s is below what the scene's " + to_string(scene.run.scalar) +
                " arithmetic can meet: at least " + format_number(floor) +
                " m/s (1000 eps times the speed scale max(1 m/s, initial speeds, |g| dt))");
}

void read_particles(const Section& s, ParticleGroupDef& g) {
    check_keys(s, particles_keys);
    read_count(s, "count", g.count);
    read_number(s, "mass", g.mass, positive);
    read_number(s, "radius", g.radius, positive);
    check_area(s, g.radius);
    read_vec2(s, "spawn_min", g.spawn_min);
    read_vec2(s, "spawn_max", g.spawn_max);
    read_bool(s, "integer_spawn", g.integer_spawn);
    read_vec2(s, "velocity", g.velocity);
    read_enum(s, "generator", g.generator, parse_generator);
    check_box(s, "spawn_min", "spawn_max", g.spawn_min, g.spawn_max);
    if (g.integer_spawn) check_integer_box(s, "spawn_min", "spawn_max", g.spawn_min, g.spawn_max);
    if (g.generator == GeneratorKind::libc) check_libc_box(s, "spawn_min", "spawn_max", g.spawn_min, g.spawn_max);
}

void read_particle(const Section& s, ParticleDef& p) {
    check_keys(s, particle_keys);
    read_vec2(s, "position", p.position);
    read_vec2(s, "velocity", p.velocity);
    read_number(s, "mass", p.mass, positive);
    read_number(s, "radius", p.radius, positive);
    check_area(s, p.radius);
}

void read_gravity(const Section& s, GravityDef& g) {
    check_keys(s, gravity_keys);
    read_vec2(s, "acceleration", g.acceleration);
}

void read_drag(const Section& s, DragDef& d) {
    check_keys(s, drag_keys);
    read_number(s, "air_density", d.air_density, non_negative);
    read_number(s, "coefficient", d.coefficient, non_negative);
}

void read_wind(const Section& s, WindDef& w) {
    check_keys(s, wind_keys);
    read_number(s, "speed", w.speed, non_negative);
    read_vec2(s, "direction", w.direction);
    read_enum(s, "model", w.model, parse_wind_model);
    // The plan normalises the direction; a zero vector has none.
    if (w.direction.x == 0.0 && w.direction.y == 0.0)
        fail_at(*s.ctx, blame(s, "direction", "direction"), "wind.direction must not be [0, 0]");
}

void read_ground(const Section& s, GroundDef& g) {
    check_keys(s, ground_keys);
    read_number(s, "y", g.y, any_number);
    read_number(s, "restitution", g.restitution, unit_interval);
}

void read_obstacles(const Section& s, ObstacleGroupDef& g) {
    check_keys(s, obstacles_keys);
    read_count(s, "count", g.count);
    read_number(s, "radius", g.radius, positive);
    read_number(s, "mass", g.mass, mass_or_immovable);
    read_number(s, "restitution", g.restitution, unit_interval);
    read_number(s, "overlap_tolerance", g.overlap_tolerance, non_negative);
    read_vec2(s, "region_min", g.region_min);
    read_vec2(s, "region_max", g.region_max);
    read_bool(s, "integer_spawn", g.integer_spawn);
    read_enum(s, "generator", g.generator, parse_generator);
    check_box(s, "region_min", "region_max", g.region_min, g.region_max);
    if (g.integer_spawn) check_integer_box(s, "region_min", "region_max", g.region_min, g.region_max);
    if (g.generator == GeneratorKind::libc) check_libc_box(s, "region_min", "region_max", g.region_min, g.region_max);
}

void read_obstacle(const Section& s, ObstacleDef& o) {
    check_keys(s, obstacle_keys);
    read_vec2(s, "center", o.center);
    read_number(s, "radius", o.radius, positive);
    read_number(s, "mass", o.mass, mass_or_immovable);
    read_number(s, "restitution", o.restitution, unit_interval);
    read_number(s, "overlap_tolerance", o.overlap_tolerance, non_negative);
}

// ---- the document ---------------------------------------------------------------------

std::string unknown_top_level_message(std::string_view key, const toml::node& node) {
    if (node.is_table() || node.is_array_of_tables()) {
        std::vector<std::string_view> names;
        for (const TableSpec& spec : table_specs) names.push_back(spec.name);
        std::string message = "unknown table '" + std::string(key) + "'";
        if (const auto near = closest(key, names)) message += " (did you mean '" + std::string(*near) + "'?)";
        return message;
    }
    // A key written above the first table header is a common slip: name a table that has it.
    std::string message = "unknown key '" + std::string(key) + "' outside any table";
    for (const TableSpec& spec : table_specs) {
        if (!contains(spec.keys, key)) continue;
        message += " (did you mean '" + std::string(spec.name) + "." + std::string(key) + "'?)";
        break;
    }
    return message;
}

void check_top_level(const Ctx& ctx, const toml::table& root) {
    for (auto&& [key, node] : root) {
        const std::string_view name = key.str();   // clang 14 cannot capture a structured binding
        const bool known = std::any_of(std::begin(table_specs), std::end(table_specs),
                                       [&](const TableSpec& spec) { return spec.name == name; });
        if (!known) fail_at(ctx, key.source(), unknown_top_level_message(key.str(), node));
    }
}

// root[name] as a [name] table, or nothing when the scene does not have it.
std::optional<Section> table_section(const Ctx& ctx, const toml::table& root, std::string_view name) {
    const toml::node* n = root.get(name);
    if (!n) return std::nullopt;
    const toml::table* t = n->as_table();
    const std::string s(name);
    if (!t) fail_at(ctx, n->source(), "'" + s + "' must be a table, written [" + s + "] (got " + describe(*n) + ")");
    return Section{&ctx, t, s};
}

// root[name] as an array of [[name]] tables (empty when absent).
std::vector<Section> array_sections(const Ctx& ctx, const toml::table& root, std::string_view name) {
    std::vector<Section> out;
    const toml::node* n = root.get(name);
    if (!n) return out;
    const std::string s(name);
    const toml::array* a = n->as_array();
    if (!a)
        fail_at(ctx, n->source(),
                "'" + s + "' must be an array of tables, written [[" + s + "]] (got " + describe(*n) + ")");
    for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::node& element = *a->get(i);
        const std::string entry = s + "." + std::to_string(i);
        const toml::table* t = element.as_table();
        if (!t) fail_at(ctx, element.source(), entry + " must be a table (got " + describe(element) + ")");
        out.push_back(Section{&ctx, t, entry});
    }
    return out;
}

template <class Def>
std::optional<Def> optional_table(const Ctx& ctx, const toml::table& root, std::string_view name,
                                  void (*read)(const Section&, Def&)) {
    const std::optional<Section> s = table_section(ctx, root, name);
    if (!s) return std::nullopt;
    Def def;
    read(*s, def);
    return def;
}

template <class Def>
std::vector<Def> table_array(const Ctx& ctx, const toml::table& root, std::string_view name,
                             void (*read)(const Section&, Def&)) {
    std::vector<Def> out;
    for (const Section& s : array_sections(ctx, root, name)) {
        Def def;
        read(s, def);
        out.push_back(def);
    }
    return out;
}

Scene read_scene(Ctx& ctx, const toml::table& root) {
    check_top_level(ctx, root);
    Scene scene;
    scene.source = ctx.file;
    // The arithmetic first: every number is checked against it.
    const std::optional<Section> run = table_section(ctx, root, "run");
    if (run) read_enum(*run, "scalar", scene.run.scalar, parse_scalar);
    ctx.arithmetic = arithmetic_range(scene.run.scalar);
    if (const auto s = table_section(ctx, root, "world")) read_world(*s, scene.world);
    if (run) read_run(*run, scene.run);
    scene.particles = optional_table(ctx, root, "particles", read_particles);
    scene.particle = table_array(ctx, root, "particle", read_particle);
    scene.gravity = optional_table(ctx, root, "gravity", read_gravity);
    scene.drag = optional_table(ctx, root, "drag", read_drag);
    scene.wind = optional_table(ctx, root, "wind", read_wind);
    scene.ground = optional_table(ctx, root, "ground", read_ground);
    scene.obstacles = optional_table(ctx, root, "obstacles", read_obstacles);
    scene.obstacle = table_array(ctx, root, "obstacle", read_obstacle);
    // srand takes an unsigned int: a libc-generated scene needs a seed that fits one.
    const bool libc = (scene.particles && scene.particles->generator == GeneratorKind::libc) ||
                      (scene.obstacles && scene.obstacles->generator == GeneratorKind::libc);
    if (libc && scene.run.seed > UINT32_MAX) {
        const toml::node* seed = root.at_path("run.seed").node();
        fail_at(ctx, seed ? seed->source() : root.source(),
                "run.seed = " + std::to_string(scene.run.seed) +
                    ": generator = \"libc\" seeds srand, which takes 0 .. 4294967295");
    }
    if (run) check_adaptive_tolerance(*run, scene);
    return scene;
}

toml::table parse_document(std::string_view text, const std::string& source_name) {
    try {
        return toml::parse(text, source_name);
    } catch (const toml::parse_error& e) {
        const toml::source_position& at = e.source().begin;
        throw SceneError(source_name, static_cast<int>(at.line), static_cast<int>(at.column),
                         std::string(e.description()));
    }
}

// ---- overrides ------------------------------------------------------------------------

struct Override {
    std::string label;              // "--set KEY=VALUE": how messages name it
    std::vector<std::string> path;  // KEY split at the dots
    std::string value;              // VALUE as written
};

[[noreturn]] void fail_override(const Override& o, const std::string& message) {
    throw SceneError(o.label, 0, 0, message);
}

std::string trim(std::string_view s) {
    const auto is_space = [](unsigned char c) { return std::isspace(c) != 0; };
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return std::string(s);
}

Override split_override(const std::string& text, const std::string& label) {
    Override o{label.empty() ? "--set " + text : label, {}, {}};
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos) fail_override(o, "expected KEY=VALUE");
    const std::string key = trim(std::string_view(text).substr(0, eq));
    if (key.empty()) fail_override(o, "expected KEY=VALUE, the key is empty");
    o.value = text.substr(eq + 1);
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = key.find('.', start);
        const std::string part = trim(std::string_view(key).substr(start, dot - start));
        if (part.empty()) fail_override(o, "the key '" + key + "' has an empty component");
        o.path.push_back(part);
        if (dot == std::string::npos) return o;
        start = dot + 1;
    }
}

// A TOML basic string holding s exactly, so that any key part or bare value can be spelled.
std::string toml_quoted(std::string_view s) {
    std::string out = "\"";
    for (const char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (u < 0x20 || u == 0x7f) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(u));
            out += escaped;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

// True when the parsed override holds exactly the chain path[0].path[1]... = value and
// nothing else, so that a VALUE with a newline cannot smuggle in further keys.
bool is_single_chain(const toml::table& root, const std::vector<std::string>& path) {
    const toml::table* level = &root;
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (level->size() != 1) return false;
        const toml::node* n = level->get(path[i]);
        if (!n) return false;
        if (i + 1 == path.size()) return true;
        level = n->as_table();
        if (!level) return false;
    }
    return false;
}

// The override as a one-key TOML document whose source path is its label. VALUE is tried
// as TOML first, then as a bare string.
toml::table parse_override(const Override& o) {
    std::string key;
    for (const std::string& part : o.path) {
        if (!key.empty()) key += '.';
        key += toml_quoted(part);
    }
    try {
        toml::table as_toml = toml::parse(key + " = " + o.value, o.label);
        if (is_single_chain(as_toml, o.path)) return as_toml;
    } catch (const toml::parse_error&) {
        // not TOML: a bare string, below
    }
    try {
        return toml::parse(key + " = " + toml_quoted(trim(o.value)), o.label);
    } catch (const toml::parse_error& e) {
        fail_override(o, "cannot read the value: " + std::string(e.description()));
    }
}

bool is_index(std::string_view key) {
    return !key.empty() && std::all_of(key.begin(), key.end(), [](unsigned char c) { return std::isdigit(c); });
}

bool has_index_key(const toml::table& t) {
    return std::any_of(t.begin(), t.end(), [](auto&& entry) { return is_index(entry.first.str()); });
}

// A table that came from a dotted KEY and merges into what is there; an inline table
// (`run={dt=1}`) is a value that replaces it.
toml::table* dotted_table(toml::node& n) {
    toml::table* t = n.as_table();
    return (t && !t->is_inline()) ? t : nullptr;
}

// Moving, not copying, keeps the node's source region, and with it the override's label.
void put(toml::table& target, const toml::key& key, toml::node& value) {
    std::move(value).visit([&](auto&& concrete) { target.insert_or_assign(key, std::move(concrete)); });
}

void put(toml::array& target, std::size_t index, toml::node& value) {
    std::move(value).visit([&](auto&& concrete) {
        target.replace(target.cbegin() + static_cast<std::ptrdiff_t>(index), std::move(concrete));
    });
}

void merge_table(toml::table& target, toml::table& patch, const Override& o, const std::string& prefix);

void merge_array(toml::array& target, toml::table& patch, const Override& o, const std::string& name) {
    for (auto&& [key, value] : patch) {
        const std::string k(key.str());
        if (!is_index(k)) fail_override(o, "'" + name + "' is an array: address an entry by index, e.g. " + name + ".0." + k);
        std::size_t index = SIZE_MAX;
        std::from_chars(k.data(), k.data() + k.size(), index);  // overflow leaves SIZE_MAX: out of range
        if (index >= target.size()) {
            const std::string has = target.empty() ? name + " is empty"
                                                   : name + " has entries 0.." + std::to_string(target.size() - 1);
            fail_override(o, name + "." + k + ": no such entry (" + has + ")");
        }
        toml::table* dotted = dotted_table(value);
        if (toml::table* element = target.get(index)->as_table(); element && dotted) {
            merge_table(*element, *dotted, o, name + "." + k);
        } else {
            put(target, index, value);
        }
    }
}

void merge_entry(toml::table& target, const toml::key& key, toml::node& value, const Override& o,
                 const std::string& name) {
    toml::node* existing = target.get(key.str());
    toml::table* dotted = dotted_table(value);
    if (existing && dotted) {
        if (toml::table* t = existing->as_table()) return merge_table(*t, *dotted, o, name);
        if (toml::array* a = existing->as_array()) return merge_array(*a, *dotted, o, name);
    }
    if (!existing && dotted && has_index_key(*dotted))
        fail_override(o, "'" + name + "' has no entries to address by index: the scene has no " + name);
    put(target, key, value);
}

void merge_table(toml::table& target, toml::table& patch, const Override& o, const std::string& prefix) {
    for (auto&& [key, value] : patch)
        merge_entry(target, key, value, o, prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str()));
}

// Applies the overrides in order and returns their labels (see fail_at).
std::set<std::string> apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                                      const std::vector<std::string>& names) {
    std::set<std::string> labels;
    for (std::size_t i = 0; i < overrides.size(); ++i) {
        const Override o = split_override(overrides[i], i < names.size() ? names[i] : std::string());
        toml::table patch = parse_override(o);
        merge_table(root, patch, o, "");
        labels.insert(o.label);
    }
    return labels;
}

std::string read_file(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw SceneError(path, 0, 0, "cannot read scene file: is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path, 0, 0, std::string("cannot read scene file: ") + std::strerror(errno));
    // istream::read, unlike operator<<(streambuf*), reports a failing read as badbit.
    std::string text;
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw SceneError(path, 0, 0, "cannot read scene file: read error");
    return text;
}

}  // namespace

Scene parse_scene(std::string_view toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides, const std::vector<std::string>& labels) {
    toml::table root = parse_document(toml_text, source_name);
    Ctx ctx{source_name, apply_overrides(root, overrides, labels), std::nullopt};
    return read_scene(ctx, root);
}

Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides,
                      const std::vector<std::string>& labels) {
    return parse_scene(read_file(path), path, overrides, labels);
}

}  // namespace eulerlab
