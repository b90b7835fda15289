#include "glint/io/sidecar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "glint/highlights/builtin_id.hpp"
#include "glint/highlights/toon_ramp.hpp"
#include "glint/io/atomic_file.hpp"
#include "glint/io/file_set.hpp"
#include "glint/mesh/error.hpp"
#include "glint/shot/document_channels.hpp"

namespace glint {

using Json = nlohmann::ordered_json;

std::filesystem::path sidecar_path_for(const std::filesystem::path& model) {
  return model.parent_path() / (model.filename().string() + ".glint.json");
}

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr double kFloatMax = double(std::numeric_limits<float>::max());

// A number for a message: whole numbers without a fraction, others to 15 digits.
std::string shortest(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", x);
  return text;
}

Json vec(const glm::vec3& v) {
  return Json::array({v.x, v.y, v.z});
}
Json pair(float a, float b) {
  return Json::array({a, b});
}

template <class T, class Value>
Json keys_json(const Track<T>& track, Value value) {
  Json keys = Json::array();
  for (const Key<T>& k : track) {
    Json key;
    key["frame"] = k.frame;
    value(key, k.value);
    key["interpolation"] = to_string(k.interpolation);
    keys.push_back(std::move(key));
  }
  return keys;
}

Json dvec(const glm::dvec3& v) {
  return Json::array({v.x, v.y, v.z});
}

Json surface_point_json(const SurfacePoint& p) {
  return {{"face", p.face}, {"barycentric", pair(p.alpha, p.beta)}};
}

Json layer_keys_json(const LayerKeys& keys) {
  Json j = Json::object();
  for (const LayerChannelInfo& c : layer_channels())
    if (!keys[c.channel].empty())
      j[c.name] = keys_json(keys[c.channel], [](Json& key, double v) { key["value"] = v; });
  if (!keys.color.empty())
    j["color"] =
        keys_json(keys.color, [](Json& key, const glm::dvec3& v) { key["value"] = dvec(v); });
  if (!keys.visible.empty())
    j["visible"] = keys_json(keys.visible, [](Json& key, bool v) { key["value"] = v; });
  if (!keys.texture.empty())
    j["texture"] =
        keys_json(keys.texture, [](Json& key, const std::string& v) { key["value"] = v; });
  if (!keys.pin.empty())
    j["pin"] = keys_json(
        keys.pin, [](Json& key, const SurfacePoint& v) { key["value"] = surface_point_json(v); });
  return j;
}

Json layer_json(const HighlightLayer& l) {
  Json j;
  j["id"] = l.id;
  j["name"] = l.name;
  j["visible"] = l.visible;
  j["solo"] = l.solo;
  j["method"] = to_string(l.method);
  j["texture"] = l.texture;
  j["color"] = vec(l.color);
  j["intensity"] = l.intensity;
  j["blend"] = to_string(l.blend);
  Json region;
  switch (l.region.kind) {
    case LayerRegion::Kind::Whole:
      region["kind"] = "whole";
      break;
    case LayerRegion::Kind::Component:
      region["kind"] = "component";
      region["component"] = l.region.component;
      break;
    case LayerRegion::Kind::Faces:
      region["kind"] = "faces";
      region["faces"] = l.region.faces;
      break;
    case LayerRegion::Kind::Part:
      region["kind"] = "part";
      region["name"] = l.region.part;  // its faces are the model's business, not the file's
      break;
  }
  j["region"] = region;
  if (l.anchor)
    j["anchor"] = surface_point_json(*l.anchor);
  else
    j["anchor"] = nullptr;
  // Written only when it is not the default, so that files of layers that follow the maximum
  // read and write as before.
  if (l.anchor_mode != AnchorMode::Maximum) j["anchor_mode"] = to_string(l.anchor_mode);
  j["offsets"] = {{"translate", pair(l.offsets.translate_u, l.offsets.translate_v)},
                  {"rotation_degrees", l.offsets.rotation * kDegrees},
                  {"scale", pair(l.offsets.scale_u, l.offsets.scale_v)}};
  const AnjyoParams& a = l.anjyo;
  j["anjyo"] = {{"translate", pair(a.translate_u, a.translate_v)},
                {"rotation_degrees", a.rotation * kDegrees},
                {"scale", pair(a.scale_u, a.scale_v)},
                {"split", pair(a.split_u, a.split_v)},
                {"square", {{"sigma", a.square_sigma}, {"n", a.square_n}}}};
  j["threshold"] = l.threshold;
  j["softness"] = l.softness;
  j["keys"] = layer_keys_json(l.keys);
  return j;
}

// Reads a JSON value with its pointer, for messages like "/layers/2/color: expected 3 numbers".
class Field {
 public:
  Field(const Json& value, std::string pointer, const std::string& file)
      : value_(value), pointer_(std::move(pointer)), file_(file) {}

  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(file_, pointer_.empty() ? "/" : pointer_, reason);
  }

