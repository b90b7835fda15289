#pragma once
// Autosave and crash recovery. While the open document has unsaved changes it is written, with
// the textures painted or imported since the last save, to a recovery folder of its own: after
// an edit (at most every 30 s) and on a 30 s timer. Saving, opening another document or a clean
// exit removes the folder. A folder left by a process that no longer runs (Studio was killed or
// crashed) is offered for restoring at the next start.
//
// The recovery folder lies in Studio's data folder (`recovery/`; GLINT_RECOVERY_DIR replaces it):
// one folder per running Studio, named by its process id and a random token, holding `record.json`
// (the model, where the document saves, when it was written, which textures), `document.glint.json`
// and the textures as PNG files. Every file is written atomically; a folder without a readable
// record is never offered.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <QDateTime>
#include <QObject>
#include <QTimer>

#include "glint/highlights/highlight_document.hpp"

namespace glint::ui {

class StudioDocument;

struct RecoveryRecord {
  std::filesystem::path folder;   // the record's own folder
  std::filesystem::path model;    // absolute
  std::filesystem::path sidecar;  // where the document saves, absolute
  HighlightDocument document;     // as autosaved
  struct Texture {
    std::string id;              // the layer's texture id
    std::filesystem::path file;  // its pixels, in the folder
  };
  std::vector<Texture> textures;
  qint64 pid = 0;
  QDateTime saved;
};

std::filesystem::path recovery_root();
// Records of Studios that no longer run, newest first; unreadable folders and `own` (this
// Studio's folder) are skipped.
std::vector<RecoveryRecord> orphaned_recoveries(const std::filesystem::path& own = {});
// Reads one record folder; throws InputError naming the file and the reason.
RecoveryRecord read_recovery(const std::filesystem::path& folder);
void remove_recovery(const std::filesystem::path& folder);

class Autosave : public QObject {
  Q_OBJECT

 public:
  Autosave(StudioDocument& document, std::function<CameraState()> camera,
           QObject* parent = nullptr);
  ~Autosave() override;

  static constexpr int kIntervalMs = 30000;
  void set_interval(int milliseconds);
  // Writes the record now (when there are unsaved changes); false when writing failed.
  bool save_now();
  // Removes this Studio's record (a save, another document, a clean exit).
  void discard();
  std::filesystem::path folder() const;
  std::optional<QDateTime> last_saved() const { return last_; }

 Q_SIGNALS:
  void failed(const QString& message);

 private:
  void document_edited();

  StudioDocument& document_;
  std::function<CameraState()> camera_;
  std::string token_;  // the folder's name
  QTimer timer_;       // the periodic save
  QTimer soon_;        // the save after an edit, no earlier than the interval allows
  int interval_ = kIntervalMs;
  std::optional<QDateTime> last_;
  bool dirty_ = false;
};

}  // namespace glint::ui
