#include "glint/io/mesh_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <span>

#include <glm/geometric.hpp>

#include "glint/io/atomic_file.hpp"
#include "glint/mesh/error.hpp"

#include "mesh_file_parse.hpp"
#include "mesh_sequence.hpp"
#include "polygon_triangulation.hpp"
#include "scene_import.hpp"

namespace glint {

const char* to_string(MeshFormat format) {
  switch (format) {
    case MeshFormat::Obj:
      return "obj";
    case MeshFormat::Off:
      return "off";
    case MeshFormat::Ply:
      return "ply";
    case MeshFormat::Stl:
      return "stl";
    case MeshFormat::Gltf:
      return "gltf";
    case MeshFormat::Glb:
      return "glb";
    case MeshFormat::Fbx:
      return "fbx";
    case MeshFormat::Collada:
      return "collada";
    case MeshFormat::B3d:
      return "b3d";
  }
  return "?";
}

const std::vector<std::string>& mesh_file_extensions() {
  static const std::vector<std::string> extensions{".obj", ".off", ".ply", ".stl", ".gltf",
                                                   ".glb", ".fbx", ".dae", ".b3d"};
  return extensions;
}

MeshFormat mesh_format_for(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".stl") return MeshFormat::Stl;
  if (ext == ".gltf") return MeshFormat::Gltf;
  if (ext == ".glb") return MeshFormat::Glb;
  if (ext == ".fbx") return MeshFormat::Fbx;
  if (ext == ".dae") return MeshFormat::Collada;
  if (ext == ".b3d") return MeshFormat::B3d;
  std::string supported;
  for (const std::string& e : mesh_file_extensions())
    supported += (supported.empty() ? "" : ", ") + e;
  throw InputError(file.string(), "",
                   "unsupported file type '" + ext + "' (supported: " + supported + ")");
}

namespace {

detail::FileLayout parse_file(std::string_view bytes, MeshFormat format, const std::string& name,
                              detail::PolygonSoup& soup) {
  switch (format) {
    case MeshFormat::Obj:
      return detail::parse_obj(bytes, name, soup);
    case MeshFormat::Off:
      return detail::parse_off(bytes, name, soup);
    case MeshFormat::Ply:
      return detail::parse_ply(bytes, name, soup);
    case MeshFormat::Stl:
      return detail::parse_stl(bytes, name, soup);
    default:
      break;
  }
  return {};
}

}  // namespace

LoadedMesh load_mesh_from_bytes(std::string_view bytes, MeshFormat format,
                                const std::string& name) {
  if (detail::is_scene_format(format)) return detail::import_scene_from_bytes(bytes, format, name);
  if (bytes.empty()) throw InputError(name, "", "file is empty");
  detail::PolygonSoup soup;
  detail::FileLayout layout = parse_file(bytes, format, name, soup);
  if (soup.positions.empty()) throw InputError(name, "", "file holds no vertices");
  if (soup.polygon_count() == 0) throw InputError(name, "", "file holds no faces (a point cloud?)");

  LoadedMesh loaded;
  LoadReport& report = loaded.report;
  report.format = format;
  report.binary = layout.binary;
  report.warnings = std::move(layout.warnings);
  report.polygons_read = soup.polygon_count();
  // STL repeats every corner by value; a corner repeated there is a degenerate facet, not news.
  if (format != MeshFormat::Stl && soup.repeated_corners > 0)
    report.warnings.push_back(
        std::to_string(soup.repeated_corners)
        + " repeated corners were dropped from polygons; a polygon whose hole is joined by a cut "
          "(corners visited twice) may triangulate wrongly");

  TriangleMesh& mesh = loaded.mesh;
  mesh.positions = std::move(soup.positions);
  std::size_t triangles = 0;
  for (std::size_t f = 0; f < soup.polygon_count(); ++f)
    triangles += std::max<std::size_t>(soup.offsets[f + 1] - soup.offsets[f], 2) - 2;
  mesh.triangles.reserve(triangles);
  Array<glm::uvec3> pieces;
  std::optional<std::size_t> first_degenerate;
  for (std::size_t f = 0; f < soup.polygon_count(); ++f) {
    const std::span<const Index> polygon(soup.corners.data() + soup.offsets[f],
                                         soup.offsets[f + 1] - soup.offsets[f]);
    const std::size_t removed_before = report.degenerate_faces_removed;
    if (polygon.size() >= 3) {
      pieces.clear();
      detail::triangulate_polygon(polygon, mesh.positions, pieces);
      if (polygon.size() > 3) ++report.polygons_triangulated;
      for (const glm::uvec3& t : pieces) {
        if (detail::is_degenerate(mesh.positions, t))
          ++report.degenerate_faces_removed;
        else
          mesh.triangles.push_back(t);
      }
    } else {
      ++report.degenerate_faces_removed;  // fewer than three distinct corners
    }
    // The first polygon that lost a piece, wholly or in part, is the one the warning names.
    if (report.degenerate_faces_removed > removed_before && !first_degenerate) first_degenerate = f;
  }
  if (mesh.triangles.empty())
    throw InputError(name, std::string(layout.place_unit) + " " + std::to_string(soup.places[0]),
                     "all " + std::to_string(report.polygons_read)
                         + " faces are degenerate (repeated corners or no area), the first here");
  if (report.degenerate_faces_removed > 0)
    report.warnings.push_back(std::to_string(report.degenerate_faces_removed)
                              + " degenerate faces removed (the first at " + layout.place_unit + " "
                              + std::to_string(soup.places[*first_degenerate]) + ")");
  return loaded;
}

