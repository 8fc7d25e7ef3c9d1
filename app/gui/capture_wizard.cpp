#include "capture_wizard.hpp"

#include <QCheckBox>
#include <QFileInfo>
#include <QListWidget>
#include <QDialogButtonBox>
#include <QDialog>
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
#include "sartor/geom/error.hpp"
#include "sartor/scan/board.hpp"
#include "sartor/scan/calibration_file.hpp"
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
  calibration_ = new QComboBox(page);
  calibration_->setToolTip(tr("The turntable's axis in the camera's frame, which puts the views together"));
  auto* fromFile = new QPushButton(tr("From File…"), page);
  fromFile->setToolTip(tr("Keep a turntable calibration file (sartor-cli calibrate turntable's) in the project"));
  connect(fromFile, &QPushButton::clicked, this, &CaptureWizard::addCalibrationFile);
  auto* calibrate = new QPushButton(tr("Calibrate…"), page);
  calibrate->setToolTip(tr("Calibrate the turntable now from images of a board fixed on it"));
  connect(calibrate, &QPushButton::clicked, this, &CaptureWizard::calibrateDialog);
  calibrationNote_ = new QLabel(page);
  calibrationNote_->setWordWrap(true);
  auto* row = new QHBoxLayout;
  row->addWidget(calibration_, 1);
  row->addWidget(fromFile);
  row->addWidget(calibrate);
  auto* form = new QFormLayout(page);
  form->addRow(tr("Device:"), device_);
  form->addRow(tr("Turntable views:"), steps_);
  form->addRow(tr("Sensors in the column:"), sensors_);
  form->addRow(tr("Turntable calibration:"), row);
  form->addRow(calibrationNote_);
  connect(device_, qOverload<int>(&QComboBox::currentIndexChanged), this, &CaptureWizard::checkCalibration);
  connect(calibration_, qOverload<int>(&QComboBox::currentIndexChanged), this, &CaptureWizard::checkCalibration);
  listCalibrations();
  return page;
}

// The project's turntable calibrations, newest first, and none; `choose` selected.
void CaptureWizard::listCalibrations(const QString& choose) {
  const QSignalBlocker block(calibration_);
  calibration_->clear();
  const auto calibrations = document_.project().ofKind(core::ObjectKind::Calibration);
  for (auto it = calibrations.rbegin(); it != calibrations.rend(); ++it) {
    if ((*it)->provenance.operation == core::kCalibrateTurntable) calibration_->addItem(text((*it)->name + " (" + (*it)->id + ")"), text((*it)->id));
  }
  calibration_->addItem(tr("None"), QString());
  const int chosen = choose.isEmpty() ? 0 : calibration_->findData(choose);
  calibration_->setCurrentIndex(std::max(0, chosen));
  checkCalibration();
}

QString CaptureWizard::calibrationId() const {
  const bool synthetic = device_->currentData().toString() == QLatin1String(core::kSyntheticTurntable);
  return synthetic ? QString() : calibration_->currentData().toString();
}

QString CaptureWizard::calibrationCheck() const { return calibrationNote_->text(); }

// What the chosen calibration is, and whether it is of the chosen device.
void CaptureWizard::checkCalibration() {
  const bool synthetic = device_->currentData().toString() == QLatin1String(core::kSyntheticTurntable);
  sensors_->setEnabled(synthetic);
  calibration_->setEnabled(!synthetic);
  if (synthetic) {
    calibrationNote_->setText(tr("The synthetic turntable's poses are exact: it needs no calibration."));
    return;
  }
  const QString id = calibration_->currentData().toString();
  const core::ProjectObject* o = id.isEmpty() ? nullptr : document_.project().find(id.toStdString());
  std::optional<scan::TurntableCalibration> c;
  QString why;
  try {
    if (o) c = core::turntableCalibrationOf(*o);
  } catch (const std::exception& e) {
    why = text(e.what());
  }
  if (!c) {
    calibrationNote_->setText(why.isEmpty() ? tr("Without the turntable's calibration the views cannot be put together: calibrate it (Calibrate…) "
                                                 "or keep its file in the project (From File…).")
                                            : tr("The calibration cannot be read: %1").arg(why));
    return;
  }
  QString note = tr("Axis from %1 views of the board, %2 mm RMS from a pure turn; made %3 for %4.")
                     .arg(c->viewNames.size())
                     .arg(c->axis.rmsMm, 0, 'f', 2)
                     .arg(text(c->calibrationTime), text(c->sensorName.empty() ? c->sensorUri : c->sensorName));
  const QString device = device_->currentData().toString();
  if (!c->sensorUri.empty() && c->sensorUri != device.toStdString()) {
    note += QLatin1Char(' ') + tr("It was made with another sensor (%1): calibrate this one, or its views will not fit together.").arg(text(c->sensorUri));
  }
  if (c->axis.rmsMm > 2.0) note += QLatin1Char(' ') + tr("Its RMS is high: was the board fixed while the turntable turned?");
  calibrationNote_->setText(note);
}

void CaptureWizard::addCalibrationFile() {
  const QString f = QFileDialog::getOpenFileName(this, tr("Turntable Calibration"), QString(), tr("Turntable calibrations (*.yml *.yaml *.json)"));
  if (f.isEmpty()) return;
  try {
    document_.push(core::addTurntableCalibration(document_.project(), f.toStdString()));
    listCalibrations(text(document_.project().objects().back().id));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Not a turntable calibration"), text(e.what()));
  }
}

