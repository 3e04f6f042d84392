// LibTorch's module: the code that calls LibTorch (the TorchScript loader and runtime, PPO and
// DAgger) is built into a shared library of its own, libdodgebench_torch.so, which dodgebench,
// the Python module, the tests and the benchmarks open with dlopen the first time they need it
// (a TorchScript policy loaded, training run, `version`). LibTorch's own start-up (about 0.6 s
// of shared-library loading) is then paid only by the commands that use it, not by every
// `dodgebench --help` or built-in run. dodge::policies and dodge::training themselves do not
// link LibTorch.
//
// Where it is looked for, the first that opens wins: $DODGEBENCH_TORCH_MODULE (a file; then only
// it), else, with DIR the folder of the binary that holds this code (the executable or the
// Python extension, as dladdr tells), DIR/libdodgebench_torch.so (the installed Python package),
// DIR/../lib/dodgebench/ (the executable, built or installed) and DIR/../../lib/dodgebench/ (the
// Python package in the build tree). Failing that, loading throws an InputError that names
// every path tried and what dlopen said of it.
//
// The interface is a few C functions the module exports (dodgebench_torch_policies in
// policies/src/torch_api.h, dodgebench_torch_training in training/src/torch_api.h), each
// returning a table of pointers to C++ functions. The module comes from the same build, the same
// compiler and the same sources as the code that opens it, so C++ types cross as they are; each
// table carries kTorchModuleAbi and its size, and one that does not match is refused.
//
// The module holds a copy of our static libraries of its own (linked with --exclude-libs, so
// that neither copy's symbols replace the other's): an object made on one side runs that side's
// code through its virtual functions, and per-process state (caches, counters) is per copy.
#pragma once

#include <string>

namespace dodge {

// Raise it whenever a table's layout or a function's signature changes.
inline constexpr int kTorchModuleAbi = 1;
inline constexpr const char* kTorchModuleFile = "libdodgebench_torch.so";

// The address of the module's exported `symbol`, opening the module on first use (once per
// process; never closed). Throws InputError when the module cannot be found or opened, or lacks
// the symbol.
void* TorchModuleSymbol(const char* symbol);
// Whether the module's code is there already (opened, or linked into this binary).
bool TorchModuleLoaded();
// The file opened ("" when none was, or when this binary holds the module's code itself).
std::string TorchModulePath();

// The module's own entry points register themselves at its start-up, so that its code (which
// holds its own copy of dodge::policies: a student's teacher loaded by training) finds them
// there instead of opening the module a second time.
void RegisterTorchModuleSymbol(const char* symbol, void* address);

}  // namespace dodge
