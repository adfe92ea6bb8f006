// ExecutableLinker: links an object file and the runtime into a standalone executable by
// spawning the system compiler driver, without a shell (issue 4: `vboxc script.py -o prog`).
#pragma once

#include <llvm/Support/Error.h>

#include <string>
#include <vector>

namespace vbox::codegen {

struct LinkRequest {
  std::string output;                  ///< the executable to write
  std::vector<std::string> inputs;     ///< objects and static libraries, in link order
  std::vector<std::string> extraFlags; ///< after the inputs, e.g. "-lz", "-lcairo"
  std::string driver = "c++";          ///< searched in PATH unless it contains a '/'
  bool openmp = true;                  ///< -fopenmp: the runtime's parallelFor uses libgomp
};

/// Runs `driver -o output inputs... -fopenmp -Wl,--gc-sections [-fuse-ld=gold] extraFlags...`
/// and waits. --gc-sections drops runtime code the scene does not reach (object and runtime
/// are built with function sections). gold is used when installed: it links in about half
/// the time of bfd here (TOOLCHAIN.md). Fails with the driver's own stderr on a bad link.
llvm::Error linkExecutable(const LinkRequest &request);

} // namespace vbox::codegen
