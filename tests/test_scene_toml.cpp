// Scene files: the shipped presets give DESIGN.md's values, every key of CONTRACT.md is
// read, and every error names the file, line, column and key (or the --set override).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include "sim/plan.h"
#include "sim/scene_toml.h"

namespace eulerlab {
namespace {

const std::string scenes_dir = EULERLAB_SCENES_DIR;

Scene scene_file(const std::string& name, const std::vector<std::string>& overrides = {}) {
    return load_scene_file(scenes_dir + "/" + name, overrides);
}

// The what() of the SceneError that parsing throws, or "" when it parses.
std::string error_of(const std::string& toml, const std::vector<std::string>& overrides = {},
                     const std::vector<std::string>& labels = {}) {
    try {
        parse_scene(toml, "bad.toml", overrides, labels);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

// ---- the presets ----------------------------------------------------------------------

// What DESIGN.md §1 says both presets share.
void expect_shared_book_values(const Scene& s) {
    EXPECT_EQ(s.world.width, 1024.0);
    EXPECT_EQ(s.world.height, 768.0);
    EXPECT_TRUE(s.world.wrap_x);
    EXPECT_EQ(s.run.integrator, IntegratorKind::book);
    EXPECT_EQ(s.run.dt, 0.1);
    EXPECT_EQ(s.run.t_end, 30.0);
    EXPECT_EQ(s.run.scalar, ScalarKind::listing);
    EXPECT_EQ(s.run.collisions, CollisionMode::discrete);
    EXPECT_EQ(effective_response(s.run), ResponseMode::force);
    ASSERT_TRUE(s.particles);
    EXPECT_EQ(s.particles->count, 1000);
    EXPECT_EQ(s.particles->mass, 1.0);
    EXPECT_EQ(s.particles->radius, 0.1);
    EXPECT_TRUE(s.particles->integer_spawn);
    EXPECT_EQ(s.particles->velocity.x, 0.0);
    EXPECT_EQ(s.particles->velocity.y, 0.0);
    EXPECT_EQ(s.particles->spawn_min.x, 412.0);
    EXPECT_EQ(s.particles->spawn_max.x, 612.0);
    EXPECT_TRUE(s.particle.empty());
    ASSERT_TRUE(s.gravity);
    EXPECT_EQ(s.gravity->acceleration.x, 0.0);
    EXPECT_EQ(s.gravity->acceleration.y, -9.8);
    ASSERT_TRUE(s.drag);
    EXPECT_EQ(s.drag->air_density, 1.23);
    EXPECT_EQ(s.drag->coefficient, 0.6);
    ASSERT_TRUE(s.wind);
    EXPECT_EQ(s.wind->model, WindModel::book);
    EXPECT_EQ(s.wind->direction.x, 1.0);
    EXPECT_EQ(s.wind->direction.y, 0.0);
    ASSERT_TRUE(s.ground);
    EXPECT_EQ(s.ground->y, 100.0);
    ASSERT_TRUE(s.obstacles);
    EXPECT_EQ(s.obstacles->count, 15);
    EXPECT_EQ(s.obstacles->radius, 20.0);
    EXPECT_EQ(s.obstacles->mass, 100.0);
    EXPECT_TRUE(s.obstacles->integer_spawn);
    EXPECT_EQ(s.obstacles->region_min.x, 312.0);
    EXPECT_EQ(s.obstacles->region_min.y, 120.0);
    EXPECT_EQ(s.obstacles->region_max.x, 712.0);
    EXPECT_EQ(s.obstacles->region_max.y, 304.0);
    EXPECT_TRUE(s.obstacle.empty());
    const Layout layout = make_layout(s);
    EXPECT_EQ(layout.particle_position.size(), 1000u);
    EXPECT_EQ(layout.obstacle_center.size(), 15u);
}

TEST(SceneToml, BookTextPresetHasTheTextColumnOfTheDesignTable) {
    const Scene s = scene_file("book-text.toml");
    expect_shared_book_values(s);
    EXPECT_EQ(s.wind->speed, 10.0);
    EXPECT_EQ(s.ground->restitution, 0.6);
    EXPECT_EQ(s.obstacles->restitution, 0.6);
    EXPECT_EQ(s.obstacles->overlap_tolerance, 0.0);
    EXPECT_TRUE(s.world.wrap_y);
    EXPECT_EQ(s.particles->spawn_min.y, 384.0);
    EXPECT_EQ(s.particles->spawn_max.y, 434.0);
}

TEST(SceneToml, BookCodePresetHasTheCodeColumnOfTheDesignTable) {
    const Scene s = scene_file("book-code.toml");
    expect_shared_book_values(s);
    EXPECT_EQ(s.wind->speed, 0.1);
    EXPECT_EQ(s.ground->restitution, 0.2);
    EXPECT_EQ(s.obstacles->restitution, 0.2);
    EXPECT_EQ(s.obstacles->overlap_tolerance, 1.0);
    EXPECT_FALSE(s.world.wrap_y);
    EXPECT_EQ(s.particles->spawn_min.y, 718.0);
    EXPECT_EQ(s.particles->spawn_max.y, 768.0);
}

TEST(SceneToml, EveryShippedSceneLoads) {
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(scenes_dir)) {
        if (entry.path().extension() != ".toml") continue;
        names.insert(entry.path().filename().string());
        SCOPED_TRACE(entry.path().string());
        EXPECT_NO_THROW(load_scene_file(entry.path().string()));
    }
    for (const char* required : {"book-text.toml", "book-code.toml", "free-fall.toml", "drop-ground.toml",
                                 "drop-obstacle.toml", "wind.toml", "smoke.toml", "wedged.toml",
                                 "spawned-inside.toml", "grazing.toml", "fast-small-obstacle.toml"})
        EXPECT_EQ(names.count(required), 1u) << required;
}

TEST(SceneToml, SmallScenesAreShort) {
    for (const auto& entry : std::filesystem::directory_iterator(scenes_dir)) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() != ".toml" || name.rfind("book-", 0) == 0) continue;
        EXPECT_LE(load_scene_file(entry.path().string()).run.t_end, 10.0) << name;
    }
}

// The hard-case scenes must actually pose the case their comments describe.
TEST(SceneToml, HardCaseScenesPoseTheirCase) {
    const Scene smoke = scene_file("smoke.toml");
    ASSERT_FALSE(smoke.particle.empty());
    EXPECT_EQ(smoke.particle[0].mass, 0.001);
    EXPECT_EQ(smoke.particle[0].radius, 0.05);
    EXPECT_TRUE(smoke.drag && smoke.gravity);
    EXPECT_EQ(smoke.run.dt, 0.1);

    const Scene wedged = scene_file("wedged.toml");
    ASSERT_EQ(wedged.obstacle.size(), 2u);
    const ObstacleDef& a = wedged.obstacle[0];
    const ObstacleDef& b = wedged.obstacle[1];
    EXPECT_LT(std::hypot(a.center.x - b.center.x, a.center.y - b.center.y), a.radius + b.radius);

    const Scene inside = scene_file("spawned-inside.toml");
    ASSERT_FALSE(inside.particle.empty());
    ASSERT_FALSE(inside.obstacle.empty());
    for (const ParticleDef& p : inside.particle) {
        const Vec2d c = inside.obstacle[0].center;
        EXPECT_LT(std::hypot(p.position.x - c.x, p.position.y - c.y), inside.obstacle[0].radius);
    }

    const Scene grazing = scene_file("grazing.toml");
    ASSERT_EQ(grazing.obstacle.size(), 1u);
    bool tangent = false;
    for (const ParticleDef& p : grazing.particle) {
        EXPECT_EQ(p.velocity.y, 0.0);
        tangent |= p.position.y - grazing.obstacle[0].center.y == grazing.obstacle[0].radius + p.radius;
    }
    EXPECT_TRUE(tangent);

    const Scene fast = scene_file("fast-small-obstacle.toml");
    ASSERT_EQ(fast.particle.size(), 1u);
    ASSERT_EQ(fast.obstacle.size(), 1u);
    EXPECT_EQ(fast.run.collisions, CollisionMode::discrete);
    EXPECT_GT(fast.particle[0].velocity.x * fast.run.dt, 2.0 * (fast.particle[0].radius + fast.obstacle[0].radius));
}

// ---- every key is read ----------------------------------------------------------------

constexpr const char* every_key = R"(
[world]
width = 200.0
height = 150
wrap_x = false
wrap_y = true

[run]
integrator = "rk4"
dt = 0.025
t_end = 2
scalar = "double"
collisions = "swept"
response = "impulse"
seed = 42
adaptive_tolerance = 1e-6
substep_safety = 0.25
contact_loads = "keep"

[particles]
count = 3
mass = 2.5
radius = 0.3
spawn_min = [10, 20]
spawn_max = [30.5, 40]
integer_spawn = true
velocity = [1.5, -2]

[[particle]]
position = [5, 6]
velocity = [7, 8]
mass = 9
radius = 0.5

[[particle]]
mass = 3

[gravity]
acceleration = [0.5, -3.7]

[drag]
air_density = 1.0
coefficient = 0.47

[wind]
speed = 4
direction = [0, 2]
model = "relative"

[ground]
y = -5
restitution = 1

[obstacles]
count = 2
radius = 3
mass = inf
restitution = 0.25
overlap_tolerance = 0.5
region_min = [50, 60]
region_max = [70, 80]
integer_spawn = false

[[obstacle]]
center = [1, 2]
radius = 4
mass = 5
restitution = 0
overlap_tolerance = 0.125
)";

