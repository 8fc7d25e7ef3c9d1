#include "capture_wizard.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "background_job.hpp"
#include "project_document.hpp"
#include "sartor/core/derivation.hpp"
#include "sartor/core/edits.hpp"
#include "sartor/core/project_operations.hpp"
#include "sartor/scan/openni_runtime.hpp"

namespace sartor::gui {
namespace {

// A page whose Next waits for what `complete` says (a capture taken, a body made).
class StepPage : public QWizardPage {
 public:
  explicit StepPage(std::function<bool()> complete = {}) : complete_(std::move(complete)) {}
  [[nodiscard]] bool isComplete() const override { return complete_ ? complete_() : QWizardPage::isComplete(); }
  void changed() { emit completeChanged(); }

 private:
  std::function<bool()> complete_;
};

QString text(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

QImage depthImage(const scan::DepthFrame& frame) {
  const scan::DepthImage& d = frame.depth;
  QImage image(d.width, d.height, QImage::Format_RGB32);
  std::uint16_t lo = 0xFFFF, hi = 0;
  for (const std::uint16_t v : d.data) {
    if (v) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  // The 1.2 m nearest the camera in colour (the customer), what lies beyond (the room) at the far end.
  const double span = std::clamp(static_cast<double>(hi) - lo, 1.0, 1200.0);
  for (int y = 0; y < d.height; ++y) {
    for (int x = 0; x < d.width; ++x) {
      const std::uint16_t v = d.at(x, y);
      if (!v) {
        image.setPixel(x, y, qRgb(0, 0, 0));
        continue;
      }
      const double t = std::min(1.0, (v - lo) / span);  // 0 near, 1 far
      image.setPixel(x, y, qRgb(static_cast<int>(255 * (1.0 - t)), static_cast<int>(80 + 100 * (1.0 - std::abs(2 * t - 1))), static_cast<int>(255 * t)));
    }
  }
  return image;
}

CaptureWizard::CaptureWizard(ProjectDocument& document, QWidget* parent) : QWizard(parent), document_(document) {
  setWindowTitle(tr("Capture a Customer"));
  setPage(kCustomer, customerPage());
  setPage(kDevice, devicePage());
  setPage(kPreview, previewPage());
  setPage(kCapture, capturePage());
  setPage(kReconstruct, reconstructPage());
  setPage(kReview, reviewPage());
  setOption(QWizard::NoBackButtonOnLastPage);
  previewTimer_ = new QTimer(this);
  previewTimer_->setInterval(100);  // about 10 frames a second
  connect(previewTimer_, &QTimer::timeout, this, &CaptureWizard::pollPreview);
  resize(760, 600);
}

QWizardPage* CaptureWizard::customerPage() {
  auto* page = new StepPage;
  page->setTitle(tr("Customer"));
  page->setSubTitle(tr("Who is captured, and their consent to the capture and to keeping their body data."));
  customers_ = new QComboBox(page);
  for (const core::ProjectObject* c : document_.project().ofKind(core::ObjectKind::Customer)) customers_->addItem(text(c->name), text(c->id));
  customers_->addItem(tr("New customer…"), QString());
  customers_->setCurrentIndex(customers_->count() - 1);
  newCustomer_ = new QLineEdit(page);
  newCustomer_->setPlaceholderText(tr("The new customer's name"));
  consent_ = new QCheckBox(tr("The customer consents, today, to:"), page);
  scope_ = new QLineEdit(tr("capture and keep body measurements"), page);
  auto* form = new QFormLayout(page);
  form->addRow(tr("Customer:"), customers_);
  form->addRow(tr("Name:"), newCustomer_);
  form->addRow(consent_, scope_);
  connect(customers_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { newCustomer_->setEnabled(customers_->currentData().toString().isEmpty()); });
  return page;
}

QWizardPage* CaptureWizard::devicePage() {
  auto* page = new StepPage;
  page->setTitle(tr("Device and calibration"));
  page->setSubTitle(tr("The depth camera and the turntable the customer stands on."));
  device_ = new QComboBox(page);
  device_->addItem(tr("Synthetic turntable (the standard mannequin, exact poses)"), QString::fromLatin1(core::kSyntheticTurntable));
  try {
    const scan::OpenNIRuntime runtime;
    for (const scan::DeviceInfo& d : runtime.enumerateDevices(false)) device_->addItem(text(d.name + " (" + d.uri + ")"), text(d.uri));
  } catch (const std::exception& e) {
    device_->setToolTip(tr("No depth camera: %1").arg(text(e.what())));
  }
  steps_ = new QSpinBox(page);
  steps_->setRange(1, 72);
  steps_->setValue(24);
  sensors_ = new QSpinBox(page);
  sensors_->setRange(1, 4);
  sensors_->setValue(2);
  calibration_ = new QLineEdit(page);
  calibration_->setPlaceholderText(tr("turntable.yml (sartor-cli calibrate turntable)"));
  auto* browse = new QPushButton(tr("Choose…"), page);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Turntable Calibration"), QString(), tr("Calibrations (*.yml *.yaml *.json)"));
    if (!f.isEmpty()) calibration_->setText(f);
  });
  calibrationNote_ = new QLabel(page);
  calibrationNote_->setWordWrap(true);
  auto* row = new QHBoxLayout;
  row->addWidget(calibration_);
  row->addWidget(browse);
  auto* form = new QFormLayout(page);
  form->addRow(tr("Device:"), device_);
  form->addRow(tr("Turntable views:"), steps_);
  form->addRow(tr("Sensors in the column:"), sensors_);
  form->addRow(tr("Turntable calibration:"), row);
  form->addRow(calibrationNote_);
  const auto update = [this] {
    const bool synthetic = device_->currentData().toString() == QLatin1String(core::kSyntheticTurntable);
    sensors_->setEnabled(synthetic);
    calibration_->setEnabled(!synthetic);
    calibrationNote_->setText(synthetic ? tr("The synthetic turntable's poses are exact: it needs no calibration.")
                                        : tr("Without the turntable's calibration the views cannot be put together: calibrate it first "
                                             "(sartor-cli calibrate turntable) or choose its file."));
  };
  connect(device_, qOverload<int>(&QComboBox::currentIndexChanged), this, update);
  update();
  return page;
}

QWizardPage* CaptureWizard::previewPage() {
  auto* page = new StepPage;
  page->setTitle(tr("Live depth"));
  page->setSubTitle(tr("What the camera sees now: the customer stands in the middle, arms slightly apart (near is warm, far is cool)."));
  preview_ = new QLabel(page);
  preview_->setMinimumSize(320, 240);
  preview_->setAlignment(Qt::AlignCenter);
  auto* refresh = new QPushButton(tr("Refresh"), page);
  connect(refresh, &QPushButton::clicked, this, &CaptureWizard::refreshPreview);
  auto* layout = new QVBoxLayout(page);
  layout->addWidget(preview_, 1);
  layout->addWidget(refresh, 0, Qt::AlignRight);
  return page;
}

QWizardPage* CaptureWizard::capturePage() {
  auto* page = new StepPage([this] { return !capture_.isEmpty() && !busy_; });
  page->setTitle(tr("Capture"));
  page->setSubTitle(tr("The turntable turns the customer view by view; every frame is kept as it arrives."));
  captureStatus_ = new QLabel(tr("Press Capture when the customer is ready."), page);
  captureStatus_->setWordWrap(true);
  captureButton_ = new QPushButton(tr("Capture"), page);
  connect(captureButton_, &QPushButton::clicked, this, &CaptureWizard::startCapture);
  auto* layout = new QVBoxLayout(page);
  layout->addWidget(captureStatus_);
  layout->addWidget(captureButton_, 0, Qt::AlignLeft);
  layout->addStretch();
  return page;
}

QWizardPage* CaptureWizard::reconstructPage() {
  auto* page = new StepPage([this] { return !body_.isEmpty() && !busy_; });
  page->setTitle(tr("Reconstruction"));
  page->setSubTitle(tr("The views registered and fused into one watertight body, its landmarks found and its measurements taken."));
  reconstructStatus_ = new QLabel(page);
  reconstructStatus_->setWordWrap(true);
  auto* again = new QPushButton(tr("Reconstruct Again"), page);
  connect(again, &QPushButton::clicked, this, &CaptureWizard::startReconstruction);
  auto* layout = new QVBoxLayout(page);
  layout->addWidget(reconstructStatus_);
  layout->addWidget(again, 0, Qt::AlignLeft);
  layout->addStretch();
  return page;
}

QWizardPage* CaptureWizard::reviewPage() {
  auto* page = new StepPage;
  page->setTitle(tr("Landmarks and measurements"));
  page->setSubTitle(tr("Check the landmarks on the body in the main window (drag one to correct it) and the measurements; Finish keeps them in the project."));
  review_ = new QLabel(page);
  review_->setWordWrap(true);
  table_ = new QTableWidget(0, 3, page);
  table_->setHorizontalHeaderLabels({tr("Measurement"), tr("Value (cm)"), tr("Method")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto* layout = new QVBoxLayout(page);
  layout->addWidget(review_);
  layout->addWidget(table_, 1);
  return page;
}

void CaptureWizard::setCustomer(const QString& name, const QString& consentScope) {
  const int existing = customers_->findText(name);
  customers_->setCurrentIndex(existing >= 0 ? existing : customers_->count() - 1);
  if (existing < 0) newCustomer_->setText(name);
  consent_->setChecked(!consentScope.isEmpty());
  scope_->setText(consentScope);
}

void CaptureWizard::setSyntheticTurntable(int steps, int sensors) {
  device_->setCurrentIndex(0);
  steps_->setValue(steps);
  sensors_->setValue(sensors);
}

core::CaptureOptions CaptureWizard::options() const {
  core::CaptureOptions o;
  o.device = device_->currentData().toString().toStdString();
  o.turntableSteps = steps_->value();
  o.sensors = sensors_->value();
  if (!calibration_->text().isEmpty()) o.turntableCalibration = calibration_->text().toStdString();
  return o;
}

bool CaptureWizard::validateCurrentPage() {
  if (currentId() != kCustomer) return QWizard::validateCurrentPage();
  const QString existing = customers_->currentData().toString();
  const QString name = existing.isEmpty() ? newCustomer_->text().trimmed() : customers_->currentText();
  if (name.isEmpty()) {
    QMessageBox::warning(this, tr("Customer"), tr("Give the new customer's name."));
    return false;
  }
  if (!consent_->isChecked() || scope_->text().trimmed().isEmpty()) {
    QMessageBox::warning(this, tr("Consent"), tr("No capture without the customer's consent: record it, with what it covers."));
    return false;
  }
  try {
    customer_ = existing;
    if (customer_.isEmpty()) {
      document_.push(core::addCustomer(document_.project(), name.toStdString()));
      customer_ = text(document_.project().objects().back().id);
    }
    const core::Consent consent{core::nowIso8601().substr(0, 10), scope_->text().trimmed().toStdString()};
    if (document_.project().at(customer_.toStdString()).as<core::Customer>()->consent != consent) {
      document_.push(core::setConsent(document_.project(), customer_.toStdString(), consent));
    }
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Customer"), text(e.what()));
    return false;
  }
  return true;
}

void CaptureWizard::initializePage(int id) {
  QWizard::initializePage(id);
  if (id == kPreview) refreshPreview();
  else if (previewTimer_->isActive()) previewTimer_->stop(), stream_.reset();  // the camera free for the capture
  if (id == kReconstruct && body_.isEmpty() && !busy_) startReconstruction();
  if (id == kReview) showReview();
}

// The stream opened anew (the device or its options changed), then polled by the timer.
void CaptureWizard::refreshPreview() {
  stream_.reset();
  try {
    stream_ = std::make_unique<core::PreviewStream>(options());
    pollPreview();
    previewTimer_->start();
  } catch (const std::exception& e) {
    previewTimer_->stop();
    preview_->setText(tr("No depth: %1").arg(text(e.what())));
  }
}

void CaptureWizard::pollPreview() {
  if (!stream_) return;
  try {
    if (const auto frame = stream_->next(30)) {
      preview_->setPixmap(QPixmap::fromImage(depthImage(*frame)).scaled(preview_->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation));
    }
  } catch (const std::exception& e) {
    previewTimer_->stop();
    stream_.reset();
    preview_->setText(tr("The depth stopped: %1").arg(text(e.what())));
  }
}

void CaptureWizard::cleanupPage(int id) {
  if (id == kPreview) previewTimer_->stop(), stream_.reset();
  QWizard::cleanupPage(id);
}

CaptureWizard::~CaptureWizard() = default;

void CaptureWizard::startCapture() {
  if (busy_) return;
  busy_ = true;
  captureButton_->setEnabled(false);
  // The frames are kept on disk as captured (the application's data folder), then in the project.
  sessionFolder_ = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/captures/") +
                   QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-hhmmss-zzz"));
  QDir().mkpath(QFileInfo(sessionFolder_).absolutePath());
  const core::CaptureOptions o = options();
  auto* page = static_cast<StepPage*>(this->page(kCapture));
  runInBackground<bool>(
      this, tr("Capturing %1 views…").arg(o.turntableSteps),
      [o, folder = sessionFolder_.toStdString()](const geom::Progress& progress) {
        (void)core::captureSession(o, folder, progress);
        return true;
      },
      [this, page](bool) {
        busy_ = false;
        captureButton_->setEnabled(true);
        try {
          document_.push(core::addCapture(document_.project(), sessionFolder_.toStdString(), customer_.toStdString()));
          capture_ = text(document_.project().objects().back().id);
          body_.clear();
          const auto* c = document_.project().at(capture_.toStdString()).as<core::CaptureSession>();
          captureStatus_->setText(tr("Captured %1 views, %2 frames: kept in the project (and in %3).").arg(c->views).arg(c->frames).arg(sessionFolder_));
          emit captureFinished(true);
        } catch (const std::exception& e) {
          captureStatus_->setText(tr("The capture could not be kept: %1").arg(text(e.what())));
          emit captureFinished(false);
        }
        page->changed();
      },
      [this, page](const QString& why) {
        busy_ = false;
        captureButton_->setEnabled(true);
        captureStatus_->setText(why.isEmpty() ? tr("Capture cancelled; the frames taken are in %1.").arg(sessionFolder_) : tr("The capture failed: %1").arg(why));
        page->changed();
        emit captureFinished(false);
      });
}

void CaptureWizard::startReconstruction() {
  if (busy_ || capture_.isEmpty()) return;
  busy_ = true;
  reconstructStatus_->setText(tr("Reconstructing…"));
  const auto project = std::make_shared<const core::Project>(document_.project());
  auto* page = static_cast<StepPage*>(this->page(kReconstruct));
  using Result = std::shared_ptr<core::Command>;
  runInBackground<Result>(
      this, tr("Reconstructing the body…"),
      [project, capture = capture_.toStdString()](const geom::Progress& progress) -> Result {
        return core::reconstructCapture(*project, capture, nlohmann::json::object(), progress);
      },
      [this, page](Result command) {
        busy_ = false;
        const size_t before = document_.project().objects().size();
        document_.push(std::make_unique<SharedCommand>(std::move(command)));
        body_ = text(document_.project().objects()[before].id);
        const auto& mesh = *core::bodyOf(document_.project().at(body_.toStdString())).mesh;
        reconstructStatus_->setText(tr("A closed body of %L1 triangles, %2 mm tall.").arg(mesh.nFaces()).arg(geom::boundingBox(mesh).sizes().y(), 0, 'f', 0));
        page->changed();
        emit reconstructionFinished(true);
      },
      [this, page](const QString& why) {
        busy_ = false;
        reconstructStatus_->setText(why.isEmpty() ? tr("Reconstruction cancelled: the capture is kept; reconstruct it again.") : tr("The reconstruction failed: %1").arg(why));
        page->changed();
        emit reconstructionFinished(false);
      });
}

void CaptureWizard::showReview() {
  const core::BodyResults r = core::resultsOf(document_.project(), body_.toStdString());
  table_->setRowCount(0);
  if (!r.landmarks || !r.measurements) {
    review_->setText(tr("The body has no landmarks or measurements."));
    return;
  }
  const auto& landmarks = r.landmarks->as<core::Landmarks>()->set;
  QStringList missing;
  for (const auto& [name, why] : landmarks.missing) missing << tr("%1 (%2)").arg(text(name), text(why));
  review_->setText(tr("%1 landmarks found%2.").arg(landmarks.found.size()).arg(missing.isEmpty() ? QString() : tr("; not found: %1").arg(missing.join(QStringLiteral("; ")))));
  const auto& m = *r.measurements->as<core::Measurements>();
  for (const geom::MeasurementDefinition& d : geom::bodyMeasurementKeys()) {
    const auto v = m.valueMm(std::string(d.key));
    if (!v) continue;
    const int row = table_->rowCount();
    table_->insertRow(row);
    table_->setItem(row, 0, new QTableWidgetItem(QString::fromUtf8(d.key.data(), static_cast<int>(d.key.size()))));
    table_->setItem(row, 1, new QTableWidgetItem(QString::number(*v / 10.0, 'f', 1)));
    table_->setItem(row, 2, new QTableWidgetItem(QString::fromUtf8(geom::toString(d.method).data())));
  }
}

}  // namespace sartor::gui
