#pragma once
// An OpenMesh importer that collects a polygon soup (positions and corner lists) instead of
// building a half-edge mesh: OpenMesh's readers parse the file, and Glint validates, triangulates
// and builds its own flat arrays. OpenMesh's own importer would drop or duplicate non-manifold
// faces silently, which would hide them from the mesh report.

#include <string>
#include <vector>

#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include "glint/mesh/triangle_mesh.hpp"

namespace glint::test {

class SoupImporter final : public OpenMesh::IO::BaseImporter {
 public:
  using VertexHandle = OpenMesh::VertexHandle;
  using FaceHandle = OpenMesh::FaceHandle;
  using HalfedgeHandle = OpenMesh::HalfedgeHandle;
  using EdgeHandle = OpenMesh::EdgeHandle;
  using Vec2f = OpenMesh::Vec2f;
  using Vec3f = OpenMesh::Vec3f;
  using Vec3d = OpenMesh::Vec3d;
  using Vec3uc = OpenMesh::Vec3uc;
  using Vec4uc = OpenMesh::Vec4uc;
  using Vec4f = OpenMesh::Vec4f;
  using Status = OpenMesh::Attributes::StatusInfo;

  // Reservations are capped by what the (already checked) file declares, never by a reader's
  // own arithmetic.
  SoupImporter(std::size_t max_vertices, std::size_t max_faces)
      : max_vertices_(max_vertices), max_faces_(max_faces) {}

  Array<glm::vec3> positions;
  Array<Index> corners;           // all polygons' corners, back to back
  Array<std::size_t> offsets{0};  // polygon p spans corners[offsets[p], offsets[p+1])
  std::string error;              // first problem seen, if any

  std::size_t polygon_count() const { return offsets.size() - 1; }

  VertexHandle add_vertex(const Vec3f& p) override {
    if (positions.size() >= max_vertices_) {
      note("the reader produced more vertices than the file declares");
      return VertexHandle();
    }
    positions.emplace_back(p[0], p[1], p[2]);
    return VertexHandle(static_cast<int>(positions.size() - 1));
  }
  VertexHandle add_vertex(const Vec3d& p) override { return add_vertex(Vec3f(p)); }
  // The PLY reader adds vertices first and sets their points afterwards.
  VertexHandle add_vertex() override { return add_vertex(Vec3f(0.f, 0.f, 0.f)); }
  void set_point(VertexHandle v, const Vec3f& p) override {
    if (v.idx() >= 0 && static_cast<std::size_t>(v.idx()) < positions.size())
      positions[static_cast<std::size_t>(v.idx())] = glm::vec3(p[0], p[1], p[2]);
  }

  FaceHandle add_face(const VHandles& handles) override {
    if (polygon_count() >= max_faces_) {
      note("the reader produced more faces than the file declares");
      return FaceHandle();
    }
    for (const VertexHandle& h : handles) {
      if (h.idx() < 0 || static_cast<std::size_t>(h.idx()) >= positions.size()) {
        note("a face refers to vertex " + std::to_string(h.idx()) + " of "
             + std::to_string(positions.size()));
        return FaceHandle();
      }
    }
    for (const VertexHandle& h : handles)
      corners.push_back(static_cast<Index>(h.idx()));
    offsets.push_back(corners.size());
    return FaceHandle(static_cast<int>(polygon_count() - 1));
  }

  void reserve(unsigned int nv, unsigned int, unsigned int nf) override {
    positions.reserve(std::min<std::size_t>(nv, max_vertices_));
    offsets.reserve(std::min<std::size_t>(nf, max_faces_) + 1);
    corners.reserve(3 * std::min<std::size_t>(nf, max_faces_));
  }
  size_t n_vertices() const override { return positions.size(); }
  size_t n_faces() const override { return polygon_count(); }
  size_t n_edges() const override { return 0; }

  // Everything else a reader may hand over (colours, texture coordinates, normals, status) is
  // not used by Glint yet.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const Vec3f&) override {}
  void set_normal(VertexHandle, const Vec3d&) override {}
  void set_color(VertexHandle, const Vec3uc&) override {}
  void set_color(VertexHandle, const Vec4uc&) override {}
  void set_color(VertexHandle, const Vec3f&) override {}
  void set_color(VertexHandle, const Vec4f&) override {}
  void set_texcoord(VertexHandle, const Vec2f&) override {}
  void set_status(VertexHandle, const Status&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
  void set_texcoord(VertexHandle, const Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
  void set_status(HalfedgeHandle, const Status&) override {}
  void set_color(EdgeHandle, const Vec3uc&) override {}
  void set_color(EdgeHandle, const Vec4uc&) override {}
  void set_color(EdgeHandle, const Vec3f&) override {}
  void set_color(EdgeHandle, const Vec4f&) override {}
  void set_status(EdgeHandle, const Status&) override {}
  void set_normal(FaceHandle, const Vec3f&) override {}
  void set_normal(FaceHandle, const Vec3d&) override {}
  void set_color(FaceHandle, const Vec3uc&) override {}
  void set_color(FaceHandle, const Vec4uc&) override {}
  void set_color(FaceHandle, const Vec3f&) override {}
  void set_color(FaceHandle, const Vec4f&) override {}
  void set_status(FaceHandle, const Status&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  void note(std::string what) {
    if (error.empty()) error = std::move(what);
  }

  std::size_t max_vertices_;
  std::size_t max_faces_;
};

}  // namespace glint::test