TEST(SceneToml, EveryKeyOfTheFormatIsRead) {
    const Scene s = parse_scene(every_key, "all.toml");
    EXPECT_EQ(s.source, "all.toml");
    EXPECT_EQ(s.world.width, 200.0);
    EXPECT_EQ(s.world.height, 150.0);
    EXPECT_FALSE(s.world.wrap_x);
    EXPECT_TRUE(s.world.wrap_y);

    EXPECT_EQ(s.run.integrator, IntegratorKind::rk4);
    EXPECT_EQ(s.run.dt, 0.025);
    EXPECT_EQ(s.run.t_end, 2.0);
    EXPECT_EQ(s.run.scalar, ScalarKind::f64);
    EXPECT_EQ(s.run.collisions, CollisionMode::swept);
    EXPECT_EQ(s.run.response, ResponseMode::impulse);
    EXPECT_EQ(s.run.seed, 42u);
    EXPECT_EQ(s.run.adaptive_tolerance, 1e-6);
    EXPECT_EQ(s.run.substep_safety, 0.25);
    EXPECT_EQ(s.run.contact_loads, ContactLoads::keep);

    ASSERT_TRUE(s.particles);
    EXPECT_EQ(s.particles->count, 3);
    EXPECT_EQ(s.particles->mass, 2.5);
    EXPECT_EQ(s.particles->radius, 0.3);
    EXPECT_EQ(s.particles->spawn_min.x, 10.0);
    EXPECT_EQ(s.particles->spawn_min.y, 20.0);
    EXPECT_EQ(s.particles->spawn_max.x, 30.5);
    EXPECT_EQ(s.particles->spawn_max.y, 40.0);
    EXPECT_TRUE(s.particles->integer_spawn);
    EXPECT_EQ(s.particles->velocity.x, 1.5);
    EXPECT_EQ(s.particles->velocity.y, -2.0);

    ASSERT_EQ(s.particle.size(), 2u);
    EXPECT_EQ(s.particle[0].position.x, 5.0);
    EXPECT_EQ(s.particle[0].position.y, 6.0);
    EXPECT_EQ(s.particle[0].velocity.x, 7.0);
    EXPECT_EQ(s.particle[0].velocity.y, 8.0);
    EXPECT_EQ(s.particle[0].mass, 9.0);
    EXPECT_EQ(s.particle[0].radius, 0.5);
    EXPECT_EQ(s.particle[1].mass, 3.0);
    EXPECT_EQ(s.particle[1].radius, ParticleDef{}.radius);  // unset keys keep their defaults

    ASSERT_TRUE(s.gravity);
    EXPECT_EQ(s.gravity->acceleration.x, 0.5);
    EXPECT_EQ(s.gravity->acceleration.y, -3.7);
    ASSERT_TRUE(s.drag);
    EXPECT_EQ(s.drag->air_density, 1.0);
    EXPECT_EQ(s.drag->coefficient, 0.47);
    ASSERT_TRUE(s.wind);
    EXPECT_EQ(s.wind->speed, 4.0);
    EXPECT_EQ(s.wind->direction.x, 0.0);
    EXPECT_EQ(s.wind->direction.y, 2.0);
    EXPECT_EQ(s.wind->model, WindModel::relative);
    ASSERT_TRUE(s.ground);
    EXPECT_EQ(s.ground->y, -5.0);
    EXPECT_EQ(s.ground->restitution, 1.0);

    ASSERT_TRUE(s.obstacles);
    EXPECT_EQ(s.obstacles->count, 2);
    EXPECT_EQ(s.obstacles->radius, 3.0);
    EXPECT_EQ(s.obstacles->mass, std::numeric_limits<double>::infinity());
    EXPECT_EQ(s.obstacles->restitution, 0.25);
    EXPECT_EQ(s.obstacles->overlap_tolerance, 0.5);
    EXPECT_EQ(s.obstacles->region_min.x, 50.0);
    EXPECT_EQ(s.obstacles->region_min.y, 60.0);
    EXPECT_EQ(s.obstacles->region_max.x, 70.0);
    EXPECT_EQ(s.obstacles->region_max.y, 80.0);
    EXPECT_FALSE(s.obstacles->integer_spawn);

    ASSERT_EQ(s.obstacle.size(), 1u);
    EXPECT_EQ(s.obstacle[0].center.x, 1.0);
    EXPECT_EQ(s.obstacle[0].center.y, 2.0);
    EXPECT_EQ(s.obstacle[0].radius, 4.0);
    EXPECT_EQ(s.obstacle[0].mass, 5.0);
    EXPECT_EQ(s.obstacle[0].restitution, 0.0);
    EXPECT_EQ(s.obstacle[0].overlap_tolerance, 0.125);
}

