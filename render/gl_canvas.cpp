// The GL canvas: one OSMesa core-profile context rendering into our own buffer, three small
// shader programs (impostor spheres, ribbons, shaded triangles).
#define GL_GLEXT_PROTOTYPES
#include "render/gl_canvas.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

namespace soilbin {

namespace {

// Camera space: x right, y up, z towards the viewer. A sphere's quad faces the eye and is
// just large enough for its silhouette; each fragment intersects its ray with the sphere.
const char* kSphereVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec3 centre;
layout(location = 2) in float radius;
layout(location = 3) in vec3 colour;
uniform mat4 view;
uniform mat4 projection;
uniform int perspective;
out vec3 position;
flat out vec3 centre_view;
flat out float r;
flat out vec3 tint;
void main() {
  vec3 c = (view * vec4(centre, 1.0)).xyz;
  vec3 p;
  if (perspective == 1) {
    float d = length(c);
    float half_size = radius * d / sqrt(max(d * d - radius * radius, 1e-12));
    vec3 axis = c / d;
    vec3 right = normalize(abs(axis.y) < 0.99 ? cross(axis, vec3(0.0, 1.0, 0.0)) : cross(axis, vec3(1.0, 0.0, 0.0)));
    vec3 up = cross(right, axis);
    p = c + (corner.x * right + corner.y * up) * half_size;
  } else {
    p = c + vec3(corner * radius, 0.0);
  }
  position = p;
  centre_view = c;
  r = radius;
  tint = colour;
  gl_Position = projection * vec4(p, 1.0);
}
)";

const char* kSphereFragment = R"(#version 330 core
in vec3 position;
flat in vec3 centre_view;
flat in float r;
flat in vec3 tint;
uniform mat4 projection;
uniform int perspective;
out vec4 colour;
void main() {
  vec3 o, d;
  if (perspective == 1) {
    o = vec3(0.0);
    d = normalize(position);
  } else {
    o = vec3(position.xy, centre_view.z + 2.0 * r);
    d = vec3(0.0, 0.0, -1.0);
  }
  vec3 oc = o - centre_view;
  float b = dot(oc, d);
  float h = b * b - (dot(oc, oc) - r * r);
  if (h < 0.0) discard;
  vec3 hit = o + (-b - sqrt(h)) * d;
  vec3 n = (hit - centre_view) / r;
  vec3 light = normalize(vec3(-0.4, 0.6, 0.7));
  float shade = 0.35 + 0.65 * max(dot(n, light), 0.0);
  colour = vec4(tint * shade, 1.0);
  vec4 clip = projection * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
}
)";

// A ribbon from a to b, facing the viewer, `width` metres wide.
const char* kSegmentVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec3 a;
layout(location = 2) in vec3 b;
layout(location = 3) in float width;
layout(location = 4) in vec3 colour;
uniform mat4 view;
uniform mat4 projection;
uniform int perspective;
out vec3 tint;
out float across;
void main() {
  vec3 pa = (view * vec4(a, 1.0)).xyz, pb = (view * vec4(b, 1.0)).xyz;
  vec3 p = mix(pa, pb, corner.x);
  vec3 towards_eye = perspective == 1 ? -normalize(p) : vec3(0.0, 0.0, 1.0);
  vec3 side = cross(pb - pa, towards_eye);
  float len = length(side);
  side = len > 1e-12 ? side / len : vec3(1.0, 0.0, 0.0);
  p += side * corner.y * 0.5 * width;
  tint = colour;
  across = corner.y;
  gl_Position = projection * vec4(p, 1.0);
}
)";

const char* kSegmentFragment = R"(#version 330 core
in vec3 tint;
in float across;
out vec4 colour;
void main() { colour = vec4(tint * (1.0 - 0.35 * across * across), 1.0); }
)";

const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view;
uniform mat4 projection;
out float shade;
void main() {
  vec3 n = mat3(view) * normal;
  shade = 0.3 + 0.65 * abs(dot(normalize(n), normalize(vec3(-0.4, 0.6, 0.7))));
  gl_Position = projection * view * vec4(position, 1.0);
}
)";

const char* kMeshFragment = R"(#version 330 core
in float shade;
uniform vec3 tint;
out vec4 colour;
void main() { colour = vec4(tint * shade, 1.0); }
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

GLuint link(const char* vertex, const char* fragment) {
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vertex), f = compile(GL_FRAGMENT_SHADER, fragment);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("render: shader program does not link");
  return p;
}

void set_camera(GLuint program, const Camera& camera) {
  glUseProgram(program);
  float v[16], p[16];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      v[c * 4 + r] = static_cast<float>(camera.view(r, c));
      p[c * 4 + r] = static_cast<float>(camera.projection(r, c));
    }
  glUniformMatrix4fv(glGetUniformLocation(program, "view"), 1, GL_FALSE, v);
  glUniformMatrix4fv(glGetUniformLocation(program, "projection"), 1, GL_FALSE, p);
  const GLint persp = glGetUniformLocation(program, "perspective");
  if (persp >= 0) glUniform1i(persp, camera.perspective ? 1 : 0);
}

