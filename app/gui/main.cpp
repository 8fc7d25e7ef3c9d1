// sartor: the Qt/VTK workstation.
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include "main_window.hpp"
#include "sartor/core/build_info.hpp"

int main(int argc, char** argv) {
  // Before QApplication: VTK needs its own OpenGL context format.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Sartor"));
  QApplication::setApplicationName(QStringLiteral("Sartor"));
  const auto version = sartor::core::build::version;
  QApplication::setApplicationVersion(QString::fromUtf8(version.data(), static_cast<int>(version.size())));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("CAD workstation for garments and bodies"));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("A project to open (.sartor), or a body mesh to view (.ply, .obj, .off, .stl, .gltf, .glb)"));
  parser.process(app);

  sartor::gui::MainWindow window;
  window.show();
  if (!parser.positionalArguments().isEmpty()) {
    const QString file = parser.positionalArguments().front();
    if (file.endsWith(QLatin1String(".sartor"))) window.openFile(file, false);
    else window.openBody(file);
  }
  // After a crash: the work autosaved before it, offered once the window is up.
  QTimer::singleShot(0, &window, &sartor::gui::MainWindow::offerRecovery);
  return QApplication::exec();
}