TEST(SceneToml, ContactLoadsDefaultToTheBooksDropAndRejectOtherValues) {
    EXPECT_EQ(parse_scene("[run]\n", "t.toml").run.contact_loads, ContactLoads::drop);
    const std::string e = error_of("[run]\ncontact_loads = \"add\"\n");
    EXPECT_NE(e.find("bad.toml:2:17: run.contact_loads: unknown value \"add\" (expected one of: drop, keep)"),
              std::string::npos)
        << e;
}

TEST(SceneToml, AbsentTablesStayAbsent) {
    for (const char* doc : {"", "[run]\ndt = 0.05\n", "[world]\nwidth = 10\n[[particle]]\n"}) {
        SCOPED_TRACE(doc);
        const Scene s = parse_scene(doc, "empty.toml");
        EXPECT_FALSE(s.particles);
        EXPECT_FALSE(s.gravity);
        EXPECT_FALSE(s.drag);
        EXPECT_FALSE(s.wind);
        EXPECT_FALSE(s.ground);
        EXPECT_FALSE(s.obstacles);
        EXPECT_TRUE(s.obstacle.empty());
        EXPECT_FALSE(s.run.response);
    }
}

TEST(SceneToml, EmptyTableIsPresentWithDefaults) {
    const Scene s = parse_scene("[drag]\n[ground]\n", "t.toml");
    ASSERT_TRUE(s.drag);
    EXPECT_EQ(s.drag->air_density, DragDef{}.air_density);
    EXPECT_EQ(s.drag->coefficient, DragDef{}.coefficient);
    ASSERT_TRUE(s.ground);
    EXPECT_EQ(s.ground->restitution, GroundDef{}.restitution);
    EXPECT_FALSE(s.gravity);
}

TEST(SceneToml, IntegerIsAcceptedWhereAFloatIsExpected) {
    const Scene s = parse_scene("[run]\ndt = 1\n[ground]\ny = -3\n[gravity]\nacceleration = [0, -10]\n", "t.toml");
    EXPECT_EQ(s.run.dt, 1.0);
    EXPECT_EQ(s.ground->y, -3.0);
    EXPECT_EQ(s.gravity->acceleration.y, -10.0);
}

TEST(SceneToml, InfiniteMassIsAnImmovableObstacle) {
    const Scene s = parse_scene("[obstacles]\nmass = inf\n[[obstacle]]\nmass = +inf\n", "t.toml");
    EXPECT_TRUE(std::isinf(s.obstacles->mass));
    EXPECT_TRUE(std::isinf(s.obstacle[0].mass));
    // Nowhere else is inf a value.
    EXPECT_EQ(error_of("[[particle]]\nmass = inf\n"), "bad.toml:2:8: particle.0.mass must be a finite number (got inf)");
    EXPECT_EQ(error_of("[obstacles]\nradius = inf\n"), "bad.toml:2:10: obstacles.radius must be a finite number (got inf)");
}

// ---- errors: one table-driven test per message ---------------------------------------