  Field operator[](const char* key) const {
    if (!value_.is_object()) fail("expected an object");
    const auto it = value_.find(key);
    if (it == value_.end()) throw InputError(file_, pointer_ + "/" + key, "missing");
    return Field(*it, pointer_ + "/" + key, file_);
  }
  bool has(const char* key) const { return value_.is_object() && value_.contains(key); }
  Field at(std::size_t i) const {
    return Field(value_[i], pointer_ + "/" + std::to_string(i), file_);
  }
  // A member under a key read from the file: escaped for the pointer (RFC 6901).
  Field member(const std::string& key, const Json& value) const {
    std::string escaped;
    for (char c : key)
      escaped += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return Field(value, pointer_ + "/" + escaped, file_);
  }

  const Json& json() const { return value_; }
  std::size_t size(const char* what) const {
    if (!value_.is_array()) fail(std::string("expected an array of ") + what);
    return value_.size();
  }

  std::string string(std::size_t max_bytes = kSidecarMaxString) const {
    if (!value_.is_string()) fail("expected a string");
    const std::string& s = value_.get_ref<const std::string&>();
    if (s.size() > max_bytes)
      fail("string of " + std::to_string(s.size()) + " bytes; the limit is "
           + std::to_string(max_bytes));
    return s;
  }
  bool boolean() const {
    if (!value_.is_boolean()) fail("expected true or false");
    return value_.get<bool>();
  }
  double number(double lo = -INFINITY, double hi = INFINITY) const {
    if (!value_.is_number()) fail("expected a number");
    const double x = value_.get<double>();
    if (!std::isfinite(x)) fail("expected a finite number");
    if (x < lo || x > hi)
      fail("expected a number between " + shortest(lo) + " and " + shortest(hi));
    return x;
  }
  // A number Glint keeps as float: finite there too (1e300 would become inf, be saved as null,
  // and the file could not be read again).
  float real(double lo = -kFloatMax, double hi = kFloatMax) const {
    return float(number(std::max(lo, -kFloatMax), std::min(hi, kFloatMax)));
  }
  std::uint32_t index() const {
    if (!value_.is_number_unsigned()
        && !(value_.is_number_integer() && value_.get<long long>() >= 0))
      fail("expected a whole number ≥ 0");
    const auto v = value_.get<unsigned long long>();
    if (v > 0xfffffffeull) fail("number too large");
    return static_cast<std::uint32_t>(v);
  }
  int whole(int lo, int hi) const {
    const double x = number(lo, hi);
    if (x != std::floor(x)) fail("expected a whole number");
    return int(x);
  }
  glm::dvec3 dvec3(double lo = -kFloatMax, double hi = kFloatMax) const {
    if (!value_.is_array() || value_.size() != 3) fail("expected 3 numbers");
    return glm::dvec3(at(0).number(lo, hi), at(1).number(lo, hi), at(2).number(lo, hi));
  }
  glm::vec3 vec3(double lo = -kFloatMax, double hi = kFloatMax) const {
    if (!value_.is_array() || value_.size() != 3) fail("expected 3 numbers");
    return glm::vec3(at(0).real(lo, hi), at(1).real(lo, hi), at(2).real(lo, hi));
  }
  std::pair<float, float> two(double lo = -kFloatMax, double hi = kFloatMax) const {
    if (!value_.is_array() || value_.size() != 2) fail("expected 2 numbers");
    return {at(0).real(lo, hi), at(1).real(lo, hi)};
  }
  // A file the sidecar names: relative, '/'-separated, inside the sidecar's folder tree. A
  // sidecar from someone else must not make Glint read or write anywhere else.
  std::string relative_path() const {
    const std::string s = string(kSidecarMaxPath);
    if (s.empty()) fail("expected a file name");
    if (s.find('\\') != std::string::npos) fail("use '/' between folders, not '\\'");
    const std::filesystem::path p(s);
    if (p.is_absolute() || p.has_root_name() || p.has_root_directory())
      fail("'" + s + "' is an absolute path; files are named relative to the sidecar's folder");
    for (const std::filesystem::path& part : p)
      if (part == "..")
        fail("'" + s + "' leaves the sidecar's folder; files must lie in it or below it");
    return s;
  }
  std::string choice(std::initializer_list<const char*> allowed) const {
    const std::string s = string();
    std::string list;
    for (const char* a : allowed) {
      if (s == a) return s;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    fail("expected one of " + list + ", found '" + s + "'");
  }

 private:
  const Json& value_;
  std::string pointer_;
  const std::string& file_;
};

// Counts the keys of a whole document against kSidecarMaxKeys before any is read.
class KeyBudget {
 public:
  void take(const Field& keys, std::size_t n) {
    used_ += n;
    if (used_ > kSidecarMaxKeys)
      keys.fail(std::to_string(used_) + " keys so far; a document holds at most "
                + std::to_string(kSidecarMaxKeys));
  }

