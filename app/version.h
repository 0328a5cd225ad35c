#pragma once
// The program version, from project(VERSION) in the top-level CMakeLists.txt.
namespace app {
inline constexpr const char *version = WEDGE_TRIAX_VERSION;
}
