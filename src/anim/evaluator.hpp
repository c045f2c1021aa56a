// Clip evaluation: time → local TRS → world matrices → joint palettes and morph weights.
#pragma once

#include "anim/pose.hpp"
#include "anim/slerp.hpp"
#include "scene/asset.hpp"

#include <cstdint>
#include <vector>

namespace glskin::anim {

// Evaluates an asset's animations into a Pose. The asset must outlive the evaluator, must not change
// while it lives, and must have had scene::compute_hierarchy run on it (world matrices follow
// asset.node_order; a node missing from it is treated as a root).
//
// Everything is allocated in the constructor; evaluate() allocates nothing. Each channel keeps a key
// cursor between calls, so forward playback needs no search. Malformed channels (node or sampler
// out of range, wrong component count, too few values) are skipped, never a crash.
// The nodes whose world matrices a renderer reads: every skin's joints, every node with a mesh, camera or
// light (the world pass adds their ancestors). For Evaluator::restrict_world.
std::vector<int> render_nodes(const scene::Asset& asset);

class Evaluator {
 public:
  explicit Evaluator(const scene::Asset& asset);

  // Samples animation `animation` (-1, or any index out of range = the rest pose: every node's own
  // TRS / matrix) at `time` seconds, clamped to the keys; looping is the caller's job. A node with a
  // matrix and no animated TRS channel uses its matrix. Palettes: world(joint) × inverseBind(joint).
  // Equal to sample_local(animation, time) followed by finish().
  const Pose& evaluate(int animation, float time);
  const Pose& pose() const { return pose_; }

  // The two halves of evaluate(), for callers that edit the local pose in between (IK, blending).
  // sample_local fills pose().local and pose().morph_weights only (world and palettes are stale
  // until finish()). A node with a matrix and no TRS channel in the last sampled animation keeps
  // using its matrix in finish(), whatever its local TRS says; and as its world matrix (and palette entries)
  // cannot change while the clip stays selected, finish() computes them once (with those of its matrix-node
  // descendants that no channel drives), so edit the local pose, never pose().world or pose().palettes.
  // None of these allocate.
  void sample_local(int animation, float time);
  Pose& mutable_pose() { return pose_; }
  // World matrices and palettes from pose().local: update_world() then update_palettes().
  const Pose& finish();
  void update_world();     // pose().world from pose().local (finish's first half)
  void update_palettes();  // pose().palettes from pose().world (its second half)
  // The same from another local pose: copies min(local.size(), node count) entries into
  // pose().local first (the rest keep their values), then finish().
  const Pose& finish_from(const std::vector<scene::Transform>& local);

  // Restricts the world pass (update_world, finish, evaluate) to `nodes` and their ancestors; the other
  // nodes' world matrices (and palette entries of joints among them) keep whatever they last held. For
  // callers that read only some nodes (a renderer: render_nodes() below); `pose` and the default evaluate
  // every node. An empty list restores all nodes. Out-of-range indices are ignored. Allocates; call it once,
  // not per frame.
  void restrict_world(const std::vector<int>& nodes);

 private:
  struct Channel {
    const scene::Sampler* sampler;
    int node;
    int width;  // floats written: the sampler's components, at most the node's morph weight count
    scene::TargetPath path;
    int cursor;
  };

  // A key time array shared by LINEAR channels: baked clips key every channel at the same times, so
  // the key interval is found once per frame for all of them (the per-timeline cursor makes forward
  // playback search-free). k < 0 = clamped, to key `key`.
  struct Timeline {
    const float* times;
    int last;    // key count − 1
    int cursor;  // key interval of the last call, in [0, last − 1]
    int k;       // this frame's interval, or −1
    int key;     // this frame's clamped key when k < 0
    float u;     // this frame's fraction in the interval
  };
  // A LINEAR translation/scale (width 3) or rotation (width 4) channel with 2+ keys: the hot path,
  // sampled inline without the generic sampler's dispatch. `out` is a float offset into pose_.local
  // (an index, not a pointer, so copying the evaluator stays valid).
  // Rotations also name their key pairs' arcs (slerp.hpp) in arcs_: `arcs` + k for keys k, k + 1.
  struct LinearChannel {
    const float* values;
    int timeline;
    int out;
    int arcs;
  };
  // A channel whose keys all hold one value (a static track, typically scale 1): written each call
  // (an edit through mutable_pose() must not outlive the next sample_local) but never interpolated.
  struct ConstantChannel {
    float value[4];
    int width;
    int out;
  };
  struct Range {
    int begin, end;
  };
  // Four LINEAR rotation channels sampled together, their fields side by side (one load per lane, no
  // per-frame gathering): a short last set repeats its last channel in the spare lanes; `lanes` are its own.
  struct RotationSet {
    const float* values[4];
    int timeline[4];
    int arcs[4];
    int out[4];
    int lanes;
    bool shared;  // all four lanes on one timeline
    // When shared: float offsets into set_keys_ (per key, the four lanes' x, then y, z, w: 16 floats) and
    // set_arcs_ (per key interval, the four angles, then the four signed θ/sin θ: 8 floats), so the lanes
    // load without a transpose, as ozz-animation's SoA tracks.
    int keys, arc_soa;
  };
  // Consecutive vec3 channels [begin, end) on one timeline: its interval and fraction are read once for all
  // of them (a baked clip keys every channel at the same times: one run per animation).
  struct Vec3Run {
    int timeline, begin, end;
  };
  struct AnimationChannels {
    Range generic, vec3, rotation, constant, timelines, rotation_sets, vec3_runs;
  };