 private:
  std::size_t used_ = 0;
};

// The parts of a file that keys are checked against.
struct KeyContext {
  const Timeline& timeline;
  KeyBudget& budget;
};

std::string frame_range(const Timeline& t) {
  return std::to_string(t.first) + "–" + std::to_string(t.last);
}

template <class T, class ReadValue>
Track<T> read_track(const Field& keys, KeyContext& context, ReadValue read_value) {
  const std::size_t n = keys.size("keys");
  context.budget.take(keys, n);
  Track<T> track;
  track.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Field key = keys.at(i);
    if (!key.json().is_object())
      key.fail("expected a key: an object with frame, value, interpolation");
    const Field frame_field = key["frame"];
    const int frame = frame_field.whole(kTimelineMinFrame, kTimelineMaxFrame);
    if (frame < context.timeline.first || frame > context.timeline.last)
      frame_field.fail("frame " + std::to_string(frame) + " lies outside the frame range "
                       + frame_range(context.timeline));
    if (!track.empty() && frame == track.back().frame)
      frame_field.fail("a second key on frame " + std::to_string(frame));
    if (!track.empty() && frame < track.back().frame)
      frame_field.fail("frame " + std::to_string(frame) + " follows frame "
                       + std::to_string(track.back().frame) + "; keys must be in frame order");
    T value = read_value(key);
    const Field how = key["interpolation"];
    const std::optional<Interpolation> interpolation = parse_interpolation(how.string());
    if (!interpolation)
      how.fail("unknown interpolation '" + how.string()
               + "' (known: constant, linear, smooth, ease)");
    track.push_back({frame, std::move(value), *interpolation});
  }
  return track;
}

