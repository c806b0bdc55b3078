#include "plugins/plugin_exceptions.hpp"

#include <sloshwing/errors.hpp>

#include <stdexcept>

namespace sloshwing {

void rethrow_from_core() {
  try {
    throw;
  } catch (const InputError& e) { throw InputError(e); } catch (const PluginError& e) {
    throw PluginError(e);
  } catch (const Unstable& e) { throw Unstable(e); } catch (const NotProvided& e) {
    throw NotProvided(e);
  } catch (const std::exception& e) { throw std::runtime_error(e.what()); } catch (...) {
    throw std::runtime_error("a plugin threw an exception that is not a std::exception");
  }
}

}  // namespace sloshwing
