#pragma once

#include <QString>
#include <functional>
#include <memory>

#include "sartor/geom/progress.hpp"

class QWidget;

namespace sartor::gui {

/// Runs `work` on a worker thread behind a window-modal progress dialog with Cancel (its
/// Progress reports to the bar and throws sartor::Cancelled once Cancel is pressed). Back on
/// the GUI thread, `done` gets `work`'s result, or `failed` the error's message (empty when
/// cancelled). `work` must not touch widgets or the document: it works on copies.
template <class Result>
void runInBackground(QWidget* parent, const QString& label, std::function<Result(const geom::Progress&)> work,
                     std::function<void(Result)> done, std::function<void(const QString& why)> failed);

/// The type-erased engine behind runInBackground.
void runJob(QWidget* parent, const QString& label, std::function<std::function<void()>(const geom::Progress&)> work,
            std::function<void(const QString& why)> failed);

template <class Result>
void runInBackground(QWidget* parent, const QString& label, std::function<Result(const geom::Progress&)> work,
                     std::function<void(Result)> done, std::function<void(const QString& why)> failed) {
  runJob(
      parent, label,
      [work = std::move(work), done = std::move(done)](const geom::Progress& progress) -> std::function<void()> {
        auto result = std::make_shared<Result>(work(progress));
        return [done, result] { done(std::move(*result)); };
      },
      std::move(failed));
}

}  // namespace sartor::gui