struct ErrorCase {
    const char* name;
    const char* toml;
    std::vector<std::string> overrides;
    const char* what;  // the whole expected what()
    std::vector<std::string> labels = {};  // how messages name the overrides (empty: --set)
};

void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.name; }

class SceneTomlError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(SceneTomlError, NamesFileLineColumnAndKey) {
    EXPECT_EQ(error_of(GetParam().toml, GetParam().overrides, GetParam().labels), GetParam().what);
}

const ErrorCase error_cases[] = {
    // unknown keys and tables
    {"unknown_key_suggested", "[world]\nwidht = 5\n", {}, "bad.toml:2:1: unknown key 'world.widht' (did you mean 'world.width'?)"},
    {"unknown_key_unlike_any", "\n[ground]\ncolour = 1\n", {}, "bad.toml:3:1: unknown key 'ground.colour'"},
    {"unknown_key_in_second_particle", "[[particle]]\nmass = 1\n[[particle]]\nmas = 1\n", {},
     "bad.toml:4:1: unknown key 'particle.1.mas' (did you mean 'particle.1.mass'?)"},
    {"unknown_key_in_obstacle", "[[obstacle]]\ncentre = [1, 2]\n", {},
     "bad.toml:2:1: unknown key 'obstacle.0.centre' (did you mean 'obstacle.0.center'?)"},
    {"unknown_subtable", "[run.limits]\n", {}, "bad.toml:1:6: unknown key 'run.limits'"},
    {"unknown_table_suggested", "[gravit]\n", {}, "bad.toml:1:2: unknown table 'gravit' (did you mean 'gravity'?)"},
    {"unknown_array_table_suggested", "[[obstacl]]\n", {}, "bad.toml:1:3: unknown table 'obstacl' (did you mean 'obstacle'?)"},
    {"unknown_table_unlike_any", "[plot]\n", {}, "bad.toml:1:2: unknown table 'plot'"},
    {"key_outside_tables", "dt = 0.1\n", {}, "bad.toml:1:1: unknown key 'dt' outside any table (did you mean 'run.dt'?)"},
    {"key_outside_tables_unlike_any", "colour = 1\n", {}, "bad.toml:1:1: unknown key 'colour' outside any table"},
    // wrong types
    {"string_for_bool", "[world]\nwrap_x = \"yes\"\n", {}, "bad.toml:2:10: world.wrap_x must be true or false (got a string)"},
    {"string_for_number", "[run]\ndt = \"fast\"\n", {}, "bad.toml:2:6: run.dt must be a number (got a string)"},
    {"bool_for_number", "[drag]\ncoefficient = true\n", {}, "bad.toml:2:15: drag.coefficient must be a number (got a boolean)"},
    {"integral_float_for_integer", "[particles]\ncount = 10.0\n", {},
     "bad.toml:2:9: particles.count must be an integer (got a floating-point number; write 10 without a decimal point)"},
    {"fractional_float_for_integer", "[obstacles]\ncount = 2.5\n", {},
     "bad.toml:2:9: obstacles.count must be an integer (got a floating-point number)"},
    {"huge_float_for_integer", "[obstacles]\ncount = 1e20\n", {},
     "bad.toml:2:9: obstacles.count must be an integer (got a floating-point number)"},
    {"string_for_seed", "[run]\nseed = \"1\"\n", {}, "bad.toml:2:8: run.seed must be an integer (got a string)"},
    {"float_for_seed", "[run]\nseed = 1.5\n", {}, "bad.toml:2:8: run.seed must be an integer (got a floating-point number)"},
    {"number_for_enum", "[run]\nscalar = 64\n", {},
     "bad.toml:2:10: run.scalar must be a string, one of: listing, float, double (got an integer)"},
    {"value_for_world", "world = 5\n", {}, "bad.toml:1:9: 'world' must be a table, written [world] (got an integer)"},
    {"array_for_particles", "[[particles]]\n", {},
     "bad.toml:1:1: 'particles' must be a table, written [particles] (got an array)"},
    {"table_for_particle", "[particle]\n", {},
     "bad.toml:1:1: 'particle' must be an array of tables, written [[particle]] (got a table)"},
    {"value_for_obstacle", "obstacle = \"none\"\n", {},
     "bad.toml:1:12: 'obstacle' must be an array of tables, written [[obstacle]] (got a string)"},
    {"value_in_particle_array", "particle = [1]\n", {}, "bad.toml:1:13: particle.0 must be a table (got an integer)"},
    // arrays [x, y]
    {"number_for_vector", "[gravity]\nacceleration = 9.8\n", {},
     "bad.toml:2:16: gravity.acceleration must be an array of 2 numbers [x, y] (got a floating-point number)"},
    {"three_elements", "[particles]\nspawn_min = [1, 2, 3]\n", {},
     "bad.toml:2:13: particles.spawn_min must be an array of 2 numbers [x, y] (got 3 elements)"},
    {"one_element", "[[particle]]\nposition = [1]\n", {},
     "bad.toml:2:12: particle.0.position must be an array of 2 numbers [x, y] (got 1 elements)"},
    {"string_element", "[particles]\nspawn_min = [1, \"a\"]\n", {},
     "bad.toml:2:17: particles.spawn_min[1] must be a number (got a string)"},
    // non-finite numbers
    {"nan_dt", "[run]\ndt = nan\n", {}, "bad.toml:2:6: run.dt must be a finite number (got nan)"},
    {"inf_ground", "[ground]\ny = inf\n", {}, "bad.toml:2:5: ground.y must be a finite number (got inf)"},
    {"inf_particles_mass", "[particles]\nmass = inf\n", {}, "bad.toml:2:8: particles.mass must be a finite number (got inf)"},
    {"inf_vector_element", "[wind]\ndirection = [inf, 0]\n", {},
     "bad.toml:2:14: wind.direction[0] must be a finite number (got inf)"},
    {"nan_vector_element", "[gravity]\nacceleration = [0, nan]\n", {},
     "bad.toml:2:20: gravity.acceleration[1] must be a finite number (got nan)"},
    {"nan_obstacles_mass", "[obstacles]\nmass = nan\n", {},
     "bad.toml:2:8: obstacles.mass must be a finite number or inf (got nan)"},
    {"minus_inf_obstacle_mass", "[[obstacle]]\nmass = -inf\n", {},
     "bad.toml:2:8: obstacle.0.mass must be a finite number or inf (got -inf)"},
    // out-of-range values
    {"zero_width", "[world]\nwidth = 0\n", {}, "bad.toml:2:9: world.width must be > 0 (got 0)"},
    {"negative_height", "[world]\nheight = -1\n", {}, "bad.toml:2:10: world.height must be > 0 (got -1)"},
    {"negative_dt", "[run]\ndt = -0.1\n", {}, "bad.toml:2:6: run.dt must be > 0 (got -0.1)"},
    {"zero_t_end", "[run]\nt_end = 0\n", {}, "bad.toml:2:9: run.t_end must be > 0 (got 0)"},
    {"negative_seed", "[run]\nseed = -1\n", {}, "bad.toml:2:8: run.seed must be >= 0 (got -1)"},
    {"zero_adaptive_tolerance", "[run]\nadaptive_tolerance = 0\n", {},
     "bad.toml:2:22: run.adaptive_tolerance must be > 0 (got 0)"},
    {"adaptive_atol_twice", "[run]\nadaptive_tolerance = 1e-3\nadaptive_atol = 1e-4\n", {},
     "bad.toml:3:17: run.adaptive_atol and run.adaptive_tolerance are one setting (the older name); give one"},
    {"negative_adaptive_rtol", "[run]\nadaptive_rtol = -1e-3\n", {},
     "bad.toml:2:17: run.adaptive_rtol must be >= 0 (got -0.001)"},
    {"zero_substep_safety", "[run]\nsubstep_safety = 0\n", {}, "bad.toml:2:18: run.substep_safety must be in (0, 1] (got 0)"},
    {"large_substep_safety", "[run]\nsubstep_safety = 1.5\n", {},
     "bad.toml:2:18: run.substep_safety must be in (0, 1] (got 1.5)"},
    {"negative_count", "[particles]\ncount = -1\n", {}, "bad.toml:2:9: particles.count must be >= 0 (got -1)"},
    {"count_beyond_int", "[particles]\ncount = 3000000000\n", {},
     "bad.toml:2:9: particles.count must be at most 2147483647 (got 3000000000)"},
    {"negative_obstacle_count", "[obstacles]\ncount = -3\n", {}, "bad.toml:2:9: obstacles.count must be >= 0 (got -3)"},
    {"zero_particles_mass", "[particles]\nmass = 0\n", {}, "bad.toml:2:8: particles.mass must be > 0 (got 0)"},
    {"zero_particles_radius", "[particles]\nradius = 0\n", {}, "bad.toml:2:10: particles.radius must be > 0 (got 0)"},
    {"negative_particle_mass", "[[particle]]\nmass = -1\n", {}, "bad.toml:2:8: particle.0.mass must be > 0 (got -1)"},
    {"negative_particle_radius", "[[particle]]\nradius = -1\n", {}, "bad.toml:2:10: particle.0.radius must be > 0 (got -1)"},
    {"zero_obstacles_radius", "[obstacles]\nradius = 0\n", {}, "bad.toml:2:10: obstacles.radius must be > 0 (got 0)"},
    {"zero_obstacles_mass", "[obstacles]\nmass = 0\n", {}, "bad.toml:2:8: obstacles.mass must be > 0 (got 0)"},
    {"zero_obstacle_radius", "[[obstacle]]\nradius = 0\n", {}, "bad.toml:2:10: obstacle.0.radius must be > 0 (got 0)"},
    {"negative_obstacle_mass", "[[obstacle]]\nmass = -100\n", {}, "bad.toml:2:8: obstacle.0.mass must be > 0 (got -100)"},
    {"ground_restitution_above_one", "[ground]\nrestitution = 1.5\n", {},
     "bad.toml:2:15: ground.restitution must be in [0, 1] (got 1.5)"},
    {"obstacles_restitution_negative", "[obstacles]\nrestitution = -0.1\n", {},
     "bad.toml:2:15: obstacles.restitution must be in [0, 1] (got -0.1)"},
    {"obstacle_restitution_above_one", "[[obstacle]]\nrestitution = 2\n", {},
     "bad.toml:2:15: obstacle.0.restitution must be in [0, 1] (got 2)"},
    {"negative_air_density", "[drag]\nair_density = -1\n", {}, "bad.toml:2:15: drag.air_density must be >= 0 (got -1)"},
    {"negative_drag_coefficient", "[drag]\ncoefficient = -0.6\n", {},
     "bad.toml:2:15: drag.coefficient must be >= 0 (got -0.6)"},
    {"negative_wind_speed", "[wind]\nspeed = -10\n", {}, "bad.toml:2:9: wind.speed must be >= 0 (got -10)"},
    {"zero_wind_direction", "[wind]\ndirection = [0, 0.0]\n", {}, "bad.toml:2:13: wind.direction must not be [0, 0]"},
    {"negative_obstacles_tolerance", "[obstacles]\noverlap_tolerance = -1\n", {},
     "bad.toml:2:21: obstacles.overlap_tolerance must be >= 0 (got -1)"},
    {"negative_obstacle_tolerance", "[[obstacle]]\noverlap_tolerance = -0.5\n", {},
     "bad.toml:2:21: obstacle.0.overlap_tolerance must be >= 0 (got -0.5)"},
    {"spawn_min_above_default_max", "[particles]\nspawn_min = [700, 0]\n", {},
     "bad.toml:2:13: particles.spawn_min must not exceed particles.spawn_max (x: 700 > 612)"},
    {"spawn_max_below_default_min", "[particles]\nspawn_max = [0, 700]\n", {},
     "bad.toml:2:13: particles.spawn_min must not exceed particles.spawn_max (x: 412 > 0)"},
    {"region_min_above_max_in_y", "[obstacles]\nregion_min = [312, 400]\n", {},
     "bad.toml:2:14: obstacles.region_min must not exceed obstacles.region_max (y: 400 > 304)"},
    {"integer_spawn_without_integer", "[particles]\ninteger_spawn = true\nspawn_min = [1.2, 0]\nspawn_max = [1.5, 2]\n", {},
     "bad.toml:3:13: with integer_spawn, particles.spawn_min .. particles.spawn_max holds no integer x coordinate (1.2 .. 1.5)"},
    {"integer_spawn_beyond_exact", "[run]\nscalar = \"double\"\n[obstacles]\nregion_min = [0, -1e300]\nregion_max = [1, 1]\n", {},
     "bad.toml:4:14: with integer_spawn, obstacles.region_min .. obstacles.region_max must lie within +-2^53 (y)"},
    // the libc generator: the listing's int bounds and srand's unsigned seed
    {"libc_fractional_bounds", "[particles]\ngenerator = \"libc\"\nspawn_min = [0.5, 0]\nspawn_max = [10, 10]\n", {},
     "bad.toml:3:13: with generator = \"libc\", particles.spawn_min .. particles.spawn_max must be whole numbers within an int (x: 0.5 .. 10)"},
    {"libc_seed_beyond_unsigned", "[run]\nseed = 4294967296\n[obstacles]\ngenerator = \"libc\"\n", {},
     "bad.toml:2:8: run.seed = 4294967296: generator = \"libc\" seeds srand, which takes 0 .. 4294967295"},
    {"unknown_generator", "[particles]\ngenerator = \"rand\"\n", {},
     "bad.toml:2:13: particles.generator: unknown value \"rand\" (expected one of: suite, libc)"},
    // enum names
    {"unknown_integrator", "[run]\nintegrator = \"rk5\"\n", {},
     "bad.toml:2:14: run.integrator: unknown value \"rk5\" (expected one of: book, euler, symplectic, heun, rk4, adaptive, implicit, substep)"},
    {"unknown_scalar", "[run]\nscalar = \"single\"\n", {},
     "bad.toml:2:10: run.scalar: unknown value \"single\" (expected one of: listing, float, double)"},
    {"unknown_collisions", "[run]\ncollisions = \"continuous\"\n", {},
     "bad.toml:2:14: run.collisions: unknown value \"continuous\" (expected one of: discrete, swept, split)"},
    {"unknown_response", "[run]\nresponse = \"spring\"\n", {},
     "bad.toml:2:12: run.response: unknown value \"spring\" (expected one of: force, impulse)"},
    {"unknown_wind_model", "[wind]\nmodel = \"absolute\"\n", {},
     "bad.toml:2:9: wind.model: unknown value \"absolute\" (expected one of: book, relative)"},
    // overrides: the override is named instead of a position
    {"override_out_of_range", "[run]\ndt = 0.1\n", {"run.dt=-1"}, "--set run.dt=-1: run.dt must be > 0 (got -1)"},
    {"override_creates_bad_table", "", {"drag.coefficient=-0.6"},
     "--set drag.coefficient=-0.6: drag.coefficient must be >= 0 (got -0.6)"},
    {"override_unknown_key", "[run]\n", {"run.dtt=1"}, "--set run.dtt=1: unknown key 'run.dtt' (did you mean 'run.dt'?)"},
    {"override_unknown_table", "", {"gravty.acceleration=[0, -1]"},
     "--set gravty.acceleration=[0, -1]: unknown table 'gravty' (did you mean 'gravity'?)"},
    {"override_bare_string_enum", "", {"run.integrator=rk5"},
     "--set run.integrator=rk5: run.integrator: unknown value \"rk5\" (expected one of: book, euler, symplectic, heun, rk4, adaptive, implicit, substep)"},
    {"override_bare_string_for_number", "", {"run.dt=fast"}, "--set run.dt=fast: run.dt must be a number (got a string)"},
    {"override_newline_does_not_add_keys", "", {"run.dt=1\nrun.t_end=5"},
     "--set run.dt=1\nrun.t_end=5: run.dt must be a number (got a string)"},
    {"override_float_for_integer", "", {"particles.count=2.5"},
     "--set particles.count=2.5: particles.count must be an integer (got a floating-point number)"},
    {"override_bad_array_element", "", {"particles.spawn_min=[0, nan]"},
     "--set particles.spawn_min=[0, nan]: particles.spawn_min[1] must be a finite number (got nan)"},
    {"override_breaks_relation_with_file", "[particles]\nspawn_min = [400, 0]\n", {"particles.spawn_max=[300, 10]"},
     "--set particles.spawn_max=[300, 10]: particles.spawn_min must not exceed particles.spawn_max (x: 400 > 300)"},
    {"override_inline_table_is_validated", "[world]\nwidth = 5\n", {"world={width=-1}"},
     "--set world={width=-1}: world.width must be > 0 (got -1)"},
    {"override_inf_outside_obstacle_mass", "[ground]\n", {"ground.y=inf"},
     "--set ground.y=inf: ground.y must be a finite number (got inf)"},
    {"override_second_is_named", "", {"run.dt=0.5", "run.t_end=-2"}, "--set run.t_end=-2: run.t_end must be > 0 (got -2)"},
    {"override_without_equals", "", {"run.dt"}, "--set run.dt: expected KEY=VALUE"},
    {"override_empty_key", "", {" =1"}, "--set  =1: expected KEY=VALUE, the key is empty"},
    {"override_empty_component", "", {"run..dt=1"}, "--set run..dt=1: the key 'run..dt' has an empty component"},
    {"override_index_out_of_range", "[[particle]]\n", {"particle.1.mass=2"},
     "--set particle.1.mass=2: particle.1: no such entry (particle has entries 0..0)"},
    {"override_index_into_empty_array", "particle = []\n", {"particle.0.mass=2"},
     "--set particle.0.mass=2: particle.0: no such entry (particle is empty)"},
    {"override_huge_index", "[[particle]]\n", {"particle.99999999999999999999999.mass=2"},
     "--set particle.99999999999999999999999.mass=2: particle.99999999999999999999999: no such entry (particle has entries 0..0)"},
    {"override_array_without_index", "[[particle]]\n", {"particle.mass=2"},
     "--set particle.mass=2: 'particle' is an array: address an entry by index, e.g. particle.0.mass"},
    {"override_index_without_array", "", {"particle.0.mass=2"},
     "--set particle.0.mass=2: 'particle' has no entries to address by index: the scene has no particle"},
    {"override_bad_value_in_entry", "[[obstacle]]\n[[obstacle]]\n", {"obstacle.1.mass=-inf"},
     "--set obstacle.1.mass=-inf: obstacle.1.mass must be a finite number or inf (got -inf)"},
    // values the scene's arithmetic cannot hold (scene files compute in float by default)
    {"float_position_overflows", "[[particle]]\nposition = [1e308, 0]\n", {},
     "bad.toml:2:13: particle.0.position[0] = 1e+308 does not fit in the scene's float arithmetic (run.scalar): "
     "the largest is 3.40282e+38"},
    {"float_mass_underflows", "[particles]\nmass = 1e-50\n", {},
     "bad.toml:2:8: particles.mass = 1e-50 is lost in the scene's float arithmetic (run.scalar): nonzero values must "
     "be at least 1.17549e-38"},
    {"float_ground_overflows", "[ground]\ny = 1e39\n", {},
     "bad.toml:2:5: ground.y = 1e+39 does not fit in the scene's float arithmetic (run.scalar): the largest is 3.40282e+38"},
    {"float_area_overflows", "[[particle]]\nradius = 1e20\n", {},
     "bad.toml:2:10: particle.0.radius = 1e+20: its area pi r^2 does not fit in the scene's float arithmetic (run.scalar)"},
    {"double_mass_subnormal", "[run]\nscalar = \"double\"\n[[particle]]\nmass = 1e-320\n", {},
     "bad.toml:4:8: particle.0.mass = 9.99989e-321 is lost in the scene's double arithmetic (run.scalar): nonzero "
     "values must be at least 2.22507e-308"},
    // relations between run keys, blamed on the key's line
    {"too_many_steps", "[run]\nt_end = 1e18\n", {},
     "bad.toml:2:9: run.t_end / run.dt = 1e+18 s / 0.1 s = 1e+19 steps: more than the limit of 1e+09 steps"},
    {"tiny_dt", "[run]\nscalar = \"double\"\ndt = 1e-300\n", {},
     "bad.toml:3:6: run.t_end / run.dt = 30 s / 1e-300 s = 3e+301 steps: more than the limit of 1e+09 steps"},
    {"t_end_not_whole_steps", "[run]\ndt = 0.1\nt_end = 1.05\n", {},
     "bad.toml:3:9: run.t_end = 1.05 s is not a whole number of steps of run.dt = 0.1 s"},
    {"swept_needs_impulse", "[run]\ncollisions = \"swept\"\n", {},
     "bad.toml:2:14: swept collisions apply the impulse at the contact time: they need run.response = \"impulse\" "
     "(--response impulse)"},
    {"adaptive_tolerance_below_rounding",
     "[run]\nscalar = \"double\"\nintegrator = \"adaptive\"\nadaptive_tolerance = 1e-300\n", {},
     "bad.toml:4:22: run.adaptive_tolerance = 1e-300 m/s is below what the scene's double arithmetic can meet: at "
     "least 2.22045e-13 m/s (1000 eps times the speed scale max(1 m/s, initial speeds, |g| dt))"},
    {"float_adaptive_tolerance_below_rounding", "[run]\nintegrator = \"adaptive\"\nadaptive_tolerance = 1e-5\n", {},
     "bad.toml:3:22: run.adaptive_tolerance = 1e-05 m/s is below what the scene's listing arithmetic can meet: at least "
     "0.000119209 m/s (1000 eps times the speed scale max(1 m/s, initial speeds, |g| dt))"},
    {"labelled_override", "", {"run.t_end=0"}, "--t-end 0: run.t_end must be > 0 (got 0)", {"--t-end 0"}},
};

