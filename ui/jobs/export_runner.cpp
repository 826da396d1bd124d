#include "ui/jobs/export_runner.h"

#include "ui/jobs/background.h"

#include <chrono>
#include <filesystem>

#ifdef MW_UI_WITH_EXPORT
#include "core/export/export_job.h"
#endif

namespace mw::ui {

#ifdef MW_UI_WITH_EXPORT

namespace {

using Clock = std::chrono::steady_clock;

PreviewBody toPreview(const std::string& name, const std::string& file, const TriangleMesh& m) {
  PreviewBody b;
  b.name = name;
  b.file = file;
  b.vertices.reserve(m.vertices.size());
  for (const auto& v : m.vertices) b.vertices.emplace_back(float(v.x()), float(v.y()), float(v.z()));
  b.triangles = m.triangles;
  b.volume = m.volume();
  b.pieces = m.connectedPieces();
  return b;
}

} // namespace

struct ExportRunner::Impl {
  std::unique_ptr<ExportJob> job;
  BackgroundTask<ExportOutcome> readBack; // after the job: the written STL files read back
  ExportOutcome partial;                  // what the job said, before the read-back
  std::string directory;
  Clock::time_point t0;
  bool ready = false;
  ExportOutcome outcome;
};

ExportRunner::ExportRunner() : impl_(std::make_unique<Impl>()) {}
ExportRunner::~ExportRunner() = default; // Impl's members cancel and join

bool ExportRunner::available() { return true; }

Status ExportRunner::start(const Device& device, const Design& design, const std::string& directory,
                           bool requireValid) {
  if (active()) return Status::badInput("An export is already running");
  if (directory.empty()) return Status::badInput("Type a folder for the STL files");
  Impl& m = *impl_;
  ExportOptions opt;
  opt.requireValidDesign = requireValid;
  m.directory = directory;
  m.ready = false;
  m.outcome = ExportOutcome{};
  m.partial = ExportOutcome{};
  m.t0 = Clock::now();
  m.job = std::make_unique<ExportJob>(device, design, directory, opt);
  m.job->start();
  return Status::ok();
}

void ExportRunner::cancel() {
  if (impl_->job) impl_->job->cancel();
  impl_->readBack.cancel();
}

bool ExportRunner::active() const {
  return impl_->job != nullptr || impl_->readBack.active() || impl_->ready;
}

double ExportRunner::progress() const {
  if (impl_->readBack.active() || impl_->ready) return 1.0;
  return impl_->job ? 0.95 * impl_->job->progress() : 0.0; // the read-back is the last 5%
}

std::string ExportRunner::stage() const {
  if (impl_->readBack.active()) return "reading the STL files back";
  if (impl_->job) return impl_->job->stage();
  return "";
}

double ExportRunner::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - impl_->t0).count();
}

bool ExportRunner::poll() {
  Impl& m = *impl_;
  if (m.job && m.job->finished()) {
    const Result<ExportResult>& r = m.job->result();
    ExportOutcome o;
    o.directory = m.directory;
    if (!r) {
      o.ok = false;
      o.message = r.status().kind() == ErrorKind::Cancelled ? std::string("Export cancelled") : r.message();
      m.job.reset();
      m.outcome = std::move(o);
      m.ready = true;
    } else {
      o.ok = true;
      o.files = r->files;
      o.warnings = r->warnings;
      o.seconds = r->seconds;
      std::vector<std::pair<std::string, std::string>> stl;
      std::vector<BodyPrintability> print;
      for (const auto& b : r->bodies) {
        stl.emplace_back(b.name, (std::filesystem::path(m.directory) / (b.name + ".stl")).string());
        print.push_back(b.print);
      }
      m.job.reset();
      m.readBack.start([o = std::move(o), stl = std::move(stl),
                        print = std::move(print)](const CancelToken& token) mutable {
        for (size_t i = 0; i < stl.size(); ++i) {
          const auto& [name, path] = stl[i];
          if (token.cancelled()) {
            o.ok = false;
            o.message = "Export cancelled";
            return o;
          }
          auto body = readPreviewBody(name, path);
          if (!body) {
            o.ok = false;
            o.message = "the export wrote " + path + " but it does not read back: " + body.message();
            return o;
          }
          o.bodies.push_back(std::move(body).value());
          o.bodies.back().printOrientation = print[i].chosen.label;
          o.bodies.back().supportArea = print[i].chosen.area.support;
          o.bodies.back().supportBefore = print[i].supportBefore;
          o.bodies.back().gussets = print[i].gussets;
        }
        return o;
      });
    }
  }
  if (m.readBack.finished()) {
    m.outcome = m.readBack.take();
    m.ready = true;
  }
  return m.ready;
}

ExportOutcome ExportRunner::take() {
  impl_->ready = false;
  return std::move(impl_->outcome);
}

Result<PreviewBody> readPreviewBody(const std::string& name, const std::string& path) {
  auto mesh = readBinaryStl(path);
  if (!mesh) return mesh.status();
  return toPreview(name, path, mesh.value());
}

#else // no CGAL: the same interface, unavailable

struct ExportRunner::Impl {};
ExportRunner::ExportRunner() : impl_(std::make_unique<Impl>()) {}
ExportRunner::~ExportRunner() = default;
bool ExportRunner::available() { return false; }
Status ExportRunner::start(const Device&, const Design&, const std::string&, bool) {
  return Status::badInput(
      "STL export needs CGAL: this build has no mw_export (install libcgal-dev and rebuild)");
}
void ExportRunner::cancel() {}
bool ExportRunner::active() const { return false; }
double ExportRunner::progress() const { return 0.0; }
std::string ExportRunner::stage() const { return ""; }
double ExportRunner::elapsed() const { return 0.0; }
bool ExportRunner::poll() { return false; }
ExportOutcome ExportRunner::take() { return {}; }
Result<PreviewBody> readPreviewBody(const std::string&, const std::string&) {
  return Status::badInput("reading STL files needs mw_export (CGAL) in this build");
}

#endif

} // namespace mw::ui
