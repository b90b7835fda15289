#pragma once
// Opens a character off the UI thread (glint::open_model on Qt's thread pool), with progress
// and Cancel. One load at a time; starting another or cancelling discards the running one.

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>

#include <QObject>
#include <QString>

#include "document/studio_document.hpp"

namespace glint::ui {

class MeshLoader : public QObject {
  Q_OBJECT

 public:
  explicit MeshLoader(QObject* parent = nullptr);
  ~MeshLoader() override;

  // `file` is a model (OBJ, OFF, PLY, STL) or a sidecar (*.glint.json) naming one; `sidecar`
  // overrides where the highlight document is read from and saved to.
  void start(const std::filesystem::path& file,
             const std::optional<std::filesystem::path>& sidecar = {});
  void cancel();
  bool busy() const { return busy_; }
  // Blocks until the running load has delivered its result (tests, command-line screenshots).
  bool wait(int timeout_ms);

 Q_SIGNALS:
  void progress(const QString& stage, double fraction);
  void loaded(std::shared_ptr<glint::LoadedModel> model);
  void failed(const QString& file, const QString& reason);
  void cancelled();

 private:
  std::uint64_t generation_ = 0;
  std::shared_ptr<std::atomic<bool>> cancel_;
  bool busy_ = false;
};

}  // namespace glint::ui
