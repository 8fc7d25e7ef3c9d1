#pragma once

#include <QWizard>
#include <memory>
#include <optional>

#include "sartor/core/capture.hpp"
#include "sartor/core/turntable_calibration.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace sartor::gui {

class ProjectDocument;

/// The technician's capture, step by step: the customer and their consent, the device (the
/// synthetic turntable or a depth camera) and its calibration, a live depth preview, the
/// guided capture, the reconstruction (progress and Cancel), the landmarks' review and the
/// measurements. Each step's result goes into the project as it is made (a command each, so
/// undo takes it back): leaving the wizard early loses nothing captured.
class CaptureWizard : public QWizard {
  Q_OBJECT

 public:
  enum Page { kCustomer, kDevice, kPreview, kCapture, kReconstruct, kReview };

  CaptureWizard(ProjectDocument& document, QWidget* parent = nullptr);

  // For scripted use and tests: what the pages' fields hold.
  void setCustomer(const QString& name, const QString& consentScope);
  void setSyntheticTurntable(int steps, int sensors);
  /// A depth camera (an OpenNI2 URI, or an .oni recording's path), listed if it was not.
  void setDevice(const QString& uri, const QString& name);
  /// Calibrates the turntable from images of a board fixed on it (in the background, with
  /// progress and Cancel), keeps the calibration in the project and chooses it for the
  /// capture; calibrationFinished tells how it ended. What the Calibrate… dialog runs.
  void calibrateTurntable(const core::TurntableCalibrationInput& input);
  /// The project's calibration chosen for the capture (its id), or none.
  [[nodiscard]] QString calibrationId() const;
  /// What the device page says of the chosen calibration (its check).
  [[nodiscard]] QString calibrationCheck() const;
  /// The ids the wizard made: the customer, the capture, the body.
  [[nodiscard]] const QString& customerId() const { return customer_; }
  [[nodiscard]] const QString& captureId() const { return capture_; }
  [[nodiscard]] const QString& bodyId() const { return body_; }
  [[nodiscard]] QTableWidget* measurementTable() const { return table_; }

  bool validateCurrentPage() override;
  void initializePage(int id) override;
  void cleanupPage(int id) override;
  ~CaptureWizard() override;

 signals:
  /// A capture or reconstruction has ended (`ok` false when it failed or was cancelled).
  void captureFinished(bool ok);
  void calibrationFinished(bool ok);
  void reconstructionFinished(bool ok);

 private:
  QWizardPage* customerPage();
  QWizardPage* devicePage();
  QWizardPage* previewPage();
  QWizardPage* capturePage();
  QWizardPage* reconstructPage();
  QWizardPage* reviewPage();
  core::CaptureOptions options() const;
  void refreshPreview();
  void pollPreview();
  void startCapture();
  void startReconstruction();
  void showReview();
  void listCalibrations(const QString& choose = {});
  void checkCalibration();
  void calibrateDialog();
  void addCalibrationFile();

  ProjectDocument& document_;
  QComboBox* customers_ = nullptr;
  QLineEdit* newCustomer_ = nullptr;
  QCheckBox* consent_ = nullptr;
  QLineEdit* scope_ = nullptr;
  QComboBox* device_ = nullptr;
  QSpinBox* steps_ = nullptr;
  QSpinBox* sensors_ = nullptr;
  QComboBox* calibration_ = nullptr;  // the project's turntable calibrations
  QLabel* preview_ = nullptr;
  QLabel* calibrationNote_ = nullptr;
  QLabel* captureStatus_ = nullptr;
  QPushButton* captureButton_ = nullptr;
  QLabel* reconstructStatus_ = nullptr;
  bool busy_ = false;
  QLabel* review_ = nullptr;
  QTableWidget* table_ = nullptr;
  QString customer_, capture_, body_;
  QString sessionFolder_;
  std::unique_ptr<core::PreviewStream> stream_;  // the preview page's live depth
  QTimer* previewTimer_ = nullptr;
};

/// A depth frame as a picture: near warm, far cool, no return black.
[[nodiscard]] QImage depthImage(const scan::DepthFrame& frame);

}  // namespace sartor::gui
