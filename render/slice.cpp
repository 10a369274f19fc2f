// Slices rendered off-screen: OSMesa (llvmpipe) draws the spheres as ray-cast impostors
// (one instanced quad each, exact sphere depth and shading) and the tool as shaded
// triangles; cairo then adds the frame, axes, colour bar and title, and writes the PNG.
#define GL_GLEXT_PROTOTYPES
#include "render/slice.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/colormap.hpp"

#include "render/annotate.hpp"

namespace soilbin {

using annotate::nice_step;
using annotate::text;
using annotate::tick_label;

namespace {

const char* kSphereVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec3 centre;
layout(location = 2) in float radius;
layout(location = 3) in vec3 colour;
uniform mat3 to_view;   // bed -> (u right, v up, w towards the viewer)
uniform vec4 frame;     // u0, v0, 1/(u1-u0), 1/(v1-v0)
uniform vec2 depth;     // w0, 1/(w1-w0)
out vec2 q;
out vec3 tint;
out float w_centre;
out float r;
void main() {
  vec3 c = to_view * centre;
  vec2 p = c.xy + corner * radius;
  q = corner;
  tint = colour;
  w_centre = c.z;
  r = radius;
  gl_Position = vec4(2.0 * (p.x - frame.x) * frame.z - 1.0, 2.0 * (p.y - frame.y) * frame.w - 1.0,
                     1.0 - 2.0 * (c.z - depth.x) * depth.y, 1.0);
}
)";

const char* kSphereFragment = R"(#version 330 core
in vec2 q;
in vec3 tint;
in float w_centre;
in float r;
uniform vec2 depth;
out vec4 colour;
void main() {
  float d2 = dot(q, q);
  if (d2 > 1.0) discard;
  vec3 n = vec3(q, sqrt(1.0 - d2));
  vec3 light = normalize(vec3(-0.4, 0.6, 0.7));
  float shade = 0.35 + 0.65 * max(dot(n, light), 0.0);
  colour = vec4(tint * shade, 1.0);
  float w = w_centre + n.z * r;
  gl_FragDepth = 0.5 * (1.0 - 2.0 * (w - depth.x) * depth.y) + 0.5;
}
)";

const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat3 to_view;
uniform vec4 frame;
uniform vec2 depth;
out float shade;
void main() {
  vec3 c = to_view * position;
  vec3 n = to_view * normal;
  shade = 0.35 + 0.6 * abs(dot(normalize(n), normalize(vec3(-0.4, 0.6, 0.7))));
  gl_Position = vec4(2.0 * (c.x - frame.x) * frame.z - 1.0, 2.0 * (c.y - frame.y) * frame.w - 1.0,
                     1.0 - 2.0 * (c.z - depth.x) * depth.y, 1.0);
}
)";

const char* kMeshFragment = R"(#version 330 core
in float shade;
out vec4 colour;
void main() { colour = vec4(vec3(0.62, 0.64, 0.68) * shade, 1.0); }
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("render: shader does not compile: ") + log);
  }
  return s;
}

GLuint program(const char* vertex, const char* fragment) {
  const GLuint p = glCreateProgram();
  glAttachShader(p, compile(GL_VERTEX_SHADER, vertex));
  glAttachShader(p, compile(GL_FRAGMENT_SHADER, fragment));
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("render: shader program does not link");
  return p;
}

}  // namespace

