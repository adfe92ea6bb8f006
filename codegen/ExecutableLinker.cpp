// ExecutableLinker: links an object file and the runtime into a standalone executable by
// spawning the system compiler driver, without a shell (issue 4: `vboxc script.py -o prog`).
#include "codegen/ExecutableLinker.h"

#include <llvm/ADT/SmallString.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Program.h>

#include <optional>

namespace vbox::codegen {
namespace {

llvm::Expected<std::string> findDriver(const std::string &driver) {
  if (driver.find('/') != std::string::npos)
    return driver;
  auto path = llvm::sys::findProgramByName(driver);
  if (!path)
    return llvm::createStringError(path.getError(),
                                   "cannot find the linker driver '%s' in PATH (install g++)",
                                   driver.c_str());
  return *path;
}

/// Removes a temporary file when it goes out of scope.
struct TemporaryFile {
  llvm::SmallString<128> path;
  ~TemporaryFile() {
    if (!path.empty())
      llvm::sys::fs::remove(path);
  }
};

} // namespace

llvm::Error linkExecutable(const LinkRequest &request) {
  auto driver = findDriver(request.driver);
  if (!driver)
    return driver.takeError();

  std::vector<std::string> args{*driver, "-o", request.output};
  args.insert(args.end(), request.inputs.begin(), request.inputs.end());
  if (request.openmp)
    args.push_back("-fopenmp");
  args.push_back("-Wl,--gc-sections");
  if (llvm::sys::findProgramByName("ld.gold"))
    args.push_back("-fuse-ld=gold");
  args.insert(args.end(), request.extraFlags.begin(), request.extraFlags.end());

  TemporaryFile diagnostics;
  if (std::error_code error =
          llvm::sys::fs::createTemporaryFile("vboxc-link", "txt", diagnostics.path))
    return llvm::createStringError(error, "cannot create a temporary file for the linker");

  std::vector<llvm::StringRef> argv(args.begin(), args.end());
  llvm::StringRef stderrPath = diagnostics.path;
  std::optional<llvm::StringRef> redirects[] = {std::nullopt, std::nullopt, stderrPath};
  std::string spawnError;
  const int status = llvm::sys::ExecuteAndWait(*driver, argv, std::nullopt, redirects,
                                               /*SecondsToWait=*/0, /*MemoryLimit=*/0,
                                               &spawnError);
  if (status == 0)
    return llvm::Error::success();

  std::string message;
  if (auto text = llvm::MemoryBuffer::getFile(diagnostics.path))
    message = (*text)->getBuffer().rtrim().str();
  if (message.empty())
    message = spawnError;
  return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                 "linking '%s' failed (%s exit %d):\n%s",
                                 request.output.c_str(), driver->c_str(), status,
                                 message.c_str());
}

} // namespace vbox::codegen
