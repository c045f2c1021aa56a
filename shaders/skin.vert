#version 330 core
// Linear blend skinning (Magnenat-Thalmann et al. 1988): the vertex is moved by the weighted sum of
// its joints' palette matrices, palette[j] = world(joint j) * inverseBind(j) (glTF 2.0, 3.7.3):
// 4 influences from JOINTS_0/WEIGHTS_0, 4 more from JOINTS_1/WEIGHTS_1 when the mesh has them.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord0;
layout(location = 3) in uvec4 a_joints0;
layout(location = 4) in vec4 a_weights0;
layout(location = 5) in uvec4 a_joints1;
layout(location = 6) in vec4 a_weights1;

uniform mat4 u_view_projection;
// Unskinned: the node's world matrix and its inverse transpose. Skinned meshes ignore the mesh
// node's own transform (glTF 2.0, 3.7.3.3): the palette already holds world-space joints.
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform bool u_skinned;
uniform bool u_eight_influences;  // JOINTS_1 present: absent integer attributes read undefined values
// The joint palette: 4 RGBA32F texels per mat4 column by column, so ~16M texels allow far more
// joints than a uniform block's 16 KB minimum (256 matrices).
uniform samplerBuffer u_palette;
// Morph targets (glTF 2.0, 3.7.2.2), applied before skinning: p += sum_t w_t * dp_t. Two RGBA32F texels
// per target and vertex, (position delta, normal delta), at (t * vertex_count + vertex) * 2.
const int kMaxMorphTargets = 32;
uniform int u_morph_targets;  // 0 = none
uniform int u_morph_vertex_count;
uniform float u_morph_weights[kMaxMorphTargets];
uniform samplerBuffer u_morph;

out vec3 v_world_position;
out vec3 v_world_normal;
out vec2 v_texcoord0;

mat4 palette_matrix(uint joint) {
  int base = int(joint) * 4;
  return mat4(texelFetch(u_palette, base), texelFetch(u_palette, base + 1), texelFetch(u_palette, base + 2),
              texelFetch(u_palette, base + 3));
}

void main() {
  vec3 position = a_position;
  vec3 normal = a_normal;
  for (int t = 0; t < u_morph_targets; ++t) {
    int texel = (t * u_morph_vertex_count + gl_VertexID) * 2;  // gl_VertexID: the index, when indexed
    position += u_morph_weights[t] * texelFetch(u_morph, texel).xyz;
    normal += u_morph_weights[t] * texelFetch(u_morph, texel + 1).xyz;
  }
  mat4 model = u_model;
  mat3 normal_matrix = u_normal_matrix;
  if (u_skinned) {
    model = a_weights0.x * palette_matrix(a_joints0.x) + a_weights0.y * palette_matrix(a_joints0.y) +
            a_weights0.z * palette_matrix(a_joints0.z) + a_weights0.w * palette_matrix(a_joints0.w);
    if (u_eight_influences) {
      model += a_weights1.x * palette_matrix(a_joints1.x) + a_weights1.y * palette_matrix(a_joints1.y) +
               a_weights1.z * palette_matrix(a_joints1.z) + a_weights1.w * palette_matrix(a_joints1.w);
    }
    // Normals transform by the inverse transpose, which keeps them outward under mirroring too.
    normal_matrix = transpose(inverse(mat3(model)));
  }
  vec4 world = model * vec4(position, 1.0);
  v_world_position = world.xyz;
  v_world_normal = normal_matrix * normal;
  v_texcoord0 = a_texcoord0;
  gl_Position = u_view_projection * world;
}