SurfacePoint read_surface_point(const Field& f) {
  SurfacePoint p;
  p.face = f["face"].index();
  std::tie(p.alpha, p.beta) = f["barycentric"].two(0, 1);
  if (double(p.alpha) + double(p.beta) > 1 + 1e-6)
    f["barycentric"].fail("barycentric coordinates must not add up to more than 1");
  return p;
}

std::string known_layer_channels() {
  std::string all;
  for (const LayerChannelInfo& c : layer_channels())
    all += std::string(c.name) + ", ";
  return all + "color, visible, texture, pin";
}

LayerKeys read_layer_keys(const Field& f, KeyContext& context) {
  if (!f.json().is_object()) f.fail("expected an object of channels");
  LayerKeys keys;
  for (const auto& [name, value] : f.json().items()) {
    const Field track = f.member(name, value);
    if (const std::optional<LayerChannel> c = parse_layer_channel(name)) {
      const LayerChannelInfo& info = channel_info(*c);
      keys[*c] = read_track<double>(track, context, [&](const Field& key) {
        return key["value"].number(info.min, info.max);
      });
    } else if (name == "color") {
      keys.color = read_track<glm::dvec3>(
          track, context, [](const Field& key) { return key["value"].dvec3(0, 1); });
    } else if (name == "visible") {
      keys.visible =
          read_track<bool>(track, context, [](const Field& key) { return key["value"].boolean(); });
    } else if (name == "texture") {
      keys.texture = read_track<std::string>(track, context, [](const Field& key) {
        const Field texture = key["value"];
        const std::string id = texture.string(kSidecarMaxPath);
        return builtin_name(id) ? id : texture.relative_path();
      });
    } else if (name == "pin") {
      keys.pin = read_track<SurfacePoint>(
          track, context, [](const Field& key) { return read_surface_point(key["value"]); });
    } else {
      track.fail("unknown channel '" + name + "' (known: " + known_layer_channels() + ")");
    }
  }
  return keys;
}

// A camera's position, focal point and up that make a view (also checked for every camera key).
void check_view(const Field& camera, const glm::dvec3& position, const glm::dvec3& focal_point,
                const glm::dvec3& view_up) {
  const glm::dvec3 view = focal_point - position;
  if (!(glm::length(view) > 0))
    camera["focal_point"].fail("the camera's position and focal point are the same point");
  if (!(glm::length(view_up) > 0)) camera["view_up"].fail("view up must not be zero");
  if (!(glm::length(glm::cross(glm::normalize(view), glm::normalize(view_up))) > 1e-6))
    camera["view_up"].fail("view up is parallel to the viewing direction");
}

