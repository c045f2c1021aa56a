// The Dear ImGui panel (file, animation and blend weights, IK, display, joint, stats) and the help overlay.
// Called between ImGui::NewFrame and ImGui::Render; turns clicks into ViewState edits and Actions.
#pragma once

#include "anim/pose.hpp"
#include "viewer/model_state.hpp"
#include "viewer/playback.hpp"
#include "viewer/view_state.hpp"

namespace glskin::viewer {

// The panel is docked to the right edge at this width (pixels, before any DPI scale); the 3D view
// takes the rest of the window, so the panel never hides the model.
constexpr float kPanelWidth = 340.0f;

// `model` may be empty (nothing loaded yet); `demo` is null unless a lecture demo is on show.
void draw_panel(ViewState& state, const Model& model, Playback& playback, const anim::Pose& pose,
                Actions& actions, const DemoInfo* demo);

// The list of keys and mouse controls, centred on the window.
void draw_help(ViewState& state);

}  // namespace glskin::viewer
