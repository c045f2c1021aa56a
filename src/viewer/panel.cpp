#include "viewer/panel.hpp"

#include "anim/ik/ik.hpp"
#include "scene/hierarchy.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace glskin::viewer {
namespace {

const ImVec4 kErrorColor(1.0f, 0.45f, 0.4f, 1.0f);

// Labels for nodes without a name; a fixed buffer, so listing joints allocates nothing.
const char* node_label(const scene::Asset& asset, int node, char (&buffer)[96]) {
  const std::string& name = asset.nodes[node].name;
  if (name.empty())
    std::snprintf(buffer, sizeof buffer, "node %d", node);
  else
    std::snprintf(buffer, sizeof buffer, "%s##%d", name.c_str(), node);
  return buffer;
}

void trs_rows(const char* title, const glm::vec3& t, const glm::quat& r, const glm::vec3& s) {
  ImGui::TextUnformatted(title);
  ImGui::Text("  T % .4f % .4f % .4f", t.x, t.y, t.z);
  ImGui::Text("  R % .4f % .4f % .4f % .4f (xyzw)", r.x, r.y, r.z, r.w);
  ImGui::Text("  S % .4f % .4f % .4f", s.x, s.y, s.z);
}

void file_section(ViewState& state, const Model& model, Actions& actions) {
  ImGui::TextWrapped("%s", model.asset ? model.path.c_str() : "(no model: drop a .gltf/.glb here)");
  ImGui::SetNextItemWidth(-60.0f);
  if (ImGui::InputText("##path", &state.path_field, ImGuiInputTextFlags_EnterReturnsTrue))
    actions.open_path = true;
  ImGui::SameLine();
  if (ImGui::Button("Open")) actions.open_path = true;
  if (!state.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("%s", state.error.c_str());
    ImGui::PopStyleColor();
  }
}

void timeline(Playback& playback) {
  float t = playback.time();
  ImGui::SetNextItemWidth(-1.0f);
  const float lo = playback.start(),
              hi = playback.end() > playback.start() ? playback.end() : playback.start() + 1.0f;
  if (ImGui::SliderFloat("##time", &t, lo, hi, "%.3f s")) {
    playback.playing = false;
    playback.set_time(t);
  }
  // Key ticks under the slider: one line per key time, skipping keys that land on the same pixel.
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float grab = 6.0f;  // half the slider grab, so ticks line up with where the grab centre goes
  float last_x = -1e9f;
  for (float key : playback.key_times()) {
    const float x = a.x + grab + (key - lo) / (hi - lo) * (b.x - a.x - 2.0f * grab);
    if (x - last_x < 1.0f) continue;
    last_x = x;
    draw->AddLine(ImVec2(x, b.y - 4.0f), ImVec2(x, b.y), IM_COL32(255, 200, 60, 255));
  }
}

// Play/pause, steps, loop, bind pose, speed and the timeline.
void transport(Playback& playback) {
  if (ImGui::Button(playback.playing ? "Pause" : "Play")) playback.playing = !playback.playing;
  ImGui::SameLine();
  if (ImGui::ArrowButton("##back", ImGuiDir_Left)) playback.step(-1);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##forward", ImGuiDir_Right)) playback.step(1);
  ImGui::SameLine();
  ImGui::Checkbox("loop", &playback.loop);
  ImGui::SameLine();
  ImGui::Checkbox("bind pose", &playback.bind_pose);
  ImGui::SetNextItemWidth(-60.0f);
  ImGui::SliderFloat("speed", &playback.speed, 0.0f, 4.0f, "%.2fx");
  timeline(playback);
}

// Blend mode: a weight per clip, all sampled at the playback time (each wrapped at its own length).
void blend_weights(ViewState& state, const scene::Asset& asset) {
  ImGui::Checkbox("Blend", &state.blend);
  if (!state.blend) return;
  char label[96];
  for (size_t i = 0; i < state.blend_weights.size() && i < asset.animations.size(); ++i) {
    const std::string& name = asset.animations[i].name;
    if (name.empty())
      std::snprintf(label, sizeof label, "animation %zu##blend%zu", i, i);
    else
      std::snprintf(label, sizeof label, "%s##blend%zu", name.c_str(), i);
    ImGui::SetNextItemWidth(-110.0f);
    ImGui::SliderFloat(label, &state.blend_weights[i], 0.0f, 1.0f, "%.2f");
  }
  ImGui::TextDisabled("weights are normalized; all 0 = rest pose");
}

void animation_section(ViewState& state, const Model& model, Playback& playback, Actions& actions) {
  const scene::Asset& asset = *model.asset;
  const int current = playback.animation();
  const char* preview = current < 0 ? "(none)" : asset.animations[current].name.c_str();
  char label[96];
  if (current >= 0 && asset.animations[current].name.empty()) {
    std::snprintf(label, sizeof label, "animation %d", current);
    preview = label;
  }
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::BeginCombo("##animation", preview)) {
    if (ImGui::Selectable("(none)", current < 0)) actions.select_animation = -1;
    for (int i = 0; i < static_cast<int>(asset.animations.size()); ++i) {
      const std::string& name = asset.animations[i].name;
      if (name.empty())
        std::snprintf(label, sizeof label, "animation %d##%d", i, i);
      else
        std::snprintf(label, sizeof label, "%s##%d", name.c_str(), i);
      if (ImGui::Selectable(label, i == current)) actions.select_animation = i;
    }
    ImGui::EndCombo();
  }
  transport(playback);
  ImGui::Text("%.3f / %.3f s, %zu keys", playback.time(), playback.end(), playback.key_times().size());
  blend_weights(state, asset);
}