INSTANTIATE_TEST_SUITE_P(Cases, SceneTomlError, ::testing::ValuesIn(error_cases),
                         [](const ::testing::TestParamInfo<ErrorCase>& param) { return std::string(param.param.name); });

// Which message toml++ gives for a syntax error is its business; where it points is ours.
TEST(SceneToml, SyntaxErrorHasFileLineAndColumn) {
    try {
        parse_scene("[run]\ndt = 0.1\nt_end = = 1\n", "bad.toml");
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("bad.toml:3:9: ", 0), 0u) << e.what();
        EXPECT_EQ(e.file, "bad.toml");
        EXPECT_EQ(e.line, 3);
        EXPECT_EQ(e.column, 9);
        EXPECT_FALSE(e.message.empty());
    }
    EXPECT_EQ(error_of("[world]\nwidth = \"abc\n").rfind("bad.toml:2:", 0), 0u);
    EXPECT_EQ(error_of("[run]\n[run]\n").rfind("bad.toml:2:", 0), 0u);  // redefined table
}

TEST(SceneToml, ErrorFieldsMatchWhat) {
    try {
        parse_scene("[run]\ndt = -1\n", "scene.toml");
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.file, "scene.toml");
        EXPECT_EQ(e.line, 2);
        EXPECT_EQ(e.column, 6);
        EXPECT_EQ(e.message, "run.dt must be > 0 (got -1)");
    }
    try {
        parse_scene("", "scene.toml", {"run.dt=-1"});
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.file, "--set run.dt=-1");
        EXPECT_EQ(e.line, 0);
        EXPECT_EQ(e.message, "run.dt must be > 0 (got -1)");
    }
}

