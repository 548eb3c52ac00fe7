#version 400 core
// The painter's one vertex shader. Positions arrive in pixels with y pointing down (row 0 at
// the top); they map to clip space without a flip, so row 0 lands in framebuffer row 0 and
// glReadPixels returns the image top row first.
layout(location = 0) in vec2 a_position;  // pixels
layout(location = 1) in vec4 a_color;     // straight (non-premultiplied) RGBA
layout(location = 2) in vec4 a_shape;     // capsule: endpoints a.xy, b.zw; ring: centre xy
layout(location = 3) in vec2 a_size;      // capsule: radius; ring: radius, half line width
layout(location = 4) in vec2 a_uv;        // glyph: atlas coordinates
layout(location = 5) in float a_kind;     // 0 flat, 1 capsule, 2 ring, 3 glyph

uniform vec2 u_viewport;  // width, height in pixels

out vec2 v_pixel;
out vec4 v_color;
flat out vec4 v_shape;
flat out vec2 v_size;
out vec2 v_uv;
flat out int v_kind;

void main() {
  v_pixel = a_position;
  v_color = a_color;
  v_shape = a_shape;
  v_size = a_size;
  v_uv = a_uv;
  v_kind = int(a_kind + 0.5);
  gl_Position = vec4(2.0 * a_position / u_viewport - 1.0, 0.0, 1.0);
}
