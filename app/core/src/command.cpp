#include "sartor/core/command.hpp"

#include <map>

#include "sartor/geom/error.hpp"

namespace sartor::core {
namespace {

std::vector<std::string> idsOf(const Project& p) {
  std::vector<std::string> ids;
  ids.reserve(p.objects().size());
  for (const ProjectObject& o : p.objects()) ids.push_back(o.id);
  return ids;
}

}  // namespace

std::unique_ptr<ObjectsEdit> ObjectsEdit::make(std::string text, const Project& project, const std::function<void(Project&)>& change) {
  Project after = project;
  change(after);
  auto edit = std::unique_ptr<ObjectsEdit>(new ObjectsEdit);
  edit->text_ = std::move(text);
  std::map<std::string, Change> changes;
  for (const ProjectObject& o : project.objects()) {
    const ProjectObject* now = after.find(o.id);
    if (!now || !(*now == o)) changes[o.id].state[0] = o;
  }
  for (const ProjectObject& o : after.objects()) {
    const ProjectObject* was = project.find(o.id);
    if (!was || !(*was == o)) changes[o.id].state[1] = o;
  }
  for (auto& [id, c] : changes) edit->changes_.push_back(std::move(c));
  edit->order_[0] = idsOf(project), edit->order_[1] = idsOf(after);
  edit->serial_[0] = project.nextSerial(), edit->serial_[1] = after.nextSerial();
  edit->purge_[0] = project.purgeHistoryOnSave, edit->purge_[1] = after.purgeHistoryOnSave;
  return edit;
}

void ObjectsEdit::apply(Project& project, bool backwards) const {
  const int from = backwards ? 1 : 0, to = backwards ? 0 : 1;
  for (const Change& c : changes_) {
    if (c.state[from] && !c.state[to]) project.erase(c.state[from]->id);
  }
  for (const Change& c : changes_) {
    if (c.state[from] && c.state[to]) project.replace(*c.state[to]);
    else if (c.state[to]) project.insert(*c.state[to]);
  }
  project.reorder(order_[to]);
  project.setNextSerial(serial_[to]);
  project.purgeHistoryOnSave = purge_[to];
}

void UndoStack::push(std::unique_ptr<Command> command) {
  command->redo(project_);
  if (clean_ && *clean_ > index_) clean_.reset();  // the saved state can no longer be reached
  commands_.resize(index_);
  commands_.push_back(std::move(command));
  ++index_;
}

void UndoStack::undo() {
  if (!canUndo()) throw InvalidInput("nothing to undo");
  commands_[--index_]->undo(project_);
}

void UndoStack::redo() {
  if (!canRedo()) throw InvalidInput("nothing to redo");
  commands_[index_++]->redo(project_);
}

}  // namespace sartor::core
