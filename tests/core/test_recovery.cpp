// Autosave and recovery: a program's copy of its unsaved work is offered at the next start
// only when the program that wrote it is gone, and loads as the work it was.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sample_project.hpp"
#include "sartor/core/project_file.hpp"
#include "sartor/core/recovery.hpp"

namespace fs = std::filesystem;
using namespace sartor;
using namespace sartor::core;

TEST(Recovery, TheCopyOfAProgramThatDiedIsOfferedAndLoadsAsItsWork) {
  const fs::path folder = test::freshFolder("recovery");
  Project project;
  UndoStack stack(project);
  test::buildSampleProject(project, stack, folder);
  const RecoveryStore store(folder / "autosave");

  // A program that autosaves and dies without cleaning up (as a crash leaves it).
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    RecoveryStore(folder / "autosave").write(project, folder / "Ann.sartor");
    _exit(0);  // no discardOwn: it "crashed"
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);

  // This program's own copy is not offered while it runs.
  RecoveryStore mine(folder / "autosave");
  mine.write(project, {});
  const std::vector<RecoveryCopy> offered = store.orphans();
  ASSERT_EQ(offered.size(), 1u);
  EXPECT_EQ(offered[0].original, fs::absolute(folder / "Ann.sartor"));
  EXPECT_FALSE(offered[0].savedAt.empty());
  const Project recovered = loadProject(offered[0].file);
  EXPECT_TRUE(recovered == project);

  RecoveryStore::discard(offered[0]);
  EXPECT_TRUE(store.orphans().empty());
  mine.discardOwn();
  size_t left = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder / "autosave")) ++left;
  EXPECT_EQ(left, 0u);
}
