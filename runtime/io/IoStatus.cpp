// Messages of IoStatus: every failure names the file and the reason.
#include "io/IoStatus.h"

#include <cstring>

namespace vbox::io {

IoStatus IoStatus::fromErrno(const std::string &action, const std::string &path, int errnum) {
  return IoStatus(path, "cannot " + action + " '" + path + "': " + std::strerror(errnum), errnum);
}

IoStatus IoStatus::failure(const std::string &path, std::string what) {
  return IoStatus(path, "'" + path + "': " + what, 0);
}

} // namespace vbox::io