namespace {

// The checks before a mesh file is read (it exists, is a file, within the size limit); its
// format.
MeshFormat check_mesh_file(const std::filesystem::path& file, std::uintmax_t& size) {
  const std::string name = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(name, "", "no such file");
  if (std::filesystem::is_directory(status))
    throw InputError(name, "", "is a folder, not a mesh file");
  const MeshFormat format = mesh_format_for(file);
  size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(name, "", "cannot read the file size: " + ec.message());
  if (size > kMaxMeshFileBytes)
    throw InputError(name, "",
                     "file is " + std::to_string(size) + " bytes; the limit is "
                         + std::to_string(kMaxMeshFileBytes) + " bytes");
  if (size == 0) throw InputError(name, "", "file is empty");
  return format;
}

Array<char> read_bytes(const std::filesystem::path& file, std::uintmax_t size) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, "", std::string("cannot be opened: ") + std::strerror(errno));
  Array<char> bytes(static_cast<std::size_t>(size));
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
    throw InputError(name, "", "could not read the whole file");
  return bytes;
}

LoadedMesh load_one_file(const std::filesystem::path& file) {
  std::uintmax_t size = 0;
  const MeshFormat format = check_mesh_file(file, size);
  if (detail::is_scene_format(format)) return detail::import_scene(file, format);
  const Array<char> bytes = read_bytes(file, size);
  return load_mesh_from_bytes(std::string_view(bytes.data(), bytes.size()), format, file.string());
}

// A mesh file's vertices and polygons as written (before triangulation, which depends on the
// positions).
detail::PolygonSoup read_soup(const std::filesystem::path& file) {
  std::uintmax_t size = 0;
  const MeshFormat format = check_mesh_file(file, size);
  const Array<char> bytes = read_bytes(file, size);
  detail::PolygonSoup soup;
  parse_file(std::string_view(bytes.data(), bytes.size()), format, file.string(), soup);
  return soup;
}

// Largest baked cache held: frames × vertices × 12 bytes.
constexpr std::size_t kMaxSequenceBytes = std::size_t{2} << 30;