// A combo of the model's joints; `node` is a node index (-1 = none yet). True when it changed.
bool joint_combo(const char* id, const Model& model, int& node) {
  const scene::Asset& asset = *model.asset;
  char label[96];
  const char* preview = node >= 0 ? node_label(asset, node, label) : "(pick a joint)";
  bool changed = false;
  ImGui::SetNextItemWidth(-60.0f);
  if (ImGui::BeginCombo(id, preview)) {
    for (int joint : model.joint_nodes)
      if (ImGui::Selectable(node_label(asset, joint, label), joint == node)) {
        changed = joint != node;
        node = joint;
      }
    ImGui::EndCombo();
  }
  return changed;
}

// IK on top of the animation: the chain (root, tip), the solver, the weight, the target (ctrl + left
// drag in the view, or typed) and how the last solve went.
void ik_section(ViewState& state, const Model& model, Actions& actions) {
  ViewState::Ik& ik = state.ik;
  if (ImGui::Checkbox("enable IK", &ik.enabled) && ik.enabled && ik.root < 0 && !model.joint_nodes.empty()) {
    ik.root = model.joint_nodes.front();
    ik.tip = model.joint_nodes.back();
    actions.ik_chain = true;
  }
  if (joint_combo("root", model, ik.root)) actions.ik_chain = true;
  if (joint_combo("tip", model, ik.tip)) actions.ik_chain = true;
  static constexpr anim::ik::Solver kSolvers[] = {anim::ik::Solver::TwoBone,
                                                  anim::ik::Solver::Ccd,
                                                  anim::ik::Solver::Fabrik,
                                                  anim::ik::Solver::JacobianTranspose,
                                                  anim::ik::Solver::JacobianPseudoInverse,
                                                  anim::ik::Solver::JacobianDls};
  ImGui::SetNextItemWidth(-60.0f);
  if (ImGui::BeginCombo("solver", ik.solver < 0 ? "default" : anim::ik::solver_name(kSolvers[ik.solver]))) {
    if (ImGui::Selectable("default", ik.solver < 0)) ik.solver = -1;
    for (anim::ik::Solver solver : kSolvers)
      if (ImGui::Selectable(anim::ik::solver_name(solver), ik.solver == static_cast<int>(solver)))
        ik.solver = static_cast<int>(solver);
    ImGui::EndCombo();
  }
  ImGui::SetNextItemWidth(-60.0f);
  ImGui::SliderFloat("weight", &ik.weight, 0.0f, 1.0f, "%.2f");
  ImGui::SetNextItemWidth(-60.0f);
  if (ImGui::DragFloat3("target", &ik.target.x, 0.01f)) ik.has_target = true;
  ImGui::TextDisabled("ctrl + left drag moves the target");
  if (!ik.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("%s", ik.error.c_str());
    ImGui::PopStyleColor();
  } else if (ik.enabled) {
    ImGui::Text("%d iterations, error %.5f%s", ik.iterations, ik.distance, ik.reached ? " (reached)" : "");
  }
}

