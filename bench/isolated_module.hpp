// A peer library's module (the KDL and the Pinocchio peer) loaded in isolation from libardl.
#pragma once

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace ardl::bench {

/// Opens the module at $env_var (when set and not empty) or default_path, once, never unloaded.
/// RTLD_LOCAL keeps its symbols and its dependencies' out of the global scope; RTLD_DEEPBIND makes
/// them resolve symbols in themselves first, so the peer's Eigen code never binds to the Eigen
/// symbols libardl.so exports (other alignment and allocator settings). Errors name `who`.
class IsolatedModule {
 public:
  IsolatedModule(const char* who, const char* env_var, const char* default_path) : who_(who) {
    const char* env = std::getenv(env_var);
    path_ = env && *env ? env : default_path;
    handle_ = dlopen(path_.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
    if (!handle_) throw std::runtime_error(who_ + ": cannot load " + path_ + ": " + dlerror());
  }

  /// The function `name` of the module, as a pointer of type F.
  template <class F>
  F symbol(const char* name) const {
    void* s = dlsym(handle_, name);
    if (!s) throw std::runtime_error(who_ + ": " + path_ + " lacks " + name);
    return reinterpret_cast<F>(s);
  }

  /// Throws unless the module's interface version is the one this side was built for.
  void check_abi(int module_abi, int expected) const {
    if (module_abi != expected) throw std::runtime_error(who_ + ": " + path_ + " has another interface version");
  }

 private:
  std::string who_, path_;
  void* handle_ = nullptr;
};

}  // namespace ardl::bench
