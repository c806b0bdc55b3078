#pragma once
// The one macro a plugin needs: SLOSHWING_PLUGIN(Class, "name", "version").
// It exports four C functions: a handshake the loader checks before it makes any C++ object of
// the plugin (SDK version, layout of the exchanged structs, compiler), a factory, a destroyer, and
// the plugin's key list (Class::keys(), keys.hpp) when the class declares one.
#include <sloshwing/keys.hpp>
#include <sloshwing/plugin.hpp>
#include <sloshwing/version.hpp>

#include <type_traits>

extern "C" {
struct sloshwing_handshake {
  int sdk_major;
  int sdk_minor;
  unsigned sizeof_motion, alignof_motion;
  unsigned sizeof_loads, alignof_loads;
  unsigned sizeof_step;
  unsigned sizeof_params;
  int role;              // sloshwing::Role
  const char* name;      // must match the library file name libsloshwing_<name>.so
  const char* version;   // the plugin's own version
  const char* compiler;  // sloshwing_compiler_id() of the build
};
}

// Compiler family, major version and standard-library ABI: a plugin must agree with the core on
// all three for C++ objects to cross the boundary.
#define SLOSHWING_STR2(x) #x
#define SLOSHWING_STR(x) SLOSHWING_STR2(x)
#if defined(__clang__)
#define SLOSHWING_COMPILER_FAMILY "clang-" SLOSHWING_STR(__clang_major__)
#elif defined(__GNUC__)
#define SLOSHWING_COMPILER_FAMILY "gcc-" SLOSHWING_STR(__GNUC__)
#else
#define SLOSHWING_COMPILER_FAMILY "unknown"
#endif
#define SLOSHWING_COMPILER_ID SLOSHWING_COMPILER_FAMILY " cxx11abi=" SLOSHWING_STR(_GLIBCXX_USE_CXX11_ABI)

namespace sloshwing {
template <class T>
constexpr Role role_of() {
  static_assert(std::is_base_of_v<Plugin, T>, "a plugin class derives from Structure, Aerodynamics or Fuel");
  if constexpr (std::is_base_of_v<Structure, T>)
    return Role::structure;
  else if constexpr (std::is_base_of_v<Aerodynamics, T>)
    return Role::aerodynamics;
  else {
    static_assert(std::is_base_of_v<Fuel, T>, "a plugin class derives from Structure, Aerodynamics or Fuel");
    return Role::fuel;
  }
}

inline sloshwing_handshake make_handshake(Role role, const char* name, const char* version) {
  return {SLOSHWING_SDK_VERSION_MAJOR,
          SLOSHWING_SDK_VERSION_MINOR,
          sizeof(Motion),
          alignof(Motion),
          sizeof(Loads),
          alignof(Loads),
          sizeof(Step),
          sizeof(Params),
          static_cast<int>(role),
          name,
          version,
          SLOSHWING_COMPILER_ID};
}

// The class's static keys(), if it has one.
template <class T>
bool plugin_keys(KeyList* out) {
  if constexpr (requires { T::keys(); }) {
    *out = T::keys();
    return true;
  } else {
    return false;
  }
}
}  // namespace sloshwing

#define SLOSHWING_PLUGIN(Class, Name, Version)                                                                  \
  extern "C" SLOSHWING_VISIBLE const sloshwing_handshake* sloshwing_plugin_handshake() {                        \
    static const sloshwing_handshake h = sloshwing::make_handshake(sloshwing::role_of<Class>(), Name, Version); \
    return &h;                                                                                                  \
  }                                                                                                             \
  extern "C" SLOSHWING_VISIBLE sloshwing::Plugin* sloshwing_plugin_create() { return new Class(); }             \
  extern "C" SLOSHWING_VISIBLE void sloshwing_plugin_destroy(sloshwing::Plugin* p) { delete p; }                \
  extern "C" SLOSHWING_VISIBLE bool sloshwing_plugin_keys(sloshwing::KeyList* out) {                            \
    return sloshwing::plugin_keys<Class>(out);                                                                  \
  }
