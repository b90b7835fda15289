#pragma once
// What assimp's readers log as errors while they still return a scene. Each is a piece of the
// file they could not read and left out: an FBX animation curve whose key times do not increase,
// for one, which takes the keys of a joint out of its clip without failing the import. Glint
// reports them with the file's other findings instead of letting them pass in silence, all but
// those about vertex data Glint never reads (the file's normals, colours, UVs).
//
// assimp has one logger for the whole process. Glint installs its own, once, which passes each
// error to the collector of the thread it was logged on; imports on other threads, and errors
// logged while no import collects, are kept apart or dropped.

#include <cstddef>
#include <string>
#include <vector>

namespace glint::detail {

class ReaderErrors {
 public:
  // One reason the reader gave, how often, and where in the file it first did.
  struct Reason {
    std::string text;   // without the place: "the keyframes are not in ascending order"
    std::string first;  // "line 2178, col 16", or empty when the reader named no place
    std::size_t count = 0;
  };

  // Starts collecting the errors logged on this thread, until destroyed (collectors nest: the
  // inner one collects).
  ReaderErrors();
  ~ReaderErrors();
  ReaderErrors(const ReaderErrors&) = delete;
  ReaderErrors& operator=(const ReaderErrors&) = delete;

  // The distinct reasons in the order first logged; at most kMaxReasons, the rest counted in
  // `others`.
  const std::vector<Reason>& reasons() const { return reasons_; }
  std::size_t others() const { return others_; }
  static constexpr std::size_t kMaxReasons = 16;

  // The report's warnings for what was collected, naming the reader ("FBX"): one per reason.
  std::vector<std::string> warnings(const std::string& reader) const;

  void add(const char* message);  // what the logger calls; public for the tests

 private:
  std::vector<Reason> reasons_;
  std::size_t others_ = 0;
  ReaderErrors* outer_ = nullptr;
};

}  // namespace glint::detail
