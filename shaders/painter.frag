#version 400 core
// Coverage of the painter's primitives. Capsules (round-capped segments, and discs as
// zero-length ones) and rings are signed-distance shapes: for the distance d from the pixel
// centre to the shape's boundary (negative inside), coverage = clamp(0.5 − d, 0, 1), a one-pixel
// anti-aliased edge. Glyphs take their coverage from the FreeType atlas, flat triangles from
// MSAA alone. With u_hard_edges set (single-coverage groups, shaded per sample) coverage is
// 0 or 1 at each sample, so that the stencil can let each sample be blended exactly once.
in vec2 v_pixel;
in vec4 v_color;
flat in vec4 v_shape;
flat in vec2 v_size;
in vec2 v_uv;
flat in int v_kind;

uniform sampler2D u_atlas;
uniform bool u_hard_edges;

out vec4 o_color;

float segment_distance(vec2 p, vec2 a, vec2 b) {
  vec2 ab = b - a;
  float h = clamp(dot(p - a, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
  return length(p - a - h * ab);
}

void main() {
  float d = -1.0;  // signed distance to the boundary, pixels
  if (v_kind == 1) {
    d = segment_distance(v_pixel, v_shape.xy, v_shape.zw) - v_size.x;
  } else if (v_kind == 2) {
    d = abs(length(v_pixel - v_shape.xy) - v_size.x) - v_size.y;
  }
  float coverage = u_hard_edges ? step(d, 0.0) : clamp(0.5 - d, 0.0, 1.0);
  if (v_kind == 3) coverage = texture(u_atlas, v_uv).r;
  if (coverage <= 0.0) discard;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
