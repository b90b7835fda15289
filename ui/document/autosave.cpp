#include "document/autosave.hpp"

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <signal.h>
#include <sstream>
#include <unistd.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QStandardPaths>

#include "glint/io/atomic_file.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/mesh/error.hpp"
#include "glint/render/image.hpp"

#include "document/studio_document.hpp"
#include "document/texture_store.hpp"

namespace glint::ui {

namespace {

constexpr const char* kRecord = "record.json";
constexpr const char* kDocument = "document.glint.json";

bool process_runs(qint64 pid) {
  if (pid <= 0) return false;
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

QString q(const std::filesystem::path& p) {
  return QString::fromStdString(p.string());
}

}  // namespace

std::filesystem::path recovery_root() {
  const QByteArray given = qgetenv("GLINT_RECOVERY_DIR");
  if (!given.isEmpty()) return std::filesystem::path(given.toStdString());
  return std::filesystem::path(
             QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation).toStdString())
         / "recovery";
}

RecoveryRecord read_recovery(const std::filesystem::path& folder) {
  const std::filesystem::path record_file = folder / kRecord;
  QJsonParseError error{};
  const QJsonDocument json =
      QJsonDocument::fromJson(QByteArray::fromStdString(read_text(record_file)), &error);
  if (error.error != QJsonParseError::NoError || !json.isObject())
    throw InputError(record_file.string(), "",
                     "not a recovery record: " + error.errorString().toStdString());
  const QJsonObject o = json.object();
  RecoveryRecord r;
  r.folder = folder;
  r.model = o["model"].toString().toStdString();
  r.sidecar = o["sidecar"].toString().toStdString();
  r.pid = qint64(o["pid"].toDouble());
  r.saved = QDateTime::fromString(o["saved"].toString(), Qt::ISODate);
  if (r.model.empty() || !r.model.is_absolute() || r.sidecar.empty() || !r.sidecar.is_absolute())
    throw InputError(record_file.string(), "", "names no absolute model and document path");
  r.document = sidecar_from_json(read_text(folder / kDocument), (folder / kDocument).string());
  for (const QJsonValue& t : o["textures"].toArray()) {
    const QJsonObject entry = t.toObject();
    const std::string id = entry["id"].toString().toStdString();
    const std::filesystem::path file = entry["file"].toString().toStdString();
    const std::string named = entry["named"].toString().toStdString();
    // Only files of the record's own folder.
    if (file.has_parent_path() || file.is_absolute())
      throw InputError(record_file.string(), "", "a texture lies outside the record's folder");
    // A texture outside the document's folder is named by its copy here: its id again.
    for (HighlightLayer& l : r.document.layers)
      if (!named.empty() && l.texture == named) l.texture = id;
    if (!file.empty()) r.textures.push_back({id, folder / file});
  }
  return r;
}

std::vector<RecoveryRecord> orphaned_recoveries(const std::filesystem::path& own) {
  std::vector<RecoveryRecord> out;
  std::error_code ec;
  const std::filesystem::path root = recovery_root();
  for (const auto& entry : std::filesystem::directory_iterator(root, ec)) {
    if (!entry.is_directory(ec)) continue;
    try {
      if (!own.empty() && entry.path() == own) continue;
      RecoveryRecord r = read_recovery(entry.path());
      // A record of this process's id that is not its own folder was left by an earlier process
      // that had the same id.
      if (!process_runs(r.pid) || r.pid == qint64(::getpid())) out.push_back(std::move(r));
    } catch (const std::exception&) {
      // Half written or foreign: never offered.
    }
  }
  std::sort(out.begin(), out.end(),
            [](const RecoveryRecord& a, const RecoveryRecord& b) { return a.saved > b.saved; });
  return out;
}

void remove_recovery(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::remove_all(folder, ec);
}

Autosave::Autosave(StudioDocument& document, std::function<CameraState()> camera, QObject* parent)
    : QObject(parent),
      document_(document),
      camera_(std::move(camera)),
      // The process id and a random part: a later Studio given the same id (containers reuse
      // them) never takes the folder for its own.
      token_(std::to_string(::getpid()) + "-"
             + std::to_string(QRandomGenerator::system()->generate64())) {
  timer_.setInterval(interval_);
  soon_.setSingleShot(true);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (dirty_) save_now();
  });
  connect(&soon_, &QTimer::timeout, this, [this] { save_now(); });
  connect(&document_, &StudioDocument::changed, this, &Autosave::document_edited);
  connect(&document_, &StudioDocument::texture_changed, this, &Autosave::document_edited);
  connect(&document_, &StudioDocument::modified_changed, this, [this](bool modified) {
    if (!modified) discard();  // saved, or undone back to what is on disk
  });
  connect(&document_, &StudioDocument::model_replaced, this, &Autosave::discard);
  timer_.start();
}

