#pragma once
// psd's own environments in the registry (registry.hpp).

namespace psd::experiments {

// Registers Point Bot and, when psd is built with MuJoCo, the Reacher, once;
// later calls do nothing. The CLI and the Python module call it at start-up;
// a program of its own that looks environments up by id calls it too (or
// registers its own). Target psd::environments.
void register_builtin_environments();

}  // namespace psd::experiments