// Per-instance float attributes `sizes` (in floats) from location 1 on, after the quad corner.
void instanced_attributes(GLuint buffer, std::initializer_list<int> sizes) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  int stride = 0;
  for (int s : sizes) stride += s;
  int offset = 0, location = 1;
  for (int s : sizes) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, s, GL_FLOAT, GL_FALSE, stride * static_cast<GLsizei>(sizeof(float)),
                          reinterpret_cast<void*>(offset * sizeof(float)));
    glVertexAttribDivisor(location, 1);
    offset += s;
    ++location;
  }
}

}  // namespace

struct GlCanvas::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> pixels;
  GLuint vao = 0, quad = 0, instances = 0;
  GLuint spheres = 0, segments = 0, mesh = 0;
};

GlCanvas::GlCanvas(int width, int height) : impl_(new Impl), width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument("render: image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is out of range (1..16384)");
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->context) throw std::runtime_error("render: cannot create an OSMesa GL 3.3 core context");
  impl_->pixels.assign(static_cast<std::size_t>(width) * height * 4, 255);
  if (!OSMesaMakeCurrent(impl_->context, impl_->pixels.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(impl_->context);
    throw std::runtime_error("render: cannot make the OSMesa context current");
  }
  glViewport(0, 0, width, height);
  glGenVertexArrays(1, &impl_->vao);
  glBindVertexArray(impl_->vao);
  glGenBuffers(1, &impl_->quad);
  glGenBuffers(1, &impl_->instances);
  impl_->spheres = link(kSphereVertex, kSphereFragment);
  impl_->segments = link(kSegmentVertex, kSegmentFragment);
  impl_->mesh = link(kMeshVertex, kMeshFragment);
  clear();
}

GlCanvas::~GlCanvas() {
  if (impl_->context) OSMesaDestroyContext(impl_->context);
}

void GlCanvas::clear(float r, float g, float b) {
  glClearColor(r, g, b, 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void GlCanvas::draw_spheres(const Camera& camera, const std::vector<SphereInstance>& spheres) {
  if (spheres.empty()) return;
  set_camera(impl_->spheres, camera);
  glEnable(GL_DEPTH_TEST);
  const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  glBindBuffer(GL_ARRAY_BUFFER, impl_->quad);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->instances);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(spheres.size() * sizeof(SphereInstance)), spheres.data(),
               GL_STREAM_DRAW);
  instanced_attributes(impl_->instances, {3, 1, 3});
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(spheres.size()));
  for (GLuint k = 0; k < 4; ++k) glDisableVertexAttribArray(k);
}

void GlCanvas::draw_segments(const Camera& camera, const std::vector<SegmentInstance>& segments, bool over) {
  if (segments.empty()) return;
  set_camera(impl_->segments, camera);
  if (over) glDisable(GL_DEPTH_TEST);
  else glEnable(GL_DEPTH_TEST);
  const float quad[] = {0, -1, 1, -1, 0, 1, 1, 1};
  glBindBuffer(GL_ARRAY_BUFFER, impl_->quad);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->instances);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(segments.size() * sizeof(SegmentInstance)),
               segments.data(), GL_STREAM_DRAW);
  instanced_attributes(impl_->instances, {3, 3, 1, 3});
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(segments.size()));
  for (GLuint k = 0; k < 5; ++k) glDisableVertexAttribArray(k);
  glEnable(GL_DEPTH_TEST);
}

void GlCanvas::draw_mesh(const Camera& camera, const TriangleMesh& mesh, const std::array<float, 3>& colour) {
  if (mesh.faces.empty()) return;
  std::vector<float> tri;
  tri.reserve(mesh.faces.size() * 18);
  for (std::size_t t = 0; t < mesh.faces.size(); ++t) {
    const Vec3 n = mesh.face_normal(t);
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = mesh.corner(t, k);
      tri.insert(tri.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                             static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())});
    }
  }
  set_camera(impl_->mesh, camera);
  glUniform3f(glGetUniformLocation(impl_->mesh, "tint"), colour[0], colour[1], colour[2]);
  glEnable(GL_DEPTH_TEST);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->instances);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(tri.size() * sizeof(float)), tri.data(), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(tri.size() / 6));
  glDisableVertexAttribArray(0);
  glDisableVertexAttribArray(1);
}

const std::vector<unsigned char>& GlCanvas::pixels() {
  glFinish();
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) throw std::runtime_error("render: GL error " + std::to_string(error));
  return impl_->pixels;
}

}  // namespace soilbin