HighlightLayer read_layer(const Field& f, int version, KeyContext& context) {
  HighlightLayer l;
  if (version >= 2) {
    l.id = f["id"].index();
    if (l.id == 0) f["id"].fail("layer ids start at 1");
  }
  l.name = f["name"].string();
  l.visible = f["visible"].boolean();
  l.solo = f["solo"].boolean();
  l.method = f["method"].choice({"projected-texture", "halfway-vector"}) == "projected-texture"
                 ? HighlightMethod::ProjectedTexture
                 : HighlightMethod::HalfwayVector;
  const Field texture = f["texture"];
  l.texture = texture.string(kSidecarMaxPath);
  if (!builtin_name(l.texture)) l.texture = texture.relative_path();
  l.color = f["color"].vec3(0, 1);
  l.intensity = float(f["intensity"].number(0, 10));
  const std::string blend = f["blend"].choice({"normal", "add", "screen"});
  l.blend =
      blend == "add" ? BlendMode::Add : (blend == "screen" ? BlendMode::Screen : BlendMode::Normal);
  const Field region = f["region"];
  const std::string kind = region["kind"].choice({"whole", "component", "faces", "part"});
  if (kind == "part") {
    l.region.kind = LayerRegion::Kind::Part;
    l.region.part = region["name"].string(kSidecarMaxString);
    if (l.region.part.empty()) region["name"].fail("a part's name must not be empty");
  } else if (kind == "component") {
    l.region.kind = LayerRegion::Kind::Component;
    l.region.component = region["component"].index();
  } else if (kind == "faces") {
    l.region.kind = LayerRegion::Kind::Faces;
    const Field faces = region["faces"];
    const std::size_t n = faces.size("face indices");
    if (n > kSidecarMaxRegionFaces)
      faces.fail(std::to_string(n) + " faces; a region holds at most "
                 + std::to_string(kSidecarMaxRegionFaces));
    l.region.faces.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t face = faces.at(i).index();
      if (!l.region.faces.empty() && face <= l.region.faces.back())
        faces.at(i).fail("face indices must increase");
      l.region.faces.push_back(face);
    }
  }
  // Optional (files written before it existed have none).
  if (f.has("anchor") && !f["anchor"].json().is_null()) l.anchor = read_surface_point(f["anchor"]);
  if (f.has("anchor_mode"))
    l.anchor_mode = f["anchor_mode"].choice({"maximum", "surface"}) == "surface"
                        ? AnchorMode::Surface
                        : AnchorMode::Maximum;
  const Field o = f["offsets"];
  std::tie(l.offsets.translate_u, l.offsets.translate_v) = o["translate"].two(-100, 100);
  l.offsets.rotation = float(o["rotation_degrees"].number(-3600, 3600) / kDegrees);
  std::tie(l.offsets.scale_u, l.offsets.scale_v) = o["scale"].two(1e-3, 1e3);
  const Field a = f["anjyo"];
  std::tie(l.anjyo.translate_u, l.anjyo.translate_v) = a["translate"].two(-10, 10);
  l.anjyo.rotation = float(a["rotation_degrees"].number(-3600, 3600) / kDegrees);
  std::tie(l.anjyo.scale_u, l.anjyo.scale_v) = a["scale"].two(-10, 10);
  std::tie(l.anjyo.split_u, l.anjyo.split_v) = a["split"].two(-10, 10);
  l.anjyo.square_sigma = float(a["square"]["sigma"].number(0, 1));
  l.anjyo.square_n = int(a["square"]["n"].number(1, 64));
  if (double(l.anjyo.square_n) != a["square"]["n"].number())
    a["square"]["n"].fail("expected a whole number");
  l.threshold = float(f["threshold"].number(-1, 1));
  l.softness = float(f["softness"].number(0, 1));
  if (version >= 2) l.keys = read_layer_keys(f["keys"], context);
  if (l.anchor_mode == AnchorMode::Surface && !l.anchor && l.keys.pin.empty())
    f["anchor_mode"].fail("a layer pinned to the surface needs the point: an anchor or pin keys");
  if (l.anchor_mode != AnchorMode::Surface && !l.keys.pin.empty())
    f["keys"]["pin"].fail(
        "pin keys move a layer pinned to the surface; set anchor_mode to "
        "\"surface\" or remove them");
  return l;
}

}  // namespace

