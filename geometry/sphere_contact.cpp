#include "geometry/sphere_contact.hpp"

#include <algorithm>
#include <map>
#include <numeric>

namespace soilbin {

namespace {

Index find_root(std::vector<Index>& parent, Index x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Whether the direction d (from the edge to the sphere's centre, perpendicular to the edge)
// lies in edge e's normal cone: d = a nA + b nB with a, b >= 0 on a convex edge.
bool in_edge_region(const MeshTopology& t, Index e, const Vec3& d, double tol) {
  const TriangleMesh& m = t.mesh;
  const Index fa = t.edge_faces[e][0], fb = t.edge_faces[e][1];
  const Vec3& na = t.face_normal[fa];
  const Vec3& nb = t.face_normal[fb];
  const double len = d.norm();
  const Vec3 dir = d / len;
  if (na.cross(nb).norm() < 1e-6) return na.dot(dir) > 0.0 && (dir - na * na.dot(dir)).norm() <= 1e-9;
  // Convex: B's third corner lies behind A's plane.
  const Vec3 a = m.vertices[t.edge_vertices[e][0]];
  Vec3 third = a;
  for (int k = 0; k < 3; ++k) {
    const Index v = m.faces[fb][k];
    if (v != t.edge_vertices[e][0] && v != t.edge_vertices[e][1]) third = m.vertices[v];
  }
  if (na.dot(third - a) >= 0.0) return false;
  // Solve dir = x na + y nb in the plane of na and nb (both perpendicular to the edge).
  const double c = na.dot(nb), da = dir.dot(na), db = dir.dot(nb);
  const double det = 1.0 - c * c;
  const double x = (da - c * db) / det, y = (db - c * da) / det;
  return x >= -tol / len && y >= -tol / len;
}

}  // namespace

MeshTopology build_topology(TriangleMesh mesh) {
  MeshTopology t;
  const std::size_t nf = mesh.faces.size();
  t.face_normal.resize(nf);
  t.face_edges.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) t.face_normal[f] = mesh.face_normal(f);
  std::map<std::pair<Index, Index>, Index> edge_of;
  std::vector<std::vector<Index>> faces_of_edge;
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      Index a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = edge_of.find(key);
      if (it == edge_of.end()) {
        it = edge_of.emplace(key, static_cast<Index>(t.edge_vertices.size())).first;
        t.edge_vertices.push_back({key.first, key.second});
        faces_of_edge.emplace_back();
      }
      t.face_edges[f][k] = it->second;
      faces_of_edge[it->second].push_back(static_cast<Index>(f));
    }
  t.edge_faces.resize(faces_of_edge.size());
  for (std::size_t e = 0; e < faces_of_edge.size(); ++e) {
    if (faces_of_edge[e].size() != 2)
      throw GeometryError("mesh edge " + std::to_string(e) + " has " + std::to_string(faces_of_edge[e].size()) +
                          " faces; a tool must be closed and manifold");
    t.edge_faces[e] = {faces_of_edge[e][0], faces_of_edge[e][1]};
  }
  // Flat patches: union of faces across edges whose two faces are coplanar.
  std::vector<Index> parent(nf);
  std::iota(parent.begin(), parent.end(), Index{0});
  for (const auto& ef : t.edge_faces)
    if (t.face_normal[ef[0]].dot(t.face_normal[ef[1]]) > 1.0 - 1e-9) {
      const Index a = find_root(parent, ef[0]), b = find_root(parent, ef[1]);
      parent[std::max(a, b)] = std::min(a, b);
    }
  t.face_patch.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) t.face_patch[f] = find_root(parent, static_cast<Index>(f));
  t.vertex_edges.resize(mesh.vertices.size());
  for (std::size_t e = 0; e < t.edge_vertices.size(); ++e)
    for (Index v : t.edge_vertices[e]) t.vertex_edges[v].push_back(static_cast<Index>(e));
  t.mesh = std::move(mesh);
  return t;
}