void draw_slice(const SliceFigure& f, const std::vector<Vec3>& positions, const std::vector<double>& radii,
                const std::vector<double>& values, const TriangleMesh& tool, const std::string& png_path) {
  const bool side = f.view == "side";
  if (!side && f.view != "front") throw std::runtime_error("render: unknown view '" + f.view + "' (side or front)");
  // View axes: u right, v up, w towards the viewer.
  Eigen::Matrix3d to_view;
  if (side) to_view << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // u = x, v = z, w = -y
  else to_view << 0, 1, 0, 0, 0, 1, 1, 0, 0;        // u = y, v = z, w = x
  const Vec3 a = to_view * f.lo, b = to_view * f.hi;
  double u0 = std::min(a.x(), b.x()), u1 = std::max(a.x(), b.x());
  double v0 = std::min(a.y(), b.y()), v1 = std::max(a.y(), b.y());
  // Frame: margins for title, axes and the colour bar; keep metres square.
  const int left = 90, right = 190, top = 70, bottom = 70;
  const int pw = f.width - left - right, ph = f.height - top - bottom;
  const double scale = std::min(pw / (u1 - u0), ph / (v1 - v0));
  const double uc = 0.5 * (u0 + u1), vc = 0.5 * (v0 + v1);
  u0 = uc - 0.5 * pw / scale; u1 = uc + 0.5 * pw / scale;
  v0 = vc - 0.5 * ph / scale; v1 = vc + 0.5 * ph / scale;

  // Instances: the particles inside the slab.
  std::vector<float> inst;
  const int axis = side ? 1 : 0;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    if (std::abs(positions[k][axis] - f.centre) > 0.5 * f.thickness) continue;
    const double t = (values[k] - f.value_min) / std::max(1e-300, f.value_max - f.value_min);
    const auto col = colormap(t);
    inst.insert(inst.end(), {static_cast<float>(positions[k].x()), static_cast<float>(positions[k].y()),
                             static_cast<float>(positions[k].z()), static_cast<float>(radii[k]),
                             static_cast<float>(col[0]), static_cast<float>(col[1]), static_cast<float>(col[2])});
  }
  const double w0 = std::min((to_view * f.lo).z(), (to_view * f.hi).z()) - 1.0;
  const double w1 = std::max((to_view * f.lo).z(), (to_view * f.hi).z()) + 1.0;

  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) throw std::runtime_error("render: cannot create an OSMesa GL 3.3 core context");
  std::vector<unsigned char> pixels(static_cast<std::size_t>(pw) * ph * 4);
  if (!OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, pw, ph)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("render: cannot make the OSMesa context current");
  }
  glViewport(0, 0, pw, ph);
  glClearColor(1, 1, 1, 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  GLuint vao;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  auto uniforms = [&](GLuint prog) {
    glUseProgram(prog);
    float m[9];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[c * 3 + r] = static_cast<float>(to_view(r, c));
    glUniformMatrix3fv(glGetUniformLocation(prog, "to_view"), 1, GL_FALSE, m);
    glUniform4f(glGetUniformLocation(prog, "frame"), static_cast<float>(u0), static_cast<float>(v0),
                static_cast<float>(1.0 / (u1 - u0)), static_cast<float>(1.0 / (v1 - v0)));
    glUniform2f(glGetUniformLocation(prog, "depth"), static_cast<float>(w0), static_cast<float>(1.0 / (w1 - w0)));
  };
  GLuint buffers[3];
  glGenBuffers(3, buffers);
  if (!inst.empty()) {
    const GLuint spheres = program(kSphereVertex, kSphereFragment);
    uniforms(spheres);
    const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(inst.size() * sizeof(float)), inst.data(), GL_STATIC_DRAW);
    const GLsizei stride = 7 * sizeof(float);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glVertexAttribDivisor(1, 1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    glVertexAttribDivisor(2, 1);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(4 * sizeof(float)));
    glVertexAttribDivisor(3, 1);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(inst.size() / 7));
    for (GLuint k = 0; k < 4; ++k) glDisableVertexAttribArray(k);
  }
  if (!tool.faces.empty()) {
    std::vector<float> tri;
    for (std::size_t t = 0; t < tool.faces.size(); ++t) {
      const Vec3 n = tool.face_normal(t);
      for (int k = 0; k < 3; ++k) {
        const Vec3 p = tool.corner(t, k);
        tri.insert(tri.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                               static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())});
      }
    }
    const GLuint mesh = program(kMeshVertex, kMeshFragment);
    uniforms(mesh);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[2]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(tri.size() * sizeof(float)), tri.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(tri.size() / 6));
  }
  glFinish();
  const GLenum error = glGetError();
  OSMesaDestroyContext(ctx);
  if (error != GL_NO_ERROR) throw std::runtime_error("render: GL error " + std::to_string(error));

  // Compose with cairo: the GL image (rows bottom-up), frame, axes, colour bar, title.
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, f.width, f.height);
  cairo_t* c = cairo_create(surface);
  cairo_set_source_rgb(c, 1, 1, 1);
  cairo_paint(c);
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < ph; ++y)
    for (int x = 0; x < pw; ++x) {
      const unsigned char* s = &pixels[(static_cast<std::size_t>(ph - 1 - y) * pw + x) * 4];
      auto* d = reinterpret_cast<std::uint32_t*>(data + (top + y) * stride + 4 * (left + x));
      *d = (0xffu << 24) | (static_cast<std::uint32_t>(s[0]) << 16) | (static_cast<std::uint32_t>(s[1]) << 8) | s[2];
    }
  cairo_surface_mark_dirty(surface);
  cairo_select_font_face(c, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(c, 0, 0, 0);
  cairo_set_line_width(c, 1.0);
  cairo_rectangle(c, left, top, pw, ph);
  cairo_stroke(c);
  cairo_set_font_size(c, 14);
  const double us = nice_step(u1 - u0, 8), vs = nice_step(v1 - v0, 5);
  for (double u = std::ceil(u0 / us) * us; u <= u1; u += us) {
    const double x = left + (u - u0) * scale;
    cairo_move_to(c, x, top + ph); cairo_line_to(c, x, top + ph + 6); cairo_stroke(c);
    text(c, x, top + ph + 10, tick_label(u, us), 0.5, 0.0);
  }
  for (double v = std::ceil(v0 / vs) * vs; v <= v1; v += vs) {
    const double y = top + ph - (v - v0) * scale;
    cairo_move_to(c, left - 6, y); cairo_line_to(c, left, y); cairo_stroke(c);
    text(c, left - 10, y, tick_label(v, vs), 1.0, 0.5);
  }
  cairo_set_font_size(c, 16);
  text(c, left + 0.5 * pw, f.height - 24.0, side ? "x, travel (m)" : "y, lateral (m)", 0.5, 0.5);
  cairo_save(c);
  cairo_translate(c, 24, top + 0.5 * ph);
  cairo_rotate(c, -M_PI / 2);
  text(c, 0, 0, "z (m)", 0.5, 0.5);
  cairo_restore(c);
  cairo_set_font_size(c, 20);
  text(c, 0.5 * f.width, 24, f.title, 0.5, 0.0);
  // Overlay: the outline (e.g. of the disturbed region) and its note.
  if (!f.outline.empty()) {
    cairo_save(c);
    cairo_rectangle(c, left, top, pw, ph);
    cairo_clip(c);
    cairo_set_source_rgb(c, 0.85, 0.05, 0.05);
    cairo_set_line_width(c, 2.5);
    for (const auto& seg : f.outline) {
      const Vec3 a = to_view * seg[0], b = to_view * seg[1];
      cairo_move_to(c, left + (a.x() - u0) * scale, top + ph - (a.y() - v0) * scale);
      cairo_line_to(c, left + (b.x() - u0) * scale, top + ph - (b.y() - v0) * scale);
    }
    cairo_stroke(c);
    cairo_restore(c);
  }
  if (!f.note.empty()) {
    cairo_set_font_size(c, 17);
    cairo_text_extents_t e;
    cairo_text_extents(c, f.note.c_str(), &e);
    cairo_set_source_rgba(c, 1, 1, 1, 0.85);
    cairo_rectangle(c, left + 8, top + 8, e.width + 16, e.height + 14);
    cairo_fill(c);
    cairo_set_source_rgb(c, 0.75, 0.05, 0.05);
    text(c, left + 16, top + 15, f.note, 0.0, 0.0);
  }
  // Colour bar with ticks and its label.
  const double bx = f.width - right + 40, bw = 28, by = top + 20, bh = ph - 40;
  for (int k = 0; k < static_cast<int>(bh); ++k) {
    const auto col = colormap(1.0 - k / bh);
    cairo_set_source_rgb(c, col[0], col[1], col[2]);
    cairo_rectangle(c, bx, by + k, bw, 1.2);
    cairo_fill(c);
  }
  cairo_set_source_rgb(c, 0, 0, 0);
  cairo_rectangle(c, bx, by, bw, bh);
  cairo_stroke(c);
  cairo_set_font_size(c, 14);
  const double span = f.value_max - f.value_min, ts = nice_step(span, 5);
  for (double t = std::ceil(f.value_min / ts) * ts; t <= f.value_max + 1e-9 * ts; t += ts) {
    const double y = by + bh - (t - f.value_min) / span * bh;
    cairo_move_to(c, bx + bw, y); cairo_line_to(c, bx + bw + 5, y); cairo_stroke(c);
    text(c, bx + bw + 9, y, tick_label(t, ts), 0.0, 0.5);
  }
  cairo_save(c);
  cairo_translate(c, bx - 14, by + 0.5 * bh);
  cairo_rotate(c, -M_PI / 2);
  cairo_set_font_size(c, 15);
  text(c, 0, 0, f.field_label, 0.5, 0.5);
  cairo_restore(c);
  cairo_destroy(c);
  const cairo_status_t status = cairo_surface_write_to_png(surface, png_path.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot write " + png_path + ": " + cairo_status_to_string(status));
}

}  // namespace soilbin