void display_section(ViewState& state, const Model& model) {
  ImGui::Checkbox("skeleton", &state.show_skeleton);
  ImGui::SameLine();
  ImGui::Checkbox("axes", &state.show_axes);
  ImGui::SameLine();
  ImGui::Checkbox("names", &state.show_joint_names);
  ImGui::SameLine();
  ImGui::Checkbox("wireframe", &state.wireframe);
  ImGui::Checkbox("normals", &state.show_normals);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::SliderFloat("##normal_length", &state.normal_length, 0.005f, 0.3f, "length %.3f");
  int method = state.skinning == gpu::Skinning::Dqs ? 1 : 0;
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::Combo("##skinning", &method, "skinning: linear blend (GPU)\0skinning: dual quaternion (GPU)\0");
  state.skinning = method == 1 ? gpu::Skinning::Dqs : gpu::Skinning::Lbs;
  if (model.asset && !model.asset->cameras.empty()) {  // look through one of the file's cameras
    const auto& cameras = model.asset->cameras;
    auto label = [&](int c) {
      return c < 0 ? std::string("view: orbit camera")
                   : "view: camera " + std::to_string(c) +
                         (cameras[c].name.empty() ? "" : " '" + cameras[c].name + "'");
    };
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##view_camera", label(state.file_camera).c_str())) {
      for (int c = -1; c < static_cast<int>(cameras.size()); ++c) {
        const bool placed = c < 0 || scene::camera_node(*model.asset, model.scene, c) >= 0;
        if (!placed) ImGui::BeginDisabled();
        if (ImGui::Selectable(label(c).c_str(), state.file_camera == c)) state.file_camera = c;
        if (!placed) ImGui::EndDisabled();
      }
      ImGui::EndCombo();
    }
  }
}

