#include "escapade/io/input_file.hpp"

#include "escapade/io/text.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace escapade {

namespace {
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};
}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes, double wait_seconds) {
  const std::string name = quote_for_message(path, 200);
  const auto fail = [&](const std::string& why) { return std::invalid_argument("cannot read " + name + ": " + why); };
  if (path.empty()) throw fail("an empty path");
  // Non-blocking, so that opening a FIFO with no writer returns at once.
  const Descriptor d{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (d.fd < 0) throw fail(std::strerror(errno));
  struct stat st {};
  if (::fstat(d.fd, &st) != 0) throw fail(std::strerror(errno));
  const bool regular = S_ISREG(st.st_mode), pipe = S_ISFIFO(st.st_mode);
  if (!regular && !pipe)
    throw fail(S_ISDIR(st.st_mode) ? "it is a directory" : "it is not a regular file or a pipe (a device?)");
  if (regular && std::size_t(st.st_size) > max_bytes)
    throw fail("it holds " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(max_bytes) + " allowed");
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    if (pipe) {
      pollfd p{d.fd, POLLIN, 0};
      const int ready = ::poll(&p, 1, int(wait_seconds * 1000));
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) throw fail("no data from the pipe within " + std::to_string(int(wait_seconds)) + " s");
      if (ready < 0) throw fail(std::strerror(errno));
    }
    const ssize_t n = ::read(d.fd, buffer, sizeof buffer);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) throw fail(std::strerror(errno));
    if (n == 0) break;
    text.append(buffer, std::size_t(n));
    if (text.size() > max_bytes) throw fail("it holds more than the " + std::to_string(max_bytes) + " bytes allowed");
  }
  return text;
}

}  // namespace escapade
