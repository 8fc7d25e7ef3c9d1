#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <QUndoStack>
#include <memory>

#include "sartor/core/command.hpp"
#include "sartor/core/project.hpp"
#include "sartor/core/recovery.hpp"

namespace sartor::gui {

/// A core command held by a shared pointer: what a background job hands back (Qt's and the
/// standard library's callbacks copy what they hold).
class SharedCommand final : public core::Command {
 public:
  explicit SharedCommand(std::shared_ptr<core::Command> command) : command_(std::move(command)) {}
  [[nodiscard]] const std::string& text() const override { return command_->text(); }
  void redo(core::Project& project) override { command_->redo(project); }
  void undo(core::Project& project) override { command_->undo(project); }

 private:
  std::shared_ptr<core::Command> command_;
};

/// The open project as the workstation holds it: the core document, its file, and a
/// QUndoStack whose commands are the core's commands (the GUI only adapts them). Autosaves
/// unsaved work to the recovery folder every few minutes and removes the copy once saved.
class ProjectDocument : public QObject {
  Q_OBJECT

 public:
  /// `recoveryFolder`: where autosaved copies go (the user's data folder in the program).
  explicit ProjectDocument(const QString& recoveryFolder, QObject* parent = nullptr);
  ~ProjectDocument() override;

  [[nodiscard]] const core::Project& project() const { return project_; }
  [[nodiscard]] QUndoStack* undoStack() { return &undo_; }
  /// The project's file; empty for one never saved.
  [[nodiscard]] const QString& filePath() const { return file_; }
  [[nodiscard]] bool isModified() const { return !undo_.isClean(); }
  /// For the window title: the file's name, or "Untitled".
  [[nodiscard]] QString displayName() const;

  /// Does `command` and keeps it for undo.
  void push(std::unique_ptr<core::Command> command);

  /// An empty, unsaved project in place of this one (the caller asked about unsaved work).
  void newProject();
  /// Reads a project file in place of this one. Throws what core::loadProject throws; on
  /// failure this document is unchanged.
  void open(const QString& path);
  /// Adopts `project` (a recovered copy) as unsaved work belonging to `path` (may be empty).
  void adopt(core::Project project, const QString& path);
  /// Saves to the file (saveAs where there is none). Throws sartor::FileError; the document
  /// and the file on disk are then as they were.
  void save();
  void saveAs(const QString& path);

  /// Writes the recovery copy now if there is unsaved work (the timer does it every
  /// autosaveIntervalMs()).
  void autosave();
  [[nodiscard]] int autosaveIntervalMs() const { return timer_.interval(); }
  void setAutosaveIntervalMs(int ms) { timer_.setInterval(ms); }
  [[nodiscard]] core::RecoveryStore& recovery() { return recovery_; }

 signals:
  /// The document changed (a command done or undone, a project opened).
  void changed();
  /// The file or its modified state changed: the window title follows.
  void titleChanged();

 private:
  void reset(core::Project project, const QString& path);

  core::Project project_;
  QUndoStack undo_;
  QString file_;
  core::RecoveryStore recovery_;
  QTimer timer_;
};

}  // namespace sartor::gui
