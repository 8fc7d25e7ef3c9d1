#pragma once
#include <gtest/gtest.h>

#include <string>

namespace sartor::test {

/// The message of the E that `f` throws (a failure if it throws nothing).
template <class E, class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "nothing was thrown";
  return {};
}

}  // namespace sartor::test