void CaptureWizard::calibrateTurntable(const core::TurntableCalibrationInput& input) {
  if (busy_) return;
  busy_ = true;
  // Kept with the application's data, then in the project.
  const QString file = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/calibrations/turntable-") +
                       QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-hhmmss-zzz")) + QStringLiteral(".yml");
  QDir().mkpath(QFileInfo(file).absolutePath());
  runInBackground<scan::TurntableCalibration>(
      this, tr("Calibrating the turntable from %1 images…").arg(input.images.size()),
      [input, path = file.toStdString()](const geom::Progress& progress) {
        scan::TurntableCalibration c = core::calibrateTurntable(input, progress);
        scan::saveTurntableCalibration(path, c);
        return c;
      },
      [this, file](scan::TurntableCalibration c) {
        busy_ = false;
        try {
          document_.push(core::addTurntableCalibration(document_.project(), file.toStdString(), "Turntable " + c.calibrationTime));
          listCalibrations(text(document_.project().objects().back().id));
        } catch (const std::exception& e) {
          QMessageBox::critical(this, tr("Turntable calibration"), text(e.what()));
          emit calibrationFinished(false);
          return;
        }
        if (!c.rejected.empty()) {
          QStringList names;
          for (const scan::RejectedImage& r : c.rejected) names << text(r.imageName + ": " + r.reason);
          calibrationNote_->setText(calibrationNote_->text() + QLatin1Char(' ') + tr("%1 images were left out (%2).").arg(c.rejected.size()).arg(names.join(QStringLiteral("; "))));
        }
        emit calibrationFinished(true);
      },
      [this](const QString& why) {
        busy_ = false;
        if (!why.isEmpty()) QMessageBox::warning(this, tr("Turntable calibration"), why);
        emit calibrationFinished(false);
      });
}

// The images of the board on the turntable, the camera's intrinsics and the board.
void CaptureWizard::calibrateDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Calibrate the Turntable"));
  auto* info = new QLabel(tr("Fix a calibration board upright on the turntable, facing the camera, and take an image of it at each of several "
                             "angles as the turntable turns one way (the board whole in every image)."),
                          &dialog);
  info->setWordWrap(true);
  auto* images = new QListWidget(&dialog);
  auto* addImages = new QPushButton(tr("Add Images…"), &dialog);
  connect(addImages, &QPushButton::clicked, &dialog, [&] {
    for (const QString& f : QFileDialog::getOpenFileNames(&dialog, tr("Images of the Board"), QString(), tr("Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)"))) {
      images->addItem(f);
    }
  });
  auto* camera = new QLineEdit(&dialog);
  camera->setPlaceholderText(tr("camera.yml (sartor-cli calibrate)"));
  auto* chooseCamera = new QPushButton(tr("Choose…"), &dialog);
  connect(chooseCamera, &QPushButton::clicked, &dialog, [&] {
    const QString f = QFileDialog::getOpenFileName(&dialog, tr("Camera Calibration"), QString(), tr("Calibrations (*.yml *.yaml *.json)"));
    if (!f.isEmpty()) camera->setText(f);
  });
  auto* board = new QLineEdit(QStringLiteral("chessboard:9x6"), &dialog);
  board->setToolTip(tr("chessboard:COLSxROWS (inner corners) or charuco:COLSxROWS (squares)"));
  auto* square = new QLineEdit(QStringLiteral("25mm"), &dialog);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Calibrate"));
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* cameraRow = new QHBoxLayout;
  cameraRow->addWidget(camera, 1);
  cameraRow->addWidget(chooseCamera);
  auto* form = new QFormLayout(&dialog);
  form->addRow(info);
  form->addRow(tr("Images, in the order it turned:"), images);
  form->addRow(QString(), addImages);
  form->addRow(tr("Camera:"), cameraRow);
  form->addRow(tr("Board:"), board);
  form->addRow(tr("Square:"), square);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  try {
    core::TurntableCalibrationInput input;
    for (int i = 0; i < images->count(); ++i) input.images.emplace_back(images->item(i)->text().toStdString());
    input.camera = camera->text().toStdString();
    input.board = scan::parseBoard(board->text().toStdString(), scan::parseLengthMm(square->text().toStdString()));
    input.sensorUri = device_->currentData().toString().toStdString();
    if (input.images.size() < 2) throw InvalidInput("give at least two images of the board, taken at different angles");
    if (input.camera.empty()) throw InvalidInput("give the camera's calibration (its intrinsics)");
    calibrateTurntable(input);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Turntable calibration"), text(e.what()));
  }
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

void CaptureWizard::setDevice(const QString& uri, const QString& name) {
  int i = device_->findData(uri);
  if (i < 0) device_->addItem(tr("%1 (%2)").arg(name, uri), uri), i = device_->count() - 1;
  device_->setCurrentIndex(i);
}

core::CaptureOptions CaptureWizard::options() const {
  core::CaptureOptions o;
  o.device = device_->currentData().toString().toStdString();
  o.turntableSteps = steps_->value();
  o.sensors = sensors_->value();
  // The chosen calibration written out for the capture to read.
  if (const QString id = calibrationId(); !id.isEmpty()) {
    const QString file = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/calibrations/") + id + QStringLiteral(".yml");
    core::writeTurntableCalibration(document_.project().at(id.toStdString()), file.toStdString());
    o.turntableCalibration = file.toStdString();
  }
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
  core::CaptureOptions o;
  try {
    o = options();
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Capture"), text(e.what()));
    return;
  }
  busy_ = true;
  captureButton_->setEnabled(false);
  // The frames are kept on disk as captured (the application's data folder), then in the project.
  sessionFolder_ = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/captures/") +
                   QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-hhmmss-zzz"));
  QDir().mkpath(QFileInfo(sessionFolder_).absolutePath());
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
          const QString calibration = calibrationId();
          document_.push(core::addCapture(document_.project(), sessionFolder_.toStdString(), customer_.toStdString(),
                                          calibration.isEmpty() ? std::nullopt : std::optional(calibration.toStdString())));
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
