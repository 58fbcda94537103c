// Fuzz target: the options that run, reference and compare share (cli/cli_common.h),
// parsed as the command line gives them and applied to a shipped scene, as far as the
// command goes before it simulates or writes anything. The input is the argument list,
// one argument per line. The SCENE argument picks a shipped scene when its name ends
// like one (book-code.toml, ...), else drop-ground.toml, so mutations stay on the
// options instead of on files.
//
// A finding is a crash, a sanitizer report, or an escape other than CLI11's usage
// errors and CommandError (each aborts the process).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "cli/cli_common.h"

#ifndef EULERLAB_SCENES_DIR
#error "EULERLAB_SCENES_DIR must name the shipped scenes"
#endif

namespace {

constexpr const char* scenes[] = {"book-code.toml", "book-text.toml", "drop-ground.toml", "smoke.toml",
                                  "wedged.toml",    "grazing.toml",   "free-fall.toml",   "wind.toml"};

std::string shipped_scene(const std::string& arg) {
    for (const char* s : scenes) {
        const std::string name = s;
        if (arg.size() >= name.size() && arg.compare(arg.size() - name.size(), name.size(), name) == 0)
            return std::string(EULERLAB_SCENES_DIR) + "/" + name;
    }
    return std::string(EULERLAB_SCENES_DIR) + "/drop-ground.toml";
}

[[noreturn]] void finding(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_cli_options: %s: %s\n", what, detail.c_str());
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace eulerlab::cli;
    std::string_view in(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> args;   // CLI11 takes them last first
    while (!in.empty()) {
        const std::size_t nl = in.find('\n');
        args.emplace_back(in.substr(0, nl));
        in = nl == std::string_view::npos ? std::string_view{} : in.substr(nl + 1);
    }
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    CLI::App app{"fuzz"};
    SceneOptions o;
    add_scene_options(app, o, true);
    try {
        app.parse(reversed);
        o.scene_path = shipped_scene(o.scene_path);
        const eulerlab::Scene scene = load_scene(o);
        (void)steps_per_sample(scene, o.sample_dt);
    } catch (const CLI::Error&) {
    } catch (const CommandError&) {
    } catch (const std::exception& e) {
        finding("escaped exception (not a usage error)", e.what());
    }
    return 0;
}
