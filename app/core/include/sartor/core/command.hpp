#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sartor/core/project.hpp"

namespace sartor::core {

/// A change to the document that can be undone: every change goes through one. Independent
/// of widgets: the GUI wraps each in a QUndoCommand, the CLI and tests use UndoStack.
class Command {
 public:
  virtual ~Command() = default;
  /// For the Edit menu: "Rename body", "Delete customer Ann".
  [[nodiscard]] virtual const std::string& text() const = 0;
  virtual void redo(Project& project) = 0;
  virtual void undo(Project& project) = 0;
};

/// The one kind of command there is: the objects a change touched, as they were and as they
/// became, and the order of the objects before and after. Undo puts back exactly what was
/// there; redo exactly what the change made.
class ObjectsEdit final : public Command {
 public:
  /// Runs `change` on a copy of `project` (which it leaves as it is) and keeps the
  /// difference. `change` may throw; then no command is made.
  static std::unique_ptr<ObjectsEdit> make(std::string text, const Project& project, const std::function<void(Project&)>& change);

  [[nodiscard]] const std::string& text() const override { return text_; }
  void redo(Project& project) override { apply(project, false); }
  void undo(Project& project) override { apply(project, true); }
  /// Whether the change changed nothing (a rename to the same name).
  [[nodiscard]] bool empty() const { return changes_.empty() && order_[0] == order_[1] && serial_[0] == serial_[1]; }

 private:
  struct Change {
    std::optional<ProjectObject> state[2];  // before, after
  };
  void apply(Project& project, bool backwards) const;

  std::string text_;
  std::vector<Change> changes_;
  std::vector<std::string> order_[2];
  int serial_[2] = {0, 0};
  bool purge_[2] = {false, false};
};

/// Commands done and undone, for headless use (the GUI's QUndoStack does this there).
class UndoStack {
 public:
  explicit UndoStack(Project& project) : project_(project) {}
  /// Does `command` and keeps it; drops what was undone after the current point.
  void push(std::unique_ptr<Command> command);
  [[nodiscard]] bool canUndo() const { return index_ > 0; }
  [[nodiscard]] bool canRedo() const { return index_ < commands_.size(); }
  void undo();
  void redo();
  [[nodiscard]] std::size_t index() const { return index_; }
  [[nodiscard]] std::size_t count() const { return commands_.size(); }
  /// Whether the document is as it was when setClean() was last called (saved).
  [[nodiscard]] bool isClean() const { return clean_ == index_; }
  void setClean() { clean_ = index_; }

 private:
  Project& project_;
  std::vector<std::unique_ptr<Command>> commands_;
  std::size_t index_ = 0;
  std::optional<std::size_t> clean_ = 0;
};

}  // namespace sartor::core
