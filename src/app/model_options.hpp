// What several subcommands share: loading a model, picking an animation and a scene, and the times
// to evaluate. Each returns "" or a one-line reason for the caller to print.
#pragma once

#include "scene/asset.hpp"

#include <string>
#include <vector>

namespace glskin::app {

// Loads a .gltf/.glb with the loader's validation; warnings are printed to stderr unless `quiet`.
std::string load_model(const std::string& path, scene::Asset& asset, bool quiet);

// "0", "2", a name, or "none" → an animation index (-1 for none). An empty text picks animation 0
// when the file has one, else none.
std::string select_animation(const scene::Asset& asset, const std::string& text, int& index);

// "" → the file's default scene; else an index that must exist.
std::string select_scene(const scene::Asset& asset, const std::string& text, int& index);

// The times of the frames to render: one at --time T; or --frames N at 1/fps apart; or, with neither,
// one loop of the clip at fps (a single frame at t=0 without an animation). With `wrap`, times past the
// clip's end wrap around (the clip loops), so --frames can show several loops; without it they run on
// (blends loop their clips themselves, and root motion needs the unwrapped time).
std::string frame_times(const scene::Asset& asset, int animation, const std::string& time_text,
                        const std::string& frames_text, const std::string& fps_text, bool wrap,
                        std::vector<float>& times);

// The file name without folders and extension: "path/CesiumMan.gltf" → "CesiumMan".
std::string model_stem(const std::string& path);

}  // namespace glskin::app