TEST(SceneToml, OverrideValueThatIsNotUtf8IsAnError) {
    const std::string what = error_of("", {"run.integrator=\xff"});
    EXPECT_EQ(what.rfind("--set run.integrator=\xff: cannot read the value: ", 0), 0u) << what;
}

// ---- overrides ------------------------------------------------------------------------

TEST(SceneToml, OverridesChangeValues) {
    const Scene s = scene_file("book-text.toml", {"ground.restitution=1.0", "run.integrator=rk4", "run.dt=0.05",
                                                  "wind.model=\"relative\"", "particles.spawn_min=[0,0]",
                                                  "run.seed=7", "world.wrap_y=false"});
    EXPECT_EQ(s.ground->restitution, 1.0);
    EXPECT_EQ(s.run.integrator, IntegratorKind::rk4);
    EXPECT_EQ(s.run.dt, 0.05);
    EXPECT_EQ(s.wind->model, WindModel::relative);
    EXPECT_EQ(s.particles->spawn_min.x, 0.0);
    EXPECT_EQ(s.particles->spawn_min.y, 0.0);
    EXPECT_EQ(s.run.seed, 7u);
    EXPECT_FALSE(s.world.wrap_y);
    // Untouched keys keep the file's values.
    EXPECT_EQ(s.obstacles->restitution, 0.6);
    EXPECT_EQ(s.particles->spawn_max.y, 434.0);
}