// The names of `render --debug-view`, in gpu::DebugView order (split once: the panel allocates nothing per
// frame).
const std::vector<std::string>& debug_view_labels() {
  static const std::vector<std::string> labels = [] {
    std::vector<std::string> out;
    const std::string names = gpu::debug_view_names();
    size_t start = 0;
    for (size_t bar = names.find('|');; bar = names.find('|', start)) {
      out.push_back(names.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
      if (bar == std::string::npos) break;
      start = bar + 1;
    }
    return out;
  }();
  return labels;
}

// Ground and shadow, the debug view, the key light, ambient, exposure and tone mapping: what `render`
// takes as --ground, --debug-view, --light, --ambient, --exposure and --tone-mapping.
void shading_section(ViewState& state, const Model& model) {
  gpu::ShadingOptions& shading = state.shading;
  ImGui::Checkbox("ground grid (G)", &state.show_ground);
  ImGui::SameLine();
  ImGui::Checkbox("shadow (S)", &state.show_shadow);
  const std::vector<std::string>& views = debug_view_labels();
  const size_t current = static_cast<size_t>(shading.debug_view);
  ImGui::SetNextItemWidth(-90.0f);
  if (ImGui::BeginCombo("debug view", current < views.size() ? views[current].c_str() : "?")) {
    for (size_t i = 0; i < views.size(); ++i)
      if (ImGui::Selectable(views[i].c_str(), i == current))
        shading.debug_view = static_cast<gpu::DebugView>(i);
    ImGui::EndCombo();
  }
  // The key light: the first of the user's lights (render --light); none: a button adds one.
  if (shading.lights.empty()) {
    if (ImGui::Button("add a key light")) {
      shading.lights.push_back(gpu::ShadingOptions{}.lights.front());
      shading.default_key_light = false;
    }
  } else {
    gpu::PunctualLight& key = shading.lights.front();
    // Edited as the direction towards the light (as --light DX,DY,DZ takes it), normalized on the way back.
    glm::vec3 towards = -key.direction;
    ImGui::SetNextItemWidth(-90.0f);
    if (ImGui::DragFloat3("key light", &towards.x, 0.01f, -1.0f, 1.0f, "%.2f") &&
        glm::length(towards) > 1e-4f)
      key.direction = -glm::normalize(towards);
    ImGui::SetNextItemWidth(-90.0f);
    ImGui::SliderFloat("intensity", &key.intensity, 0.0f, 10.0f, "%.2f lx");
    if (shading.default_key_light && shading.file_lights && model.asset && !model.asset->lights.empty())
      ImGui::TextDisabled("the file's lights replace this default key light");
  }
  ImGui::SetNextItemWidth(-90.0f);
  ImGui::SliderFloat("ambient", &shading.ambient, 0.0f, 3.0f, "%.2f");
  ImGui::SetNextItemWidth(-90.0f);
  ImGui::SliderFloat("exposure", &shading.exposure_ev, -6.0f, 6.0f, "%+.2f EV");
  int tone = static_cast<int>(shading.tone_mapping);
  ImGui::SetNextItemWidth(-90.0f);
  if (ImGui::Combo("tone mapping", &tone, "none\0pbr-neutral\0aces\0"))
    shading.tone_mapping = static_cast<gpu::ToneMapping>(tone);
  ImGui::Checkbox("file lights", &shading.file_lights);
}

// The picked primitive's material (a left click on the mesh picks it).
void material_section(const ViewState& state) {
  if (state.material_lines.empty()) {
    ImGui::TextDisabled("left click the mesh to pick a primitive");
    return;
  }
  for (const std::string& line : state.material_lines) ImGui::TextWrapped("%s", line.c_str());
}

void joint_section(ViewState& state, const Model& model, const anim::Pose& pose) {
  const scene::Asset& asset = *model.asset;
  char label[96];
  const char* preview = "(click a joint)";
  if (state.selected_joint >= static_cast<int>(model.joint_nodes.size())) state.selected_joint = -1;
  if (state.selected_joint >= 0) preview = node_label(asset, model.joint_nodes[state.selected_joint], label);
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::BeginCombo("##joint", preview)) {
    if (ImGui::Selectable("(none)", state.selected_joint < 0)) state.selected_joint = -1;
    for (int i = 0; i < static_cast<int>(model.joint_nodes.size()); ++i)
      if (ImGui::Selectable(node_label(asset, model.joint_nodes[i], label), i == state.selected_joint))
        state.selected_joint = i;
    ImGui::EndCombo();
  }
  if (state.selected_joint < 0) return;
  const int node = model.joint_nodes[state.selected_joint];
  if (node >= static_cast<int>(pose.local.size())) return;
  ImGui::Text("node %d, parent %d", node, asset.nodes[node].parent);
  const scene::Transform& local = pose.local[node];
  trs_rows("local", local.translation, local.rotation, local.scale);
  glm::vec3 scale, translation, skew;
  glm::quat rotation;
  glm::vec4 perspective;
  if (glm::decompose(pose.world[node], scale, rotation, translation, skew, perspective))
    trs_rows("world", translation, rotation, scale);
  else
    ImGui::TextUnformatted("world: not decomposable (singular matrix)");
}

