#include "project_document.hpp"

#include <QFileInfo>

#include "sartor/core/project_file.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::gui {
namespace {

constexpr int kAutosaveMs = 3 * 60 * 1000;

// A core command as a QUndoCommand: the core does the change, the document tells the views.
class CommandAdapter final : public QUndoCommand {
 public:
  CommandAdapter(std::unique_ptr<core::Command> command, core::Project& project, ProjectDocument& document)
      : QUndoCommand(QString::fromStdString(command->text())), command_(std::move(command)), project_(project), document_(document) {}
  void redo() override {
    command_->redo(project_);
    emit document_.changed();
  }
  void undo() override {
    command_->undo(project_);
    emit document_.changed();
  }

 private:
  std::unique_ptr<core::Command> command_;
  core::Project& project_;
  ProjectDocument& document_;
};

}  // namespace

ProjectDocument::ProjectDocument(const QString& recoveryFolder, QObject* parent)
    : QObject(parent), recovery_(recoveryFolder.toStdString()) {
  connect(&undo_, &QUndoStack::cleanChanged, this, &ProjectDocument::titleChanged);
  timer_.setInterval(kAutosaveMs);
  connect(&timer_, &QTimer::timeout, this, &ProjectDocument::autosave);
  timer_.start();
}

ProjectDocument::~ProjectDocument() {
  // A normal end: no copy is left to offer at the next start (the window asked about unsaved work).
  recovery_.discardOwn();
}

QString ProjectDocument::displayName() const { return file_.isEmpty() ? tr("Untitled") : QFileInfo(file_).fileName(); }

void ProjectDocument::push(std::unique_ptr<core::Command> command) { undo_.push(new CommandAdapter(std::move(command), project_, *this)); }

void ProjectDocument::reset(core::Project project, const QString& path) {
  undo_.clear();
  project_ = std::move(project);
  file_ = path;
  recovery_.discardOwn();
  emit changed();
  emit titleChanged();
}

void ProjectDocument::newProject() { reset({}, {}); }

void ProjectDocument::open(const QString& path) { reset(core::loadProject(path.toStdString()), QFileInfo(path).absoluteFilePath()); }

void ProjectDocument::adopt(core::Project project, const QString& path) {
  reset(std::move(project), path);
  // Unsaved until saved: a command that changes nothing marks the stack as not clean.
  undo_.resetClean();
  emit titleChanged();
}

void ProjectDocument::save() {
  if (file_.isEmpty()) throw FileError("the project has no file yet: use Save As");
  saveAs(file_);
}

void ProjectDocument::saveAs(const QString& path) {
  const core::SaveReport r = core::saveProject(project_, path.toStdString());
  if (r.historyPurged) {
    // Deleted data is in no copy either: every recovery copy of this file goes.
    project_.purgeHistoryOnSave = false;
    for (const core::RecoveryCopy& copy : recovery_.orphans()) {
      if (copy.original == std::filesystem::absolute(path.toStdString())) core::RecoveryStore::discard(copy);
    }
  }
  file_ = QFileInfo(path).absoluteFilePath();
  undo_.setClean();
  recovery_.discardOwn();
  emit titleChanged();
}

void ProjectDocument::autosave() {
  if (isModified()) recovery_.write(project_, file_.toStdString());
}

}  // namespace sartor::gui