Autosave::~Autosave() = default;

void Autosave::set_interval(int milliseconds) {
  interval_ = std::max(1, milliseconds);
  timer_.setInterval(interval_);
}

std::filesystem::path Autosave::folder() const {
  return recovery_root() / token_;
}

void Autosave::document_edited() {
  if (!document_.has_model() || !document_.modified()) return;
  dirty_ = true;
  if (soon_.isActive()) return;
  const qint64 since = last_ ? last_->msecsTo(QDateTime::currentDateTimeUtc()) : interval_;
  soon_.start(int(std::clamp<qint64>(interval_ - since, 0, interval_)));
}

bool Autosave::save_now() {
  if (!document_.has_model() || !document_.modified()) return true;
  const std::filesystem::path dir = folder();
  try {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
      throw InputError(dir.string(), "", "cannot create the recovery folder: " + ec.message());
    HighlightDocument d = document_.highlights();
    if (camera_) d.camera = camera_();
    // What the model is called (a new document has no name for it yet); the record holds its path.
    d.model_file = document_.model().path.filename().string();
    // Textures painted or imported since the last save are copied into the folder; so is any
    // texture outside the document's folder (an imported file), whose id the document names by
    // its copy here and the record maps back.
    QJsonArray textures;
    std::vector<std::string> written;
    for (HighlightLayer& l : d.layers) {
      const std::string id = l.texture;
      if (TextureStore::is_builtin(id)) continue;
      const bool outside = TextureStore::outside_folder(id);
      if (!document_.textures().unsaved(id) && !outside) continue;
      const auto at = std::find(written.begin(), written.end(), id);
      const std::string name =
          "texture-" + std::to_string(std::size_t(at - written.begin())) + ".png";
      if (at == written.end()) {
        const Image* image = document_.textures().find(id);
        if (image) {
          const std::string bytes = encode_png(*image, id);
          write_file_atomically(dir / name, [&](std::ostream& out) { out << bytes; });
        }
        written.push_back(id);
        textures.append(QJsonObject{{"id", QString::fromStdString(id)},
                                    {"file", image ? QString::fromStdString(name) : QString()},
                                    {"named", outside ? QString::fromStdString(name) : QString()}});
      }
      if (outside) l.texture = name;
    }
    const std::string text = sidecar_to_json(d);
    write_file_atomically(dir / kDocument, [&](std::ostream& out) { out << text; });
    std::error_code abs_ec;
    const QJsonObject record{
        {"format", "glint-recovery"},
        {"version", 1},
        {"pid", double(::getpid())},
        {"saved", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
        {"model", q(std::filesystem::absolute(document_.model().path, abs_ec))},
        {"sidecar", q(std::filesystem::absolute(document_.sidecar_path(), abs_ec))},
        {"textures", textures}};
    const QByteArray json = QJsonDocument(record).toJson();
    // The record goes last: a folder is offered only once everything it names is there.
    write_file_atomically(dir / kRecord,
                          [&](std::ostream& out) { out.write(json.data(), json.size()); });
    last_ = QDateTime::currentDateTimeUtc();
    dirty_ = false;
    return true;
  } catch (const std::exception& e) {
    Q_EMIT failed(QString::fromUtf8(e.what()));
    return false;
  }
}

void Autosave::discard() {
  soon_.stop();
  dirty_ = false;
  last_.reset();
  remove_recovery(folder());
}

}  // namespace glint::ui
