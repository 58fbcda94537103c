// Scene files (TOML, CONTRACT.md "Scene files") read into the definition structs of
// scene.h. This header does not expose toml++: scene_toml.cpp is the only translation
// unit that includes it, so the rest of the suite never compiles the parser.
//
// Validation is strict because a typo in a scene silently changes a study: unknown keys
// and tables, wrong types (an integer is accepted where a float is expected, never the
// reverse), out-of-range and non-finite values (only an obstacle's mass may be `inf`),
// unknown enum names and arrays that are not [x, y] are all errors, reported at the
// offending key or value.
//
// Overrides (`--set KEY=VALUE`):
// - KEY is a dotted path, e.g. `ground.restitution`; an entry of [[particle]] or
//   [[obstacle]] is addressed by its 0-based index, e.g. `particle.0.mass`.
// - VALUE is read as a TOML value (`1.0`, `[0, 0]`, `"relative"`, `inf`, `{ y = 50 }`);
//   when it is not valid TOML it is taken as a bare string (so `run.integrator=rk4`
//   works without quotes). Surrounding whitespace of KEY and a bare VALUE is dropped.
// - Overrides are applied in order to the parsed document before validation, so an
//   override may create a table the file lacks (`drag.coefficient=0.6` turns drag on)
//   and is validated exactly as if it had been written in the file. A dotted KEY merges
//   into an existing table; an inline-table VALUE replaces the table it names.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scene.h"

namespace eulerlab {

// what() is "FILE:LINE:COL: message", "FILE: message" when there is no position, and
// "--set KEY=VALUE: message" when an override is at fault.
struct SceneError : std::runtime_error {
    SceneError(std::string file_, int line_, int column_, std::string message_);

    std::string file;     // the scene's source name, or "--set KEY=VALUE" for an override
    int line = 0;         // 1-based; 0 when there is no position
    int column = 0;       // 1-based; 0 when there is no position
    std::string message;  // the message without the position prefix
};

// Parses and validates a scene held in memory; source_name names it in messages and
// becomes Scene::source. labels[i], when given and not empty, is how messages name
// overrides[i] instead of "--set KEY=VALUE": the command-line option it came from
// ("--dt 0"), so that an error speaks of what the user typed.
Scene parse_scene(std::string_view toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {}, const std::vector<std::string>& labels = {});

// Reads the file at path and parses it; an unreadable file is a SceneError too.
Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides = {},
                      const std::vector<std::string>& labels = {});

}  // namespace eulerlab