std::string sidecar_to_json(const HighlightDocument& document) {
  // Layers without an id yet get the next free ones, so that every file names its layers.
  HighlightDocument with_ids;
  const bool unnamed = std::any_of(document.layers.begin(), document.layers.end(),
                                   [](const HighlightLayer& l) { return l.id == 0; });
  if (unnamed) {
    with_ids = document;
    assign_layer_ids(with_ids);
  }
  const HighlightDocument& d = unnamed ? with_ids : document;
  Json j;
  j["format"] = kSidecarFormat;
  j["version"] = kSidecarVersion;
  j["model"] = {{"file", d.model_file}, {"sha256", d.model_sha256}};
  j["timeline"] = {{"first", d.timeline.first},
                   {"last", d.timeline.last},
                   {"fps", d.timeline.fps},
                   {"current", d.timeline.current}};
  if (!d.timeline.clip.empty()) j["timeline"]["clip"] = d.timeline.clip;
  j["light"] = {{"type", d.light.kind == Light::Kind::Point ? "point" : "directional"},
                {"vector", vec(d.light.vector)},
                {"keys", keys_json(d.light_keys, [](Json& key, const glm::dvec3& v) {
                   key["value"] = dvec(v);
                 })}};
  j["camera"] = {{"projection", d.camera.perspective ? "perspective" : "orthographic"},
                 {"position", vec(d.camera.position)},
                 {"focal_point", vec(d.camera.focal_point)},
                 {"view_up", vec(d.camera.view_up)},
                 {"parallel_scale", d.camera.parallel_scale},
                 {"view_angle", d.camera.view_angle},
                 {"keys", keys_json(d.camera_keys, [](Json& key, const Orbit& o) {
                    key["position"] = dvec(o.position);
                    key["focal_point"] = dvec(o.focal_point);
                    key["view_up"] = dvec(o.view_up);
                    key["parallel_scale"] = o.parallel_scale;
                    key["view_angle"] = o.view_angle;
                  })}};
  j["shading"] = {{"ramp", d.ramp}, {"base_color", vec(d.base_color)}};
  j["projector"] = {{"sigma", d.sigma}, {"radius", d.projector_radius}};
  Json layers = Json::array();
  for (const HighlightLayer& l : d.layers)
    layers.push_back(layer_json(l));
  j["layers"] = layers;
  return j.dump(2) + "\n";
}

namespace {

// JSON leaves duplicate keys to the reader; nlohmann keeps the last. A sidecar with two values
// for one key is ambiguous, so it is refused. Found by a second, SAX pass over the (valid) text:
// nlohmann's parse callback costs time quadratic in an array's length (each closed object scans
// its parent), which a million keys turn into minutes.
class DuplicateKeys {
 public:
  bool null() { return true; }
  bool boolean(bool) { return true; }
  bool number_integer(Json::number_integer_t) { return true; }
  bool number_unsigned(Json::number_unsigned_t) { return true; }
  bool number_float(Json::number_float_t, const Json::string_t&) { return true; }
  bool string(Json::string_t&) { return true; }
  bool binary(Json::binary_t&) { return true; }
  bool start_object(std::size_t) {
    objects_.emplace_back();
    return true;
  }
  bool key(Json::string_t& key) {
    if (!objects_.back().insert(key).second) {
      duplicate_ = key;
      return false;  // one is enough
    }
    return true;
  }
  bool end_object() {
    objects_.pop_back();
    return true;
  }
  bool start_array(std::size_t) { return true; }
  bool end_array() { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) {
    return false;
  }
  const std::optional<std::string>& duplicate() const { return duplicate_; }

