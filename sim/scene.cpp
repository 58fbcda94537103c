#include "sim/scene.h"

#include <array>
#include <utility>

namespace eulerlab {

namespace {

template <class E, std::size_t N>
const char* name_of(E value, const std::array<std::pair<E, const char*>, N>& table) {
    for (const auto& [v, name] : table)
        if (v == value) return name;
    return "?";
}

template <class E, std::size_t N>
std::optional<E> value_of(const std::string& s, const std::array<std::pair<E, const char*>, N>& table) {
    for (const auto& [v, name] : table)
        if (s == name) return v;
    return std::nullopt;
}

constexpr std::array<std::pair<IntegratorKind, const char*>, 8> integrator_names{{
    {IntegratorKind::book, "book"},
    {IntegratorKind::euler, "euler"},
    {IntegratorKind::symplectic, "symplectic"},
    {IntegratorKind::heun, "heun"},
    {IntegratorKind::rk4, "rk4"},
    {IntegratorKind::adaptive, "adaptive"},
    {IntegratorKind::implicit, "implicit"},
    {IntegratorKind::substep, "substep"},
}};
constexpr std::array<std::pair<CollisionMode, const char*>, 3> collision_names{{
    {CollisionMode::discrete, "discrete"}, {CollisionMode::swept, "swept"}, {CollisionMode::split, "split"}}};
constexpr std::array<std::pair<ResponseMode, const char*>, 2> response_names{{
    {ResponseMode::force, "force"}, {ResponseMode::impulse, "impulse"}}};
constexpr std::array<std::pair<ScalarKind, const char*>, 3> scalar_names{{
    {ScalarKind::listing, "listing"}, {ScalarKind::f32, "float"}, {ScalarKind::f64, "double"}}};
constexpr std::array<std::pair<GeneratorKind, const char*>, 2> generator_names{{
    {GeneratorKind::suite, "suite"}, {GeneratorKind::libc, "libc"}}};
constexpr std::array<std::pair<WindModel, const char*>, 2> wind_names{{
    {WindModel::book, "book"}, {WindModel::relative, "relative"}}};

}  // namespace

const char* to_string(IntegratorKind k) { return name_of(k, integrator_names); }
const char* to_string(CollisionMode k) { return name_of(k, collision_names); }
const char* to_string(ResponseMode k) { return name_of(k, response_names); }
const char* to_string(ScalarKind k) { return name_of(k, scalar_names); }
const char* to_string(WindModel k) { return name_of(k, wind_names); }
const char* to_string(GeneratorKind k) { return name_of(k, generator_names); }
std::optional<IntegratorKind> parse_integrator(const std::string& s) { return value_of(s, integrator_names); }
std::optional<CollisionMode> parse_collisions(const std::string& s) { return value_of(s, collision_names); }
std::optional<ResponseMode> parse_response(const std::string& s) { return value_of(s, response_names); }
std::optional<ScalarKind> parse_scalar(const std::string& s) { return value_of(s, scalar_names); }
std::optional<WindModel> parse_wind_model(const std::string& s) { return value_of(s, wind_names); }
std::optional<GeneratorKind> parse_generator(const std::string& s) { return value_of(s, generator_names); }

namespace {
constexpr std::array<std::pair<ContactLoads, const char*>, 2> contact_loads_names{{
    {ContactLoads::drop, "drop"}, {ContactLoads::keep, "keep"}}};
}  // namespace

const char* to_string(ContactLoads k) { return name_of(k, contact_loads_names); }
std::optional<ContactLoads> parse_contact_loads(const std::string& s) { return value_of(s, contact_loads_names); }

}  // namespace eulerlab
