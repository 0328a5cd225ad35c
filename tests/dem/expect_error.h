#pragma once
// Checks that bad input is refused with a message naming the quantity and its allowed range.
#include "common/error.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

/// Runs f, expects a common::InputError whose message contains every fragment.
inline void expect_input_error(const std::function<void()> &f, const std::vector<std::string> &fragments) {
  try {
    f();
    ADD_FAILURE() << "no error raised; expected one mentioning '" << fragments.front() << "'";
  } catch (const common::InputError &e) {
    const std::string what = e.what();
    for (const std::string &frag : fragments)
      EXPECT_NE(what.find(frag), std::string::npos) << "message '" << what << "' lacks '" << frag << "'";
  }
}
