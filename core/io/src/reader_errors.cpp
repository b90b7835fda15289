#include "reader_errors.hpp"

#include <assimp/DefaultLogger.hpp>
#include <assimp/Logger.hpp>
#include <mutex>

namespace glint::detail {

namespace {

thread_local ReaderErrors* collecting = nullptr;

// assimp's logger for the process: errors go to this thread's collector, the rest nowhere.
class ErrorsToCollector : public Assimp::Logger {
 public:
  bool attachStream(Assimp::LogStream*, unsigned) override { return false; }
  bool detachStream(Assimp::LogStream*, unsigned) override { return false; }

 private:
  void OnDebug(const char*) override {}
  void OnVerboseDebug(const char*) override {}
  void OnInfo(const char*) override {}
  void OnWarn(const char*) override {}
  void OnError(const char* message) override {
    if (collecting) collecting->add(message);
  }
};

void install_logger_once() {
  static std::once_flag once;
  std::call_once(once, [] { Assimp::DefaultLogger::set(new ErrorsToCollector); });
}

// The FBX reader's trouble with a layer of vertex data that Glint never reads (the file's
// normals, colours, UVs, tangents: Glint makes its own normals) changes nothing Glint shows.
bool about_unread_vertex_data(const std::string& message) {
  if (message.find("vertex layer element") == std::string::npos) return false;
  for (const char* layer : {"LayerElementNormal", "LayerElementColor", "LayerElementUV",
                            "LayerElementTangent", "LayerElementBinormal"})
    if (message.find(layer) != std::string::npos) return true;
  return false;
}

std::string trimmed(std::string s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

}  // namespace

ReaderErrors::ReaderErrors() : outer_(collecting) {
  install_logger_once();
  collecting = this;
}

ReaderErrors::~ReaderErrors() {
  collecting = outer_;
}

void ReaderErrors::add(const char* message) {
  std::string text = message ? message : "";
  if (about_unread_vertex_data(text)) return;
  std::string place;
  // assimp's readers put the place in parentheses: "FBX-DOM (TOK_KEY, line 2178, col 16) the
  // keyframes are not in ascending order". The reason is what follows them.
  const auto line = text.find("line ");
  const auto open = text.rfind('(', line);
  const auto close = text.find(')', line);
  if (line != std::string::npos && open != std::string::npos && close != std::string::npos) {
    const std::string inside = text.substr(open + 1, close - open - 1);
    place = trimmed(inside.substr(inside.find("line ")));
    const std::string after = trimmed(text.substr(close + 1));
    text = after.empty() ? trimmed(text.substr(0, open)) : after;
  } else {
    text = trimmed(text);
  }
  for (Reason& r : reasons_)
    if (r.text == text) {
      ++r.count;
      return;
    }
  if (reasons_.size() == kMaxReasons) {
    ++others_;
    return;
  }
  reasons_.push_back({std::move(text), std::move(place), 1});
}

std::vector<std::string> ReaderErrors::warnings(const std::string& reader) const {
  std::vector<std::string> out;
  for (const Reason& r : reasons_) {
    std::string w = "the " + reader + " reader left out what it could not read: '" + r.text + "'";
    w += r.count == 1 ? std::string(" once") : " " + std::to_string(r.count) + " times";
    if (!r.first.empty()) w += ", the first at " + r.first;
    if (r.text.find("keyframe") != std::string::npos)
      w += "; the clip lacks those curves' keys, and what they key stays at rest";
    out.push_back(std::move(w));
  }
  if (others_ > 0)
    out.push_back("the " + reader + " reader reported " + std::to_string(others_)
                  + " more errors of other kinds");
  return out;
}

}  // namespace glint::detail