 private:
  std::vector<std::set<std::string>> objects_;
  std::optional<std::string> duplicate_;
};

// "line L, column C" of a byte offset, as an editor counts.
std::string line_and_column(const std::string& text, std::size_t byte) {
  const std::size_t at = std::min(byte, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

Json parse_json(const std::string& text, const std::string& name) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    std::string why = e.what();
    const auto cut = why.find(": syntax error");
    why = cut == std::string::npos ? "" : why.substr(cut + 2);
    const auto last_read = why.find("; last read");
    if (last_read != std::string::npos) why.resize(last_read);
    // nlohmann's byte count is 1-based.
    throw InputError(name, line_and_column(text, e.byte == 0 ? 0 : e.byte - 1),
                     "not valid JSON" + (why.empty() ? "" : " (" + why + ")"));
  } catch (const Json::exception& e) {
    // out_of_range: a number beyond double (1e400) and the like.
    std::string why = e.what();
    const auto bracket = why.find("] ");
    if (bracket != std::string::npos) why = why.substr(bracket + 2);
    throw InputError(name, "", "not readable JSON: " + why);
  }
  DuplicateKeys duplicates;
  Json::sax_parse(text, &duplicates);
  if (duplicates.duplicate())
    throw InputError(name, "",
                     "the key \"" + *duplicates.duplicate()
                         + "\" appears twice in one object; which one is meant?");
  return j;
}

// A directional light's vector is stored unit; keeping a value that already is (to float
// rounding) makes save → load → save byte-identical.
Light directional_light(const glm::vec3& v) {
  const float length2 = v.x * v.x + v.y * v.y + v.z * v.z;
  if (std::abs(length2 - 1.f) <= 4 * std::numeric_limits<float>::epsilon())
    return {Light::Kind::Directional, v};
  return Light::directional(v);
}

HighlightDocument read_document(const Json& j, const std::string& name) {
  const Field root(j, "", name);
  if (!j.is_object()) root.fail("expected a JSON object");
  if (!root.has("format") || !root["format"].json().is_string()
      || root["format"].string() != kSidecarFormat)
    throw InputError(name, "/format",
                     std::string("not a Glint sidecar (expected \"") + kSidecarFormat + "\")");
  const double version = root["version"].number();
  if (version != std::floor(version) || version < 1)
    root["version"].fail("expected a whole number ≥ 1");
  if (version > kSidecarVersion)
    throw InputError(name, "/version",
                     "written by a newer Glint (version " + shortest(version)
                         + "); this one reads versions 1 to " + std::to_string(kSidecarVersion));
  HighlightDocument d;
  const int v = int(version);
  if (v >= 2) {
    const Field t = root["timeline"];
    d.timeline.first = t["first"].whole(kTimelineMinFrame, kTimelineMaxFrame);
    d.timeline.last = t["last"].whole(kTimelineMinFrame, kTimelineMaxFrame);
    if (d.timeline.last < d.timeline.first)
      t["last"].fail("the last frame (" + std::to_string(d.timeline.last)
                     + ") comes before the first (" + std::to_string(d.timeline.first) + ")");
    d.timeline.fps = t["fps"].number(kTimelineMinFps, kTimelineMaxFps);
    d.timeline.current = t["current"].whole(kTimelineMinFrame, kTimelineMaxFrame);
    if (d.timeline.current < d.timeline.first || d.timeline.current > d.timeline.last)
      t["current"].fail("frame " + std::to_string(d.timeline.current)
                        + " lies outside the frame range " + frame_range(d.timeline));
    if (t.has("clip")) d.timeline.clip = t["clip"].string();
  }
  KeyBudget budget;
  KeyContext keys{d.timeline, budget};
  d.model_file = root["model"]["file"].relative_path();
  d.model_sha256 = root["model"]["sha256"].string();
  if (!d.model_sha256.empty()
      && (d.model_sha256.size() != 64
          || d.model_sha256.find_first_not_of("0123456789abcdef") != std::string::npos))
    root["model"]["sha256"].fail("expected 64 lowercase hexadecimal digits (or \"\")");
  const std::string light = root["light"]["type"].choice({"directional", "point"});
  const glm::vec3 lv = root["light"]["vector"].vec3();
  if (light == "directional") {
    if (!(glm::length(glm::dvec3(lv)) > 1e-12))
      root["light"]["vector"].fail("direction must not be zero");
    d.light = directional_light(lv);
  } else {
    d.light = Light::point(lv);
  }
  if (v >= 2)
    d.light_keys = read_track<glm::dvec3>(root["light"]["keys"], keys, [&](const Field& key) {
      const glm::dvec3 value = key["value"].dvec3();
      if (light == "directional" && !(glm::length(value) > 1e-12))
        key["value"].fail("direction must not be zero");
      return value;
    });
  const Field camera = root["camera"];
  d.camera.perspective =
      camera["projection"].choice({"orthographic", "perspective"}) == "perspective";
  d.camera.position = camera["position"].vec3();
  d.camera.focal_point = camera["focal_point"].vec3();
  d.camera.view_up = camera["view_up"].vec3();
  check_view(camera, glm::dvec3(d.camera.position), glm::dvec3(d.camera.focal_point),
             glm::dvec3(d.camera.view_up));
  d.camera.parallel_scale = camera["parallel_scale"].number(1e-9, 1e9);
  d.camera.view_angle = camera["view_angle"].number(1, 170);
  if (v >= 2)
    d.camera_keys = read_track<Orbit>(camera["keys"], keys, [](const Field& key) {
      Orbit o;
      o.position = key["position"].dvec3();
      o.focal_point = key["focal_point"].dvec3();
      o.view_up = key["view_up"].dvec3();
      check_view(key, o.position, o.focal_point, o.view_up);
      o.parallel_scale = key["parallel_scale"].number(1e-9, 1e9);
      o.view_angle = key["view_angle"].number(1, 170);
      return o;
    });
  const Field ramp = root["shading"]["ramp"];
  d.ramp = ramp.string();
  const std::string ramp_name = builtin_name(d.ramp).value_or(d.ramp);
  const auto& ramps = builtin_ramp_names();
  if (std::find(ramps.begin(), ramps.end(), ramp_name) == ramps.end()) {
    std::string all;
    for (const std::string& r : ramps)
      all += (all.empty() ? "" : ", ") + builtin_id(r);
    ramp.fail("unknown ramp '" + d.ramp + "' (known: " + all + ")");
  }
  d.base_color = root["shading"]["base_color"].vec3(0, 1);
  d.sigma = root["projector"]["sigma"].number(1e-6, 1 - 1e-6);
  d.projector_radius = root["projector"]["radius"].number(0, 1e9);
  const Field layers = root["layers"];
  const std::size_t n = layers.size("layers");
  if (n > kSidecarMaxLayers)
    layers.fail(std::to_string(n) + " layers; a document holds at most "
                + std::to_string(kSidecarMaxLayers));
  std::vector<std::pair<std::uint32_t, std::size_t>> ids;  // id, layer
  for (std::size_t i = 0; i < n; ++i) {
    d.layers.push_back(read_layer(layers.at(i), v, keys));
    if (v < 2) continue;
    const std::uint32_t id = d.layers.back().id;
    for (const auto& [other, at] : ids)
      if (other == id)
        layers.at(i)["id"].fail("layer id " + std::to_string(id) + " is used twice (also /layers/"
                                + std::to_string(at) + "/id)");
    ids.emplace_back(id, i);
  }
  assign_layer_ids(d);  // version 1 files have none: 1, 2, … in document order
  return d;
}

}  // namespace