// Ericson, Real-Time Collision Detection, 5.1.5, with the region reported.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int& region) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) { region = 4; return a; }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) { region = 5; return b; }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) { region = 1; return a + (d1 / (d1 - d3)) * ab; }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) { region = 6; return c; }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) { region = 3; return a + (d2 / (d2 - d6)) * ac; }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    region = 2;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  region = 0;
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

void sphere_mesh_contacts(const MeshTopology& t, const TriangleIndex& index, const Vec3& c, double r,
                          std::vector<MeshContact>& out, std::vector<Index>& scratch) {
  out.clear();
  scratch.clear();
  index.near(c, r, scratch);
  const TriangleMesh& m = t.mesh;
  const double tol = 1e-12 * r;
  for (Index f : scratch) {
    int region = 0;
    const Vec3 p = closest_point_on_triangle(c, m.corner(f, 0), m.corner(f, 1), m.corner(f, 2), region);
    const Vec3 d = c - p;
    const double dist = d.norm();
    if (dist >= r || dist <= 0.0) continue;
    const Vec3& nf = t.face_normal[f];
    if (region == 0) {
      // Face: the centre must be on the outer side.
      if (d.dot(nf) <= 0.0) continue;
      out.push_back({ContactFeature::face, t.face_patch[f], p, d / dist, dist});
    } else if (region <= 3) {
      // Edge: taken once (by its first face), and only if the centre lies in the edge's own
      // region: the edge is convex and d is a positive mix of its two faces' normals. A flat
      // edge counts only straight above it (where rounding gave both faces "edge"); a
      // concave edge has no region of its own (its faces make the contacts).
      const Index e = t.face_edges[f][region - 1];
      if (t.edge_faces[e][0] != f) continue;
      if (!in_edge_region(t, e, d, tol)) continue;
      out.push_back({ContactFeature::edge, e, p, d / dist, dist});
    } else {
      // Vertex: taken once, and only if the centre lies behind the vertex along every edge
      // leaving it (otherwise an edge or a face is closer in its own region).
      const Index v = m.faces[f][region - 4];
      if (std::any_of(out.begin(), out.end(),
                      [v](const MeshContact& k) { return k.feature == ContactFeature::vertex && k.id == v; }))
        continue;
      bool inside_region = false;
      for (Index e : t.vertex_edges[v])
        for (Index g : t.edge_faces[e]) inside_region = inside_region || d.dot(t.face_normal[g]) > 0.0;
      for (Index e : t.vertex_edges[v]) {
        const Index other = t.edge_vertices[e][0] == v ? t.edge_vertices[e][1] : t.edge_vertices[e][0];
        const Vec3 along = m.vertices[other] - m.vertices[v];
        if (d.dot(along) > tol * along.norm()) inside_region = false;
      }
      if (!inside_region) continue;
      out.push_back({ContactFeature::vertex, v, p, d / dist, dist});
    }
  }
  // The same point reached through two features (a sphere exactly over a flat patch's shared
  // edge, classified differently by rounding) is one contact: keep the face.
  std::sort(out.begin(), out.end(), [](const MeshContact& a, const MeshContact& b) {
    return a.feature != b.feature ? a.feature < b.feature : a.id < b.id;
  });
  std::vector<MeshContact> kept;
  for (const MeshContact& k : out) {
    bool duplicate = false;
    for (const MeshContact& q : kept)
      if ((q.point - k.point).squaredNorm() <= (1e-9 * r) * (1e-9 * r) && q.normal.dot(k.normal) > 1.0 - 1e-9) {
        duplicate = true;
        break;
      }
    if (!duplicate) kept.push_back(k);
  }
  std::sort(kept.begin(), kept.end(), [](const MeshContact& a, const MeshContact& b) { return a.key() < b.key(); });
  out.swap(kept);
}

}  // namespace soilbin