void demo_section(const DemoInfo& demo, Playback& playback) {
  ImGui::Text("demo '%s'", demo.name);
  ImGui::TextWrapped("%s", demo.summary);
  for (const std::string& line : *demo.legend) {
    ImGui::Bullet();
    ImGui::TextWrapped("%s", line.c_str());
  }
  if (demo.duration > 0.0f)
    transport(playback);
  else
    ImGui::TextUnformatted("(a still picture)");
}

void stats_section(ViewState& state, const Model& model, Actions& actions, bool demo) {
  const Stats& s = state.stats;
  if (demo)
    ImGui::Text("frame %.2f ms   %.0f FPS", s.frame_ms, s.fps);
  else
    ImGui::Text("evaluate %.1f us   frame %.2f ms   %.0f FPS", s.evaluate_us, s.frame_ms, s.fps);
  if (!demo)
    ImGui::Text("%zu vertices  %zu triangles  %zu joints", model.vertex_count, model.triangle_count,
                model.joint_count);
  ImGui::Text("%dx%d  %s", s.width, s.height, s.backend.c_str());
  ImGui::TextWrapped("%s", s.gl_renderer.c_str());
  if (ImGui::Checkbox("vsync", &state.vsync)) actions.set_vsync = true;
  ImGui::SameLine();
  if (ImGui::Button("Screenshot (P)")) actions.screenshot = true;
  ImGui::SameLine();
  if (ImGui::Button("Frame (F)")) actions.frame_all = true;
  if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
}

}  // namespace

void draw_panel(ViewState& state, const Model& model, Playback& playback, const anim::Pose& pose,
                Actions& actions, const DemoInfo* demo) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - kPanelWidth, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, display.y), ImGuiCond_Always);
  if (!ImGui::Begin("glskin  (H: help, Tab: hide)", &state.show_panel,
                    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  if (ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) file_section(state, model, actions);
  if (demo) {
    if (ImGui::CollapsingHeader("Demo", ImGuiTreeNodeFlags_DefaultOpen)) demo_section(*demo, playback);
  } else if (model.asset) {
    if (ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen))
      animation_section(state, model, playback, actions);
    if (ImGui::CollapsingHeader("IK", state.ik.enabled ? ImGuiTreeNodeFlags_DefaultOpen : 0))
      ik_section(state, model, actions);
    if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) display_section(state, model);
    if (ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) shading_section(state, model);
    if (ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen)) material_section(state);
    if (ImGui::CollapsingHeader("Joint", ImGuiTreeNodeFlags_DefaultOpen)) joint_section(state, model, pose);
  }
  if (ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen))
    stats_section(state, model, actions, demo != nullptr);
  ImGui::End();
}

void draw_help(ViewState& state) {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0.5f * size.x, 0.5f * size.y), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.9f);
  if (!ImGui::Begin("Keys and mouse", &state.show_help,
                    ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  static const char* const kRows[][2] = {
      {"left drag", "orbit"},
      {"right / middle drag, shift+left", "pan"},
      {"wheel", "zoom"},
      {"left click", "pick the nearest joint and the primitive (its material)"},
      {"ctrl + left drag", "move the IK target (IK section)"},
      {"F", "frame all"},
      {"Space", "play / pause"},
      {"Left / Right", "step one frame (1/30 s)"},
      {"Home", "rewind"},
      {"L", "loop on / off"},
      {"B", "bind pose on / off"},
      {"K / X / J", "skeleton / joint axes / joint names"},
      {"W / N", "wireframe / normals"},
      {"D", "dual quaternion / linear blend skinning"},
      {"G / S", "ground grid / shadow on the ground"},
      {"M", "next debug view (base colour, normals, ...)"},
      {"C", "look through the file's cameras (a drag: orbit again)"},
      {"P", "screenshot (glskin_view_NNNN.png)"},
      {"V", "vsync on / off"},
      {"Tab", "panel on / off"},
      {"H, F1", "this help"},
      {"Esc, Q", "quit"},
      {"drop a file", "open it"},
  };
  if (ImGui::BeginTable("keys", 2)) {
    for (const auto& row : kRows) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(row[0]);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(row[1]);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace glskin::viewer
