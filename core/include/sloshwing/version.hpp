#pragma once
// The SDK version a plugin is built against. The loader refuses a plugin whose major or minor
// version differs from the core's: the coupling interface is a C++ ABI, so any change to a class in
// this folder bumps the minor version. The helpers in toolkit/ are not part of the interface: a
// plugin compiles them into itself, and changing them changes no version.
#define SLOSHWING_SDK_VERSION_MAJOR 1
#define SLOSHWING_SDK_VERSION_MINOR 6

namespace sloshwing {
inline constexpr int sdk_version_major = SLOSHWING_SDK_VERSION_MAJOR;
inline constexpr int sdk_version_minor = SLOSHWING_SDK_VERSION_MINOR;
}  // namespace sloshwing
