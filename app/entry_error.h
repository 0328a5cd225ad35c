#pragma once
// The app names the entry errors of common/entry_error.h as its own.
#include "common/entry_error.h"

namespace app {
using common::EntryError;
using common::require_entry;
} // namespace app
