// What the batch tests share: a tiny animated scene's text, and a temporary folder to write
// scene files into.
#pragma once

#include <fmt/format.h>

#include <fstream>
#include <string>

#include "tests/unit/image/temp_dir.h"

namespace versor::test {

/// A tiny animated scene (8x8, 1 spp, a spinning box) with `frames` frames writing to
/// out/<name>.####.exr beside it.
inline std::string animatedScene(const std::string& name, int frames) {
    return fmt::format(R"({{
  "animation": {{"first_frame": 1, "last_frame": {}}},
  "camera": {{"position": [0, 1, 4], "look_at": [0, 0.5, 0]}},
  "film": {{"resolution": [8, 8], "spp": 1}},
  "output": {{"path": "out/{}.####.exr"}},
  "materials": {{"white": {{"type": "diffuse"}}}},
  "objects": [{{"shape": "box", "material": "white", "spin": {{"turns": 1}}}}],
  "environment": {{"color": [1, 1, 1]}}
}})",
                       frames, name);
}

/// A fresh temporary folder that scene files are written into.
struct SceneFolder {
    TempDir dir;

    /// Writes `text` to the file `name` in the folder and returns its path.
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir.path() / name) << text;
        return dir.file(name);
    }
};

}  // namespace versor::test
