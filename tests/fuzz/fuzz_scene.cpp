// Fuzz target: the scene loader (sim/scene_toml.h) on arbitrary bytes, then the plan it
// compiles to. The input is TOML text; lines after a line "#--set" are `--set`
// overrides, one per line, so mutations reach the override parser too.
//
// A finding is a crash, a sanitizer report, or any escape other than SceneError (an
// exception of another type would reach the user as exit 1 without FILE:LINE:COL), or a
// SceneError not naming the file or override at fault: each aborts the process.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "sim/plan.h"
#include "sim/run.h"
#include "sim/scene_toml.h"

namespace {

constexpr std::string_view source = "fuzz.toml";

// Plans are laid out only for scenes of modest size, so one input costs milliseconds at
// most (the memory an absurd count asks for is a separate check of the loader's).
constexpr long long max_bodies = 5000;

[[noreturn]] void finding(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_scene: %s: %s\n", what, detail.c_str());
    std::abort();
}

void split(std::string_view in, std::string& toml, std::vector<std::string>& overrides) {
    const std::string_view marker = "\n#--set\n";
    const std::size_t at = in.find(marker);
    toml = std::string(in.substr(0, at));
    if (at == std::string_view::npos) return;
    std::string_view rest = in.substr(at + marker.size());
    while (!rest.empty()) {
        const std::size_t nl = rest.find('\n');
        overrides.emplace_back(rest.substr(0, nl));
        rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    }
}

void exercise(const eulerlab::Scene& scene) {
    using namespace eulerlab;
    (void)step_count(scene.run.t_end, scene.run.dt);
    long long bodies = static_cast<long long>(scene.particle.size() + scene.obstacle.size());
    if (scene.particles) bodies += scene.particles->count;
    if (scene.obstacles) bodies += scene.obstacles->count;
    if (bodies > max_bodies) return;
    (void)compile_plan<double>(scene);
    if (scene.run.scalar != ScalarKind::f64) (void)compile_plan<float>(scene);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string toml;
    std::vector<std::string> overrides;
    split(std::string_view(reinterpret_cast<const char*>(data), size), toml, overrides);
    try {
        exercise(eulerlab::parse_scene(toml, std::string(source), overrides));
    } catch (const eulerlab::SceneError& e) {
        const std::string_view w = e.what();
        if (w.substr(0, source.size()) != source && w.substr(0, 5) != "--set")
            finding("error without the file or override at fault", e.what());
    } catch (const std::exception& e) {
        finding("escaped exception (not a SceneError)", e.what());
    }
    return 0;
}