TEST(SceneToml, OverrideCreatesAMissingTable) {
    const Scene s = parse_scene("[gravity]\n", "t.toml", {"drag.coefficient=0.5", "obstacles.mass=inf"});
    ASSERT_TRUE(s.drag);
    EXPECT_EQ(s.drag->coefficient, 0.5);
    EXPECT_EQ(s.drag->air_density, DragDef{}.air_density);
    ASSERT_TRUE(s.obstacles);
    EXPECT_TRUE(std::isinf(s.obstacles->mass));
    EXPECT_TRUE(s.gravity);
}

TEST(SceneToml, OverrideAddressesArrayEntriesByIndex) {
    const char* doc = "[[particle]]\nmass = 1\n[[particle]]\nmass = 1\nposition = [1, 2]\n[particles]\nspawn_min = [1, 2]\n";
    const Scene s = parse_scene(doc, "t.toml", {"particle.1.mass=2", "particles.spawn_min.0=-5"});
    EXPECT_EQ(s.particle[0].mass, 1.0);
    EXPECT_EQ(s.particle[1].mass, 2.0);
    EXPECT_EQ(s.particle[1].position.x, 1.0);  // merged into the entry, not replacing it
    EXPECT_EQ(s.particles->spawn_min.x, -5.0);
    EXPECT_EQ(s.particles->spawn_min.y, 2.0);
}