HighlightDocument sidecar_from_json(const std::string& text, const std::string& name) {
  if (text.size() > kSidecarMaxBytes)
    throw InputError(name, "",
                     "file is " + std::to_string(text.size()) + " bytes; the limit is "
                         + std::to_string(kSidecarMaxBytes));
  const Json j = parse_json(text, name);
  try {
    return read_document(j, name);
  } catch (const Json::exception& e) {
    // Every field is type-checked before it is read; this is a last guard, never a crash.
    throw InputError(name, "", std::string("unexpected JSON: ") + e.what());
  }
}

void save_sidecar(const HighlightDocument& document, const std::filesystem::path& file) {
  const std::string text = sidecar_to_json(document);
  write_file_atomically(file, [&](std::ostream& out) { out << text; });
}

HighlightDocument load_sidecar(const std::filesystem::path& file) {
  const std::string name = file.string();
  complete_interrupted_save(file);  // a save killed after its commit is finished first
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(name, "", "no such file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(name, "", "cannot read the file size: " + ec.message());
  if (size > kSidecarMaxBytes)
    throw InputError(name, "",
                     "file is " + std::to_string(size) + " bytes; the limit is "
                         + std::to_string(kSidecarMaxBytes));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, "", "cannot be opened");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), std::streamsize(size));
  if (text.empty()) throw InputError(name, "", "file is empty");
  return sidecar_from_json(text, name);
}

}  // namespace glint