  // A palette entry fed by a node's world matrix: palettes[skin][joint] = world × inverse_bind.
  struct JointUse {
    int skin, joint;
    int inverse_bind;  // index into inverse_bind_
  };

  // One node of the world pass, everything it needs named up front: built by build_steps() whenever the
  // nodes (restrict_world) or their kind (a matrix node animated by the selected clip) change.
  struct WorldStep {
    int node;
    int parent;  // -1: a root
    int local;   // float offset of its R·S lane in local_soa_, or -1: the node's matrix instead
    int uses_begin, uses_end;  // its palette entries in joint_uses_
  };
  void build_steps();

  void select(int animation);
  // The per-frame passes' bodies, each built for AVX and for baseline x86-64 by the nested structs (defined
  // beside them; anim/hot.hpp) and picked per call by the CPU, or the baseline where a test forces it:
  // sample_local, world_pass and update_palettes call them. local_matrices_body: the local R·S matrices of
  // the world pass's TRS nodes into local_soa_ (world_pass_body's first step).
  void sample_local_body(int animation, float time);
  template <bool kAvx>
  void world_pass_body(bool palettes);
  void local_matrices_body();
  void update_palettes_body();
  struct SampleClones;
  struct WorldClones;
  // World matrices in order_, and with `palettes` each joint's palette entries right after its world
  // matrix (while it is in registers): finish() = this with palettes, update_world() without.
  void world_pass(bool palettes);
  static void sample_rotation_scalar(const float* values, int arcs_at, int out, const Timeline& line,
                                     const RotationArc* arcs, float* local);

  const scene::Asset& asset_;
  Pose pose_;
  std::vector<scene::Transform> rest_;
  std::vector<std::vector<float>> rest_weights_;
  std::vector<int> order_;        // parents before children
  std::vector<int> world_order_;  // the nodes the world pass computes, in order_ (all of it by default)
  std::vector<int> parent_;       // -1 for roots (and for a parent not placed before its child)
  std::vector<uint8_t> use_matrix_;
  std::vector<std::vector<int>> skin_joints_;  // per skin: joint node, -1 when out of range
  std::vector<Channel> channels_;              // valid channels not on a fast path below, back to back
  std::vector<Timeline> timelines_;
  std::vector<LinearChannel> vec3_channels_;  // per animation, in runs of one timeline (vec3_runs_)
  std::vector<Vec3Run> vec3_runs_;
  std::vector<LinearChannel> rotation_channels_;
  std::vector<RotationSet> rotation_sets_;  // rotation_channels_ in sets of four, per animation
  std::vector<float> set_keys_, set_arcs_;  // shared sets' keys and arcs, structure of arrays
  std::vector<ConstantChannel> constant_channels_;
  std::vector<RotationArc> arcs_;  // per LINEAR rotation channel, per key interval, back to back
  std::vector<AnimationChannels> animation_channels_;  // per animation: its ranges in the four lists
  std::vector<int> animated_nodes_;                    // per animation, back to back: nodes with TRS channels
  std::vector<int> animated_begin_;                    // per animation, plus one past the end
  std::vector<glm::mat4> inverse_bind_;   // per skin, per joint, back to back (identity if missing)
  std::vector<int> skin_begin_;           // per skin, plus one past the end
  std::vector<float> scratch_;            // one sampled element (weights may be wide)
  std::vector<JointUse> joint_uses_;      // by node, back to back: the palette entries a node feeds
  std::vector<int> joint_uses_begin_;     // per node, plus one past the end
  std::vector<JointUse> unbound_joints_;  // joints naming no node: identity × inverse bind
  // Per block of 4 TRS nodes of the world pass (trs_nodes_[4b .. 4b + 3]), the 9 entries of R·S (column c,
  // row r at (3c + r) × 4), one lane per node: structure of arrays, so four nodes' quaternions become
  // matrices in one pass. A short last block repeats its last node.
  std::vector<float> local_soa_;
  std::vector<int> trs_nodes_;
  std::vector<WorldStep> steps_;  // world_order_ as the world pass walks it, static steps first
  // Per node: a matrix node the clip does not drive under static nodes only (build_steps). Their world
  // matrices and palette entries are computed by the first world pass with palettes after a build, then kept.
  std::vector<uint8_t> static_world_;
  int static_steps_ = 0;        // steps_[0, static_steps_) are the static nodes'
  bool static_pending_ = true;  // the static steps (and unbound joints' palette entries) still to compute
  // pose_.palettes[s].data(), for the world pass; refreshed when palette_owner_ is not this evaluator (its
  // first pass, or a copy's: a copy's pointers would name the original's palettes).
  std::vector<glm::mat4*> palette_data_;
  const Evaluator* palette_owner_ = nullptr;
  void refresh_palette_data();
  int current_ = -2;  // the animation pose_.local was last reset for
};

}  // namespace glskin::anim