TEST(SceneToml, OverrideWithInlineTableReplacesTheTable) {
    const Scene s = parse_scene("[world]\nwidth = 5\nheight = 7\n[[particle]]\nmass = 4\nradius = 2\n", "t.toml",
                                {"world={width=9}", "particle.0={mass=3}"});
    EXPECT_EQ(s.world.width, 9.0);
    EXPECT_EQ(s.world.height, WorldDef{}.height);
    EXPECT_EQ(s.particle[0].mass, 3.0);
    EXPECT_EQ(s.particle[0].radius, ParticleDef{}.radius);
}

TEST(SceneToml, LaterOverrideWinsAndWhitespaceIsTrimmed) {
    const Scene s = parse_scene("", "t.toml", {"run.dt=0.2", " run . dt = 0.3 ", "run.integrator= heun "});
    EXPECT_EQ(s.run.dt, 0.3);
    EXPECT_EQ(s.run.integrator, IntegratorKind::heun);
}

// ---- files ----------------------------------------------------------------------------

TEST(SceneToml, LoadedSceneNamesItsFile) {
    const std::string path = scenes_dir + "/free-fall.toml";
    EXPECT_EQ(load_scene_file(path).source, path);
    EXPECT_EQ(load_scene_file(path, {"run.dt=0.01"}).run.dt, 0.01);
}

TEST(SceneToml, ErrorInLoadedFileNamesThePath) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("eulerlab_scene_test_" + std::to_string(::getpid()) + ".toml");
    {
        std::ofstream out(path);
        out << "# a comment\n[run]\ndt = 0\n";
    }
    try {
        load_scene_file(path.string());
        ADD_FAILURE() << "no error";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()), path.string() + ":3:6: run.dt must be > 0 (got 0)");
    }
    std::filesystem::remove(path);
}

TEST(SceneToml, UnreadableFileIsASceneError) {
    const std::string missing = scenes_dir + "/no-such-scene.toml";
    try {
        load_scene_file(missing);
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()), missing + ": cannot read scene file: No such file or directory");
        EXPECT_EQ(e.line, 0);
    }
    try {
        load_scene_file(scenes_dir);
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()), scenes_dir + ": cannot read scene file: is a directory");
    }
    // Opens, but reading from offset 0 fails (unmapped): a read error, not an empty scene.
    try {
        load_scene_file("/proc/self/mem");
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()), "/proc/self/mem: cannot read scene file: read error");
    }
}

}  // namespace
}  // namespace eulerlab
