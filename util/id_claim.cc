#include "util/id_claim.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace swarm::util {

std::string claim_id(const std::string& dir, uint32_t ids, uint32_t* id) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return dir + ": cannot create folder: " + ec.message();
  const bool given = *id < ids;
  for (uint32_t k = given ? *id : 0; k < (given ? *id + 1 : ids); ++k) {
    const std::string path = dir + "/.id-" + std::to_string(k) + ".claim";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) return path + ": cannot open: " + std::strerror(errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      *id = k;  // fd stays open: the claim is held until this process exits
      return "";
    }
    const int e = errno;
    ::close(fd);
    if (e != EWOULDBLOCK) return path + ": cannot lock: " + std::strerror(e);
  }
  if (given) return "id " + std::to_string(*id) + " is held by a running robot in " + dir;
  return "every id of 0.." + std::to_string(ids == 0 ? 0 : ids - 1) + " is held by a running robot in " + dir;
}

}  // namespace swarm::util
