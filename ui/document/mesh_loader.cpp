#include "document/mesh_loader.hpp"

#include <chrono>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThreadPool>

#include "glint/geometry/document_check.hpp"
#include "glint/geometry/error.hpp"
#include "glint/geometry/sha256.hpp"
#include "glint/geometry/sidecar.hpp"

namespace glint::ui {

namespace {

bool is_sidecar(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  const std::string suffix = ".glint.json";
  return name.size() > suffix.size()
         && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

MeshLoader::MeshLoader(QObject* parent) : QObject(parent) {}

MeshLoader::~MeshLoader() {
  cancel();
  QThreadPool::globalInstance()->waitForDone();
}

std::unique_ptr<LoadedModel> MeshLoader::load(
    const std::filesystem::path& file, const std::optional<std::filesystem::path>& sidecar_override,
    const std::function<bool(const char*, double)>& progress) {
  auto report = [&](const char* stage, double fraction) {
    if (progress && !progress(stage, fraction)) throw Cancelled();
  };
  auto model = std::make_unique<LoadedModel>();
  std::optional<HighlightDocument> highlights;
  // Absolute from here on: a document opened by a relative path (Studio started in the model's
  // folder) is saved and names its files exactly as one opened by an absolute path.
  auto absolute = [](const std::filesystem::path& p) {
    std::error_code error;
    return p.empty() ? p : std::filesystem::absolute(p, error).lexically_normal();
  };
  std::filesystem::path model_file = absolute(file);
  std::filesystem::path sidecar = absolute(sidecar_override.value_or(std::filesystem::path()));
  if (is_sidecar(file) && !sidecar_override) {
    // A sidecar opens its model.
    report("Reading the highlight document", 0.0);
    highlights = load_sidecar(file);
    sidecar = model_file;
    if (highlights->model_file.empty())
      throw InputError(file.string(), "/model/file", "the document names no model");
    model_file =
        (sidecar.parent_path() / std::filesystem::path(highlights->model_file)).lexically_normal();
  }
  if (sidecar.empty()) sidecar = sidecar_path_for(model_file);

  report("Reading the mesh", 0.02);
  const auto start = std::chrono::steady_clock::now();
  LoadedMesh mesh = load_mesh(model_file);
  model->path = model_file;
  model->report = std::move(mesh.report);
  model->bounds = bounding_box(mesh.mesh);
  model->sha256 = sha256_of_file(model_file);
  report("Building the topology", 0.3);
  model->surface = std::make_unique<Surface>(std::move(mesh.mesh));  // topology and orientation
  for (std::string& line : describe(model->surface->orientation()))
    model->report.warnings.push_back(std::move(line));
  model->surface->vertex_normals();
  model->load_ms = ms_since(start);

  const auto curvature_start = std::chrono::steady_clock::now();
  report("Estimating the curvature", 0.4);
  model->curvature = &model->surface->curvature(CurvatureOptions{}, [&](double f) {
    return !progress || progress("Estimating the curvature", 0.4 + 0.5 * f);
  });
  model->curvature_ms = ms_since(curvature_start);
  report("Grouping the faces", 0.92);
  model->surface->clusters();
  model->surface->vertex_order();

  report("Reading the highlight document", 0.97);
  model->sidecar = sidecar;
  if (!highlights) {
    std::error_code ec;
    if (std::filesystem::exists(sidecar, ec)) {
      try {
        highlights = load_sidecar(sidecar);
      } catch (const InputError& e) {
        model->sidecar_problem = e.file() + ": " + e.detail();
      }
    } else if (sidecar_override) {
      model->sidecar_problem.clear();  // a new document will be saved there
    }
  }
  if (highlights && !highlights->model_sha256.empty() && highlights->model_sha256 != model->sha256)
    model->report.warnings.push_back(
        sidecar.filename().string()
        + ": saved for a different version of this model; regions may not match");
  if (highlights)
    for (const DocumentWarning& w :
         check_document_fits_model(*highlights, model->surface->mesh().face_count(),
                                   model->surface->topology().component_count))
      model->report.warnings.push_back(sidecar.filename().string() + ": " + w.pointer + ": "
                                       + w.reason);
  model->highlights = std::move(highlights);
  report("Ready", 1.0);
  return model;
}

void MeshLoader::start(const std::filesystem::path& file,
                       const std::optional<std::filesystem::path>& sidecar) {
  cancel();
  const std::uint64_t generation = ++generation_;
  auto cancel_flag = std::make_shared<std::atomic<bool>>(false);
  cancel_ = cancel_flag;
  busy_ = true;
  QThreadPool::globalInstance()->start([this, file, sidecar, generation, cancel_flag] {
    auto deliver = [this, generation](auto function) {
      QMetaObject::invokeMethod(
          this,
          [this, generation, function] {
            if (generation != generation_) return;  // a newer load or a cancel superseded it
            busy_ = false;
            function();
          },
          Qt::QueuedConnection);
    };
    try {
      QElapsedTimer since_report;
      since_report.start();
      std::shared_ptr<LoadedModel> model =
          load(file, sidecar, [&](const char* stage, double fraction) {
            if (cancel_flag->load()) return false;
            if (since_report.elapsed() > 50 || fraction == 1.0) {
              since_report.restart();
              const QString text = QCoreApplication::translate("MeshLoader", stage);
              QMetaObject::invokeMethod(
                  this,
                  [this, generation, text, fraction] {
                    if (generation == generation_) Q_EMIT progress(text, fraction);
                  },
                  Qt::QueuedConnection);
            }
            return true;
          });
      deliver([this, model] { Q_EMIT loaded(model); });
    } catch (const Cancelled&) {
      // cancel() already told the UI.
    } catch (const InputError& e) {
      const QString name = QString::fromStdString(e.file()),
                    reason = QString::fromStdString(e.detail());
      deliver([this, name, reason] { Q_EMIT failed(name, reason); });
    } catch (const std::exception& e) {
      const QString name = QString::fromStdString(file.string()),
                    reason = QString::fromUtf8(e.what());
      deliver([this, name, reason] { Q_EMIT failed(name, reason); });
    }
  });
}

void MeshLoader::cancel() {
  if (!busy_) return;
  if (cancel_) cancel_->store(true);
  ++generation_;
  busy_ = false;
  Q_EMIT cancelled();
}

bool MeshLoader::wait(int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  while (busy_ && timer.elapsed() < timeout_ms) {
    QThreadPool::globalInstance()->waitForDone(20);
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  QCoreApplication::processEvents();
  return !busy_;
}

}  // namespace glint::ui
