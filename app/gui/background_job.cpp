#include "background_job.hpp"

#include <QApplication>
#include <QPointer>
#include <QProgressDialog>
#include <QTimer>
#include <atomic>
#include <thread>

#include "sartor/geom/error.hpp"

namespace sartor::gui {

void runJob(QWidget* parent, const QString& label, std::function<std::function<void()>(const geom::Progress&)> work,
            std::function<void(const QString& why)> failed) {
  struct State {
    std::atomic<double> fraction{0.0};
    std::atomic<bool> cancel{false};
  };
  const auto state = std::make_shared<State>();
  auto* dialog = new QProgressDialog(label, QObject::tr("Cancel"), 0, 100, parent);
  dialog->setWindowModality(Qt::WindowModal);
  dialog->setMinimumDuration(300);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  QObject::connect(dialog, &QProgressDialog::canceled, dialog, [state] { state->cancel = true; });
  auto* timer = new QTimer(dialog);
  QObject::connect(timer, &QTimer::timeout, dialog, [dialog, state] { dialog->setValue(static_cast<int>(100.0 * state->fraction)); });
  timer->start(100);
  const QPointer<QWidget> window(parent);
  const QPointer<QProgressDialog> progress(dialog);
  std::thread([window, progress, state, work = std::move(work), failed = std::move(failed)] {
    // Back on the GUI thread: the window or the dialog may have gone meanwhile.
    const auto finish = [window, progress](std::function<void()> then) {
      QMetaObject::invokeMethod(
          qApp,
          [window, progress, then] {
            if (progress) progress->close();
            if (window) then();
          },
          Qt::QueuedConnection);
    };
    try {
      const geom::Progress report([state](double fraction, std::string_view) {
        state->fraction = fraction;
        return !state->cancel;
      });
      finish(work(report));
    } catch (const Cancelled&) {
      finish([failed] { failed({}); });
    } catch (const std::exception& e) {
      const QString why = QString::fromStdString(e.what());
      finish([failed, why] { failed(why); });
    }
  }).detach();
}

}  // namespace sartor::gui