// A mesh file of a numbered sequence becomes a character with one baked clip, when every frame
// reads and has the opened frame's triangles; otherwise it stays a still mesh and the report
// says why.
void add_sequence(const std::filesystem::path& file, LoadedMesh& loaded) {
  const detail::MeshSequence sequence = detail::find_mesh_sequence(file);
  if (sequence.files.size() < 2) return;
  const std::string opened = file.filename().string();
  const auto not_a_sequence = [&](const std::string& why) {
    loaded.report.warnings.push_back("not played as the mesh sequence " + sequence.clip + " ("
                                     + std::to_string(sequence.files.size()) + " files): " + why);
  };
  if (sequence.files.size() * loaded.mesh.vertex_count() * sizeof(glm::vec3) > kMaxSequenceBytes) {
    not_a_sequence("its frames would take more than 2 GiB");
    return;
  }
  // Every frame must hold the opened frame's polygons, corner for corner; its triangles are the
  // opened frame's then (a quad's diagonal is chosen once).
  std::vector<Array<glm::vec3>> frames(sequence.files.size());
  try {
    const detail::PolygonSoup mine = read_soup(file);
    for (std::size_t f = 0; f < sequence.files.size(); ++f) {
      if (f == sequence.opened) {
        frames[f] = loaded.mesh.positions;
        continue;
      }
      const std::string frame = sequence.files[f].filename().string();
      detail::PolygonSoup other = read_soup(sequence.files[f]);
      if (other.positions.size() != mine.positions.size() || other.offsets != mine.offsets
          || other.corners != mine.corners) {
        not_a_sequence(frame + " has " + std::to_string(other.positions.size()) + " vertices and "
                       + std::to_string(other.polygon_count()) + " faces, " + opened + " "
                       + std::to_string(mine.positions.size()) + " and "
                       + std::to_string(mine.polygon_count())
                       + (other.positions.size() == mine.positions.size()
                                  && other.polygon_count() == mine.polygon_count()
                              ? ", joined otherwise"
                              : ""));
        return;
      }
      for (const glm::vec3& p : other.positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
          not_a_sequence(frame + " has a coordinate that is not a finite number");
          return;
        }
      frames[f] = std::move(other.positions);
    }
  } catch (const InputError& e) {
    not_a_sequence(std::filesystem::path(e.file()).filename().string() + ": " + e.detail());
    return;
  }
  AnimationClip clip;
  clip.name = sequence.clip;
  clip.duration_ticks = double(frames.size() - 1);
  clip.ticks_per_second = kSequenceFramesPerSecond;
  clip.rate_from_file = false;
  loaded.scene.clips = {clip};
  loaded.scene.rig.clip_frames = {std::move(frames)};
  loaded.scene.rig.clip_tracks.resize(1);
  loaded.scene.rig.clip_morph_tracks.resize(1);
  loaded.report.warnings.push_back("the mesh sequence " + sequence.files.front().filename().string()
                                   + " … " + sequence.files.back().filename().string()
                                   + " plays as clip '" + clip.name + "', "
                                   + std::to_string(sequence.files.size()) + " frames at "
                                   + std::to_string(int(kSequenceFramesPerSecond))
                                   + " frames per second (a cache gives no rate)");
}

}  // namespace

LoadedMesh load_mesh(const std::filesystem::path& file) {
  LoadedMesh loaded = load_one_file(file);
  if (!detail::is_scene_format(loaded.report.format)) add_sequence(file, loaded);
  return loaded;
}

void save_mesh(const TriangleMesh& mesh, const std::filesystem::path& file) {
  const MeshFormat format = mesh_format_for(file);
  if (format == MeshFormat::Off) return save_mesh_off(mesh, file);
  if (format != MeshFormat::Obj && format != MeshFormat::Ply)
    throw InputError(file.string(), "", "Glint writes meshes as .off, .obj or .ply only");
  write_file_atomically(file, [&](std::ostream& out) {
    out.precision(9);
    if (format == MeshFormat::Ply)
      out << "ply\nformat ascii 1.0\nelement vertex " << mesh.vertex_count()
          << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
          << mesh.face_count() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const glm::vec3& p : mesh.positions)
      out << (format == MeshFormat::Obj ? "v " : "") << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const glm::uvec3& t : mesh.triangles) {
      if (format == MeshFormat::Obj)  // OBJ counts vertices from 1
        out << "f " << t.x + 1 << ' ' << t.y + 1 << ' ' << t.z + 1 << '\n';
      else
        out << "3 " << t.x << ' ' << t.y << ' ' << t.z << '\n';
    }
  });
}

void save_mesh_off(const TriangleMesh& mesh, const std::filesystem::path& file) {
  write_file_atomically(file, [&](std::ostream& out) {
    out << "OFF\n" << mesh.vertex_count() << ' ' << mesh.face_count() << " 0\n";
    out.precision(9);
    for (const glm::vec3& p : mesh.positions)
      out << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const glm::uvec3& t : mesh.triangles)
      out << "3 " << t.x << ' ' << t.y << ' ' << t.z << '\n';
  });
}

}  // namespace glint
