#include "document/mesh_loader.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThreadPool>

#include "glint/mesh/error.hpp"

namespace glint::ui {

MeshLoader::MeshLoader(QObject* parent) : QObject(parent) {}

MeshLoader::~MeshLoader() {
  cancel();
  QThreadPool::globalInstance()->waitForDone();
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
      std::shared_ptr<LoadedModel> model = open_model(
          file, sidecar,
          [&](const char* stage, double fraction) {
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
          },
          CurvatureAtOpen::OnDemand);  // the first frame reads a few hundred vertices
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
